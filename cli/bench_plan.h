// `envlight bench`: the sweeps as a flat list of jobs, so progress can say "[k/N]" and an
// interrupt can stop between two measurements. Each sweep appends its jobs; a job may
// prepare shared state (a map's reference irradiance, a scene's ground truth) for the
// jobs after it.
#pragma once

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "bench_results.h"
#include "envlight/core/stopwatch.h"

namespace envlight::cli {

struct BenchSettings {
  bool quick = false;
  int repeats = 3;                  // timing repeats (median); heavy configurations fewer
  std::vector<std::string> scenes;  // empty: every scene and map; else names to keep
  std::string outDir;
  bool wants(const std::string& name) const {
    return scenes.empty() || std::find(scenes.begin(), scenes.end(), name) != scenes.end();
  }
};

struct BenchJob {
  std::string label;                          // for progress: "occlusion torus lod=0.5;dirs=16"
  std::function<void(ResultsTable&)> run;     // measures and adds its rows
};

// Median wall time of `f` over up to `repeats` runs; stops repeating once one run took
// over `budgetMs` (a heavy configuration is measured once). `runs` gets the count.
template <class F>
double medianMs(int repeats, F&& f, int& runs, double budgetMs = 2000.0) {
  std::vector<double> t;
  for (int i = 0; i < std::max(repeats, 1); ++i) {
    const Stopwatch sw;
    f();
    t.push_back(sw.milliseconds());
    if (t.back() > budgetMs) break;
  }
  std::sort(t.begin(), t.end());
  runs = int(t.size());
  return t.size() % 2 ? t[t.size() / 2] : 0.5 * (t[t.size() / 2 - 1] + t[t.size() / 2]);
}

// What the jobs learn that report.md states: the GL renderer, skipped parts and why.
struct BenchNotes {
  std::string glRenderer;  // empty until a GPU job made a context
  std::vector<std::string> notes;
  void add(const std::string& note) {
    if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
  }
};

void addShJobs(const BenchSettings& settings, std::vector<BenchJob>& jobs);
void addOcclusionJobs(const BenchSettings& settings, std::vector<BenchJob>& jobs, BenchNotes& notes);
void addScalingJobs(const BenchSettings& settings, std::vector<BenchJob>& jobs, BenchNotes& notes);

}  // namespace envlight::cli
