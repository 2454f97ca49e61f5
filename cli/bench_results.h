// `envlight bench`: one measured configuration (a row of results.csv) and the table that
// keeps results.csv on disk current after every row (rewritten atomically, so an
// interrupted run leaves every finished row and never a half-written file).
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace envlight::cli {

inline constexpr double kNoValue = std::nan("");

struct BenchRow {
  std::string group;   // sh | occlusion | scaling
  std::string method;  // sh, disk-cpu, disk-gpu, disk-brute, embree
  std::string scene;   // map or scene name
  std::string params;  // "key=value;key=value"
  double ms = kNoValue;         // median over the repeats
  double error = kNoValue;      // the group's metric (report.md says which)
  double errorP95 = kNoValue;   // occlusion: 95th percentile of the per-vertex error
  double errorMax = kNoValue;   // sh: worst error over the mean irradiance
  double errorRef1024 = kNoValue;  // occlusion: mean abs AO error against Embree at 1024 rays, seed 2
  long long vertices = -1;      // occlusion, scaling: receivers (welded vertices)
  long long rays = -1;          // embree: rays per vertex
  int coeffs = -1;              // sh: (L + 1)^2
  int lights = -1;              // sh: extracted lights
  int repeats = 0;
};

// The value of `key` in a row's params ("" when absent).
std::string paramValue(const BenchRow& row, const std::string& key);

class ResultsTable {
 public:
  explicit ResultsTable(std::string csvPath) : path_(std::move(csvPath)) {}
  // Appends and rewrites the csv atomically (Error(Runtime) when it cannot be written).
  void add(const BenchRow& row);
  const std::vector<BenchRow>& rows() const { return rows_; }
  const std::string& path() const { return path_; }
  void flush() const;

 private:
  std::string path_;
  std::vector<BenchRow> rows_;
};

// Indices of the rows that no other row beats in both ms and `error` (lower is better),
// sorted by ms. Rows with a missing ms or error are left out.
std::vector<std::size_t> paretoFront(const std::vector<BenchRow>& rows, const std::vector<std::size_t>& candidates,
                                     double BenchRow::*error = &BenchRow::error);

}  // namespace envlight::cli
