// `envlight bench`: the small helpers report.md's sections share (number formatting, the
// rows of a group and scene).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "results.h"

namespace envlight::bench::report {

// A number for a table ("-" when missing).
inline std::string f(double v, const char* format = "%.4g") {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Rows of `group` (and `scene` unless empty) whose method starts with `methodPrefix`.
inline std::vector<std::size_t> select(const std::vector<BenchRow>& rows, const std::string& group,
                                       const std::string& scene,
                                       const std::string& methodPrefix = "") {
  std::vector<std::size_t> s;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].group == group && (scene.empty() || rows[i].scene == scene) &&
        rows[i].method.rfind(methodPrefix, 0) == 0)
      s.push_back(i);
  }
  return s;
}

// Scene (or map) names of a group in row order.
inline std::vector<std::string> scenesOf(const std::vector<BenchRow>& rows,
                                         const std::string& group) {
  std::vector<std::string> names;
  for (const BenchRow& r : rows)
    if (r.group == group && std::find(names.begin(), names.end(), r.scene) == names.end())
      names.push_back(r.scene);
  return names;
}

}  // namespace envlight::bench::report
