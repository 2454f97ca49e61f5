// `envlight bench`: what the rows of one occlusion scene conclude, computed once for
// report.md and fronts.csv (which bench/bench_charts.py draws): the disk-cpu front and
// its knee, Embree's front, the defaults' row and its place, and the tree against Embree
// at equal or lower error. Every front is error_ref1024 against ms.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "front.h"
#include "results.h"

namespace envlight::bench {

inline constexpr std::size_t kNoRow = std::size_t(-1);
inline constexpr ErrorColumn kYardstick =
    &BenchRow::errorRef1024;  // one reference for every method

struct SceneFindings {
  std::vector<std::size_t> cpu, front;  // the disk-cpu rows and their front (by ms)
  std::vector<std::size_t> embreeFront;
  std::size_t knee = kNoRow, def = kNoRow, beatenBy = kNoRow;
  bool defOnFront = false;
  std::vector<SpeedMatch> matches;  // per Embree row, the cheapest tree row as accurate
  std::optional<SpeedMatch> best;
  std::size_t unmeasured = 0;  // disk-cpu rows without an error
};

// The tree "auto" picked for a scene: the brute-force rows' (the sweep measures brute
// force on the tree auto chose); without them, uv where the sweep measured uv rows.
std::string defaultTree(const std::vector<BenchRow>& rows, const std::vector<std::size_t>& cpu,
                        const std::vector<std::size_t>& brute);

SceneFindings findings(const std::vector<BenchRow>& rows, const std::string& scene,
                       const DiskDefaults& defaults);

}  // namespace envlight::bench
