// `envlight bench`: the sweeps as a flat list of jobs, so progress can say "[k/N]" and an
// interrupt can stop between two measurements. Each sweep appends its jobs; a job may
// prepare shared state (a map's reference irradiance, a scene's ground truth) for the
// jobs after it.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "envlight/core/stopwatch.h"
#include "envlight/gl/context.h"
#include "results.h"

namespace envlight::bench {

struct BenchSettings {
  bool quick = false;
  int repeats = 3;  // timing repeats (the fastest counts); heavy configurations fewer
  std::vector<std::string> scenes;  // empty: every scene and map; else names to keep
  std::string outDir;
  gl::ContextOptions glOptions;  // for the GPU rows' context (the caller's debug sink)
  bool wants(const std::string& name) const {
    return scenes.empty() || std::find(scenes.begin(), scenes.end(), name) != scenes.end();
  }
};

struct BenchJob {
  std::string label;                       // for progress: "occlusion torus lod=0.5;dirs=16"
  std::function<void(ResultsTable&)> run;  // measures and adds its rows
};

// The fastest wall time of `f` over up to `repeats` runs; stops repeating once one run
// took over `budgetMs` (a heavy configuration is measured once). `runs` gets the count.
// The fastest, not the median: other jobs on a shared machine only ever add time, so the
// fastest run is the least disturbed. It cannot undo load that lasts a whole
// configuration (two --quick runs minutes apart read the bunny's rows 2.4-5.6x apart), so
// report.md gives the load average at the start and the end of the run.
template <class F>
double fastestMs(int repeats, F&& f, int& runs, double budgetMs = 2000.0) {
  double best = INFINITY;
  runs = 0;
  for (int i = 0; i < std::max(repeats, 1); ++i) {
    const Stopwatch sw;
    f();
    const double ms = sw.milliseconds();
    best = std::min(best, ms);
    ++runs;
    if (ms > budgetMs) break;
  }
  return best;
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
void addOcclusionJobs(const BenchSettings& settings, std::vector<BenchJob>& jobs,
                      BenchNotes& notes);
void addScalingJobs(const BenchSettings& settings, std::vector<BenchJob>& jobs, BenchNotes& notes);

}  // namespace envlight::bench
