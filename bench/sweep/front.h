// `envlight bench`: what report.md concludes from the rows, as pure functions the tests
// check with known answers: the Pareto front of (ms, error), its knee, whether the
// library's defaults are a row on it, and the tree's speed against Embree at equal or
// lower error. bench/bench_charts.py draws the same fronts and knee (tests/bench holds
// the two equal).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "results.h"

namespace envlight::bench {

using ErrorColumn = double BenchRow::*;

// Rows of `candidates` that have a finite ms and a finite `error` (the others cannot be
// placed on a chart or a front; the report counts them).
std::vector<std::size_t> measuredRows(const std::vector<BenchRow>& rows,
                                      const std::vector<std::size_t>& candidates,
                                      ErrorColumn error);

// The Pareto front of the measured candidates, lower ms and lower error better, sorted
// by ms: a row is on it when no other row has ms <= and error <= with one of them <.
// Of rows equal in both, only the first in row order (one point, one row), whatever
// the order of `candidates`.
std::vector<std::size_t> paretoFront(const std::vector<BenchRow>& rows,
                                     const std::vector<std::size_t>& candidates,
                                     ErrorColumn error = &BenchRow::error);

// The knee of a front (sorted by ms, as paretoFront returns it): the point closest to
// the utopia point (the front's least ms, its least error) once log10 ms and log10 error
// are each scaled to [0, 1] over the front's range (an axis without range counts 0), so
// neither unit nor decade count favours an axis. Errors below 1e-6 count as 1e-6. Ties:
// the cheaper. A 2-point front's knee is its cheaper point. npos when the front is empty.
std::size_t kneeOfFront(const std::vector<BenchRow>& rows, const std::vector<std::size_t>& front,
                        ErrorColumn error = &BenchRow::error);

// When `row` is not on `front`: the cheapest front row at least as cheap and at least as
// accurate (the one that beats it); npos when none (the row is on the front, or unmeasured).
std::size_t dominatingFrontRow(const std::vector<BenchRow>& rows,
                               const std::vector<std::size_t>& front, std::size_t row,
                               ErrorColumn error = &BenchRow::error);

// The library's defaults as a disk row's params name them.
struct DiskDefaults {
  double lod = 0.0;
  int dirs = 0;
  std::string kernel, combine;
  std::string nearField = "off";  // "exact" | "off"; a row without `near=` is off
};

// Whether a disk row's params are the defaults (lod within 1e-6, dirs, kernel, combine, near)
// on `tree` (the tree the default "auto" picks for its scene).
bool isDefaultRow(const BenchRow& row, const DiskDefaults& defaults, const std::string& tree);
// A disk row's near-field mode: its `near=` value, "off" when it has none.
std::string nearFieldOf(const BenchRow& row);

// One Embree configuration against the cheapest tree configuration whose error is equal
// or lower: the tree's speed-up at equal or lower error is embree.ms / tree.ms.
struct SpeedMatch {
  std::size_t embree = 0;
  std::optional<std::size_t> tree;  // none: no tree configuration is that accurate
  double speedup = kNoValue;        // embree ms / tree ms; NaN without a tree
};
std::vector<SpeedMatch> treeAgainstEmbree(const std::vector<BenchRow>& rows,
                                          const std::vector<std::size_t>& tree,
                                          const std::vector<std::size_t>& embree,
                                          ErrorColumn error);
// The match of the largest speed-up (none when no Embree row has a tree match).
std::optional<SpeedMatch> bestSpeedup(const std::vector<SpeedMatch>& matches);

}  // namespace envlight::bench
