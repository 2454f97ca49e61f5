// `envlight bake MAP... --out DIR` with several maps: each baked into DIR/<file stem>/, in
// parallel over the cores; a map that fails is reported and skipped (no folder is left for
// it) while the others bake; a summary table of every map on stdout; exit 2 if any failed.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace envlight::cli {

struct BakeSummary {
  std::string map;
  bool ok = false;
  int order = 0;
  int lights = 0;  // analytic lights in the model (given + extracted)
  int extracted = 0;
  double meanError = 0.0, maxError = 0.0;
  bool met = false;  // the tolerance
  double ms = 0.0;
  std::string error;  // when !ok: "FILE: problem"
};

// Bakes one map into a folder, throwing envlight::Error on failure; progress lines go to
// the callback (empty: none).
using BakeOne = std::function<BakeSummary(const std::string& map, const std::string& folder,
                                          const std::function<void(const std::string&)>& progress)>;

// Runs the batch: DIR is created if missing (and removed again if no map baked); two maps
// with the same file stem are an Error(Usage) before anything is baked. Returns the exit
// code: 0, or 2 when any map failed.
int runBakeBatch(const std::vector<std::string>& maps, const std::string& dir, bool quiet,
                 const BakeOne& bake);

// The summary table: map, order, coefficients, lights, mean and max error, time, status.
std::string formatBakeTable(const std::vector<BakeSummary>& rows);

}  // namespace envlight::cli
