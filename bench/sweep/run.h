// `envlight bench`: the whole sweep (SH bake, occlusion, scaling) as one call. It writes
// OUT/results.csv (rewritten atomically after every row), OUT/fronts.csv, OUT/report.md
// and the charts of bench/bench_charts.py, and returns what it wrote; progress goes to
// the caller's sink, and the caller's interrupt counter stops it between two
// measurements, keeping what finished.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

#include "envlight/gl/context.h"

namespace envlight::bench {

struct SweepRequest {
  bool quick = false;
  std::string scenes;  // comma-separated groups, maps and scenes; empty: everything
  int repeats = 0;     // 0: 3
  std::string outDir;
  gl::ContextOptions glOptions;  // for the GPU rows' context
};

struct SweepHooks {
  std::function<void(const std::string&)> progress;  // pieces of progress text, as they happen
  const std::atomic<int>* interrupts = nullptr;      // > 0: stop after the current measurement
};

struct SweepSummary {
  std::string csvPath, frontsPath, reportPath;
  std::size_t rows = 0, jobsDone = 0, jobsTotal = 0;
  double seconds = 0.0;
  bool interrupted = false;
  std::string charts;  // the charts drawn, or why none were
};

// Throws Error(Usage) for --repeats outside 1..100 or an unknown --scenes name,
// Error(Runtime) when the output folder cannot be made or written.
SweepSummary runSweep(const SweepRequest& request, const SweepHooks& hooks);

}  // namespace envlight::bench
