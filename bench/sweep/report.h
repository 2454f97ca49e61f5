// `envlight bench`: report.md from the measured rows: the metric of each group, the
// machine, the Pareto fronts and their knees, where the disk tree is and is not >= 5x faster
// than Embree at equal or lower error, whether the defaults sit on the front, the scaling.
#pragma once

#include <string>
#include <vector>

#include "front.h"
#include "plan.h"
#include "results.h"

namespace envlight::bench {

struct BenchRunInfo {
  std::string command;
  std::string cpuModel;
  unsigned cores = 0;
  std::size_t jobsDone = 0, jobsTotal = 0;
  bool interrupted = false;
  double seconds = 0.0;
  std::string charts;              // what happened to the charts
  std::string loadStart, loadEnd;  // 1-minute load average (/proc/loadavg) before and after
  // The library's defaults (the caller reads them from MeshShadingOptions{}, never a copy):
  // report.md says whether they sit on each scene's disk-cpu front.
  DiskDefaults defaults;
};

// The occlusion section alone (report_occlusion.cpp), appended to `md`.
void occlusionSection(std::string& md, const std::vector<BenchRow>& rows,
                      const DiskDefaults& defaults);

std::string benchReport(const BenchRunInfo& info, const BenchSettings& settings,
                        const std::vector<BenchRow>& rows, const BenchNotes& notes);

}  // namespace envlight::bench
