// `envlight bench`: fronts.csv, the Pareto fronts and knees of the run, so that
// bench/bench_charts.py only draws (one implementation of the fronts: front.h and
// findings.h, the same that report.md states).
//
// One record per point, in front order (by ms, or by coefficient count for
// `front_coeffs`):
//   group, scene, what, row, method, params, x, error, speedup
// `what`:
//   - sh: `front` (error against ms) and `front_coeffs` (error against coefficients);
//   - occlusion: `cpu_front` and `embree_front` (error_ref1024 against ms), `knee` (of
//     the disk-cpu front), `defaults` (the library's defaults' row), `best_tree` and
//     `best_embree` (the largest tree speed-up against Embree at equal or lower error,
//     `speedup` = Embree ms / tree ms).
// `row` is the 0-based index of the record in results.csv (header not counted); `x` is
// ms (coefficients for `front_coeffs`) and `error` the error the front was judged by.
#pragma once

#include <string>
#include <vector>

#include "front.h"
#include "results.h"

namespace envlight::bench {

const std::vector<std::string>& frontsColumns();

std::string frontsCsv(const std::vector<BenchRow>& rows, const DiskDefaults& defaults);

}  // namespace envlight::bench
