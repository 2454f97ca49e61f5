// `envlight bench`: one measured configuration (a row of results.csv), the csv text both
// ways, and the table that keeps results.csv on disk current after every row (rewritten
// atomically, so an interrupted run leaves every finished row and never a half-written
// file).
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace envlight::bench {

inline constexpr double kNoValue = std::nan("");

struct BenchRow {
  std::string group;           // sh | occlusion | scaling
  std::string method;          // sh, disk-cpu, disk-gpu, disk-brute, embree
  std::string scene;           // map or scene name
  std::string params;          // "key=value;key=value"
  double ms = kNoValue;        // the fastest of the repeats (plan.h, fastestMs)
  double error = kNoValue;     // the group's metric (report.md says which)
  double errorP95 = kNoValue;  // occlusion: 95th percentile of the per-vertex error
  double errorMax = kNoValue;  // sh: worst error over the mean irradiance
  double errorRef1024 =
      kNoValue;             // occlusion: mean abs AO error against Embree at 1024 rays, seed 2
  long long vertices = -1;  // occlusion, scaling: receivers (welded vertices)
  long long rays = -1;      // embree: rays per vertex
  int coeffs = -1;          // sh: (L + 1)^2
  int lights = -1;          // sh: extracted lights
  int repeats = 0;
  double nodesPerReceiver = kNoValue;  // disk rows: occluders (tree nodes) evaluated, mean
};

// The value of `key` in a row's params ("" when absent).
std::string paramValue(const BenchRow& row, const std::string& key);

// results.csv's header, in order (docs/cli.md, "Benchmark sweep").
const std::vector<std::string>& resultsColumns();

// One csv field: `s` as it is, or quoted (RFC 4180) where it holds a comma, quote or
// newline; a number to 6 significant digits, "" when not finite.
std::string csvField(const std::string& s);
std::string csvNumber(double v);

// The csv text of `rows` (RFC 4180 quoting where a field holds a comma, quote or newline;
// a missing number is an empty field; numbers to 6 significant digits).
std::string resultsCsv(const std::vector<BenchRow>& rows);

// The rows of a results.csv text: columns found by the header's names (any order; unknown
// ones ignored; group, method, scene, params, ms, error required). Throws Error(Input)
// naming `source` on a malformed record, an unknown number or a missing column.
std::vector<BenchRow> parseResultsCsv(const std::string& text, const std::string& source);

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

}  // namespace envlight::bench
