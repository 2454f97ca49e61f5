#include "front.h"

#include <algorithm>
#include <cmath>

namespace envlight::bench {

std::vector<std::size_t> measuredRows(const std::vector<BenchRow>& rows,
                                      const std::vector<std::size_t>& candidates,
                                      ErrorColumn error) {
  std::vector<std::size_t> valid;
  for (std::size_t i : candidates)
    if (std::isfinite(rows[i].ms) && std::isfinite(rows[i].*error)) valid.push_back(i);
  return valid;
}

std::vector<std::size_t> paretoFront(const std::vector<BenchRow>& rows,
                                     const std::vector<std::size_t>& candidates,
                                     ErrorColumn error) {
  std::vector<std::size_t> valid = measuredRows(rows, candidates, error);
  // Of rows equal in ms and error the first in row order comes first and is the one
  // kept, as Python's stable sorted() keeps it in bench_charts.py.
  std::sort(valid.begin(), valid.end(), [&](std::size_t a, std::size_t b) {
    if (rows[a].ms != rows[b].ms) return rows[a].ms < rows[b].ms;
    if (rows[a].*error != rows[b].*error) return rows[a].*error < rows[b].*error;
    return a < b;
  });
  // In ms order a row is on the front exactly when it beats every cheaper row's error.
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (std::size_t i : valid) {
    if (rows[i].*error < best) {
      front.push_back(i);
      best = rows[i].*error;
    }
  }
  return front;
}

std::size_t kneeOfFront(const std::vector<BenchRow>& rows, const std::vector<std::size_t>& front,
                        ErrorColumn error) {
  if (front.empty()) return std::size_t(-1);
  auto lx = [&](std::size_t i) { return std::log10(std::max(rows[i].ms, 1e-6)); };
  auto ly = [&](std::size_t i) { return std::log10(std::max(rows[i].*error, 1e-6)); };
  // Sorted by ms, the front's error falls: its first point is the cheapest, its last the
  // most accurate, so they span both ranges.
  const double x0 = lx(front.front()), x1 = lx(front.back());
  const double y0 = ly(front.back()), y1 = ly(front.front());
  auto scaled = [](double v, double lo, double hi) { return hi > lo ? (v - lo) / (hi - lo) : 0.0; };
  std::size_t knee = front.front();
  double best = INFINITY;
  for (std::size_t i : front) {
    const double d = std::hypot(scaled(lx(i), x0, x1), scaled(ly(i), y0, y1));
    if (d < best) best = d, knee = i;
  }
  return knee;
}

std::size_t dominatingFrontRow(const std::vector<BenchRow>& rows,
                               const std::vector<std::size_t>& front, std::size_t row,
                               ErrorColumn error) {
  if (std::find(front.begin(), front.end(), row) != front.end()) return std::size_t(-1);
  if (!std::isfinite(rows[row].ms) || !std::isfinite(rows[row].*error)) return std::size_t(-1);
  for (std::size_t i : front)  // in ms order: the first that qualifies is the cheapest
    if (rows[i].ms <= rows[row].ms && rows[i].*error <= rows[row].*error) return i;
  return std::size_t(-1);
}

std::string nearFieldOf(const BenchRow& row) {
  const std::string v = paramValue(row, "near");
  return v.empty() ? "off" : v;
}

bool isDefaultRow(const BenchRow& row, const DiskDefaults& defaults, const std::string& tree) {
  const std::string lod = paramValue(row, "lod");
  return !lod.empty() && std::abs(std::atof(lod.c_str()) - defaults.lod) <= 1e-6 &&
         paramValue(row, "dirs") == std::to_string(defaults.dirs) &&
         paramValue(row, "kernel") == defaults.kernel &&
         paramValue(row, "combine") == defaults.combine && paramValue(row, "tree") == tree &&
         nearFieldOf(row) == defaults.nearField;
}

std::vector<SpeedMatch> treeAgainstEmbree(const std::vector<BenchRow>& rows,
                                          const std::vector<std::size_t>& tree,
                                          const std::vector<std::size_t>& embree,
                                          ErrorColumn error) {
  const std::vector<std::size_t> trees = measuredRows(rows, tree, error);
  std::vector<SpeedMatch> matches;
  for (std::size_t e : measuredRows(rows, embree, error)) {
    SpeedMatch m;
    m.embree = e;
    for (std::size_t t : trees)
      if (rows[t].*error <= rows[e].*error && (!m.tree || rows[t].ms < rows[*m.tree].ms))
        m.tree = t;
    if (m.tree) m.speedup = rows[e].ms / rows[*m.tree].ms;
    matches.push_back(m);
  }
  return matches;
}

std::optional<SpeedMatch> bestSpeedup(const std::vector<SpeedMatch>& matches) {
  std::optional<SpeedMatch> best;
  for (const SpeedMatch& m : matches)
    if (m.tree && (!best || m.speedup > best->speedup)) best = m;
  return best;
}

}  // namespace envlight::bench
