// `envlight bench`: report.md from the measured rows: the metric of each group, the
// machine, the Pareto fronts, where the disk tree is and is not >= 5x faster than Embree at
// equal or lower error, whether the defaults sit at the knee, and the scaling.
#pragma once

#include <string>
#include <vector>

#include "bench_plan.h"
#include "bench_results.h"

namespace envlight::cli {

struct BenchRunInfo {
  std::string command;
  std::string cpuModel;
  unsigned cores = 0;
  std::size_t jobsDone = 0, jobsTotal = 0;
  bool interrupted = false;
  double seconds = 0.0;
  std::string charts;  // what happened to the charts
};

std::string benchReport(const BenchRunInfo& info, const BenchSettings& settings, const std::vector<BenchRow>& rows,
                        const BenchNotes& notes);

}  // namespace envlight::cli
