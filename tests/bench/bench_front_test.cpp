// The Pareto front, its knee, the defaults check and the tree-vs-Embree match on
// hand-made points whose answers are worked out in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "bench/sweep/front.h"

namespace envlight::bench {
namespace {

constexpr std::size_t kNone = std::size_t(-1);

// Designated initializers: GCC 12's -Wrestrict misfires on assigning a literal to a
// default-constructed string member.
BenchRow point(double ms, double error, std::string params = {}) {
  return BenchRow{.group = "occlusion",
                  .method = "disk-cpu",
                  .scene = "s",
                  .params = std::move(params),
                  .ms = ms,
                  .error = error,
                  .errorRef1024 = error};
}

std::vector<std::size_t> all(const std::vector<BenchRow>& rows) {
  std::vector<std::size_t> i(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) i[k] = k;
  return i;
}

// 0 (10, .5) front: the cheapest       6 (5, NaN)   unmeasured
// 1 (20, .3) front                     7 (1, inf)   unmeasured
// 2 (20, .4) same ms as 1, worse       8 (NaN, .01) unmeasured
// 3 (30, .3) same error as 1, dearer   9 (100, .05) front: the most accurate
// 4 (40, .1) front                     10 (50, .2)  beaten by 4
// 5 (40, .1) a duplicate of 4: one point, the first row kept
std::vector<BenchRow> handMade() {
  return {point(10, 0.5),   point(20, 0.3),   point(20, 0.4), point(30, 0.3),
          point(40, 0.1),   point(40, 0.1),   point(5, NAN),  point(1, INFINITY),
          point(NAN, 0.01), point(100, 0.05), point(50, 0.2)};
}

TEST(BenchFront, KnownFrontWithTiesDuplicatesAndUnmeasuredRows) {
  const std::vector<BenchRow> rows = handMade();
  EXPECT_EQ(paretoFront(rows, all(rows)), (std::vector<std::size_t>{0, 1, 4, 9}));
  EXPECT_EQ(measuredRows(rows, all(rows), &BenchRow::error),
            (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 9, 10}));
}

TEST(BenchFront, DuplicateKeepsTheFirstRowWhateverTheCandidateOrder) {
  const std::vector<BenchRow> rows = handMade();
  EXPECT_EQ(paretoFront(rows, {5, 4, 0}), (std::vector<std::size_t>{0, 4}));
  EXPECT_EQ(paretoFront(rows, {4, 5, 0}), (std::vector<std::size_t>{0, 4}));
}

TEST(BenchFront, SinglePointEmptyAndAllUnmeasured) {
  const std::vector<BenchRow> rows = handMade();
  EXPECT_EQ(paretoFront(rows, {3}), (std::vector<std::size_t>{3}));
  EXPECT_EQ(kneeOfFront(rows, {3}), 3u);
  EXPECT_TRUE(paretoFront(rows, {}).empty());
  EXPECT_TRUE(paretoFront(rows, {6, 7, 8}).empty());
  EXPECT_EQ(kneeOfFront(rows, {}), kNone);
}

TEST(BenchFront, FrontOfAnotherErrorColumn) {
  std::vector<BenchRow> rows = {point(1, 0.1), point(2, 0.05)};
  rows[0].errorRef1024 = 0.01;  // by error_ref1024 the cheap row is also the most accurate
  EXPECT_EQ(paretoFront(rows, {0, 1}), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(paretoFront(rows, {0, 1}, &BenchRow::errorRef1024), (std::vector<std::size_t>{0}));
}

TEST(BenchFront, KneeIsClosestToUtopiaInScaledLogLog) {
  // Front 0, 1, 4, 9: log10 ms 1, 1.301, 1.602, 2 -> x 0, .301, .602, 1; log10 error
  // -.301, -.523, -1, -1.301 -> y 1, .778, .301, 0. Distances to (0, 0): 1, .834, .673, 1.
  const std::vector<BenchRow> rows = handMade();
  EXPECT_EQ(kneeOfFront(rows, paretoFront(rows, all(rows))), 4u);
}

TEST(BenchFront, KneeIsNotTheFarthestFromTheChord) {
  // Scaled points A (0, 1), B (.02, .6), C (.4, .25), D (1, 0) over 2 decades each: B is
  // farthest from the chord A-D (.269 against C's .247), C closest to utopia (.472
  // against B's .600). The knee is C.
  auto p = [](double x, double y) {
    return point(std::pow(10.0, 2 * x), std::pow(10.0, 2 * y - 3));
  };
  const std::vector<BenchRow> rows = {p(0, 1), p(0.02, 0.6), p(0.4, 0.25), p(1, 0)};
  ASSERT_EQ(paretoFront(rows, all(rows)), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(kneeOfFront(rows, {0, 1, 2, 3}), 2u);
}

TEST(BenchFront, KneeTiesGoToTheCheaperAndTinyErrorsCountAsOneMillionth) {
  // Two points: (0, 1) and (1, 0) scaled, both 1 from utopia: the cheaper.
  const std::vector<BenchRow> two = {point(10, 0.2), point(40, 0.01)};
  EXPECT_EQ(kneeOfFront(two, {0, 1}), 0u);
  // Errors 1e-9 and 0 both count as 1e-6: no error range, so the cheaper is the knee.
  const std::vector<BenchRow> tiny = {point(10, 1e-9), point(20, 0.0)};
  ASSERT_EQ(paretoFront(tiny, {0, 1}), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(kneeOfFront(tiny, {0, 1}), 0u);
}

TEST(BenchFront, DominatingFrontRowIsTheCheapestThatBeatsIt) {
  const std::vector<BenchRow> rows = handMade();
  const std::vector<std::size_t> front = paretoFront(rows, all(rows));
  EXPECT_EQ(dominatingFrontRow(rows, front, 10), 4u);    // (50, .2): 4 (40, .1); 9 is dearer
  EXPECT_EQ(dominatingFrontRow(rows, front, 2), 1u);     // same ms, worse error
  EXPECT_EQ(dominatingFrontRow(rows, front, 3), 1u);     // same error, dearer
  EXPECT_EQ(dominatingFrontRow(rows, front, 5), 4u);     // the duplicate left off
  EXPECT_EQ(dominatingFrontRow(rows, front, 1), kNone);  // on the front
  EXPECT_EQ(dominatingFrontRow(rows, front, 6), kNone);  // unmeasured
}

TEST(BenchFront, DefaultRowMatchesEveryParameter) {
  const DiskDefaults d{.lod = 0.25, .dirs = 16, .kernel = "adaptive", .combine = "multiply"};
  auto row = [](const std::string& params) { return point(1, 1, params); };
  EXPECT_TRUE(
      isDefaultRow(row("lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=adaptive"), d, "uv"));
  EXPECT_TRUE(
      isDefaultRow(row("kernel=adaptive;lod=0.250000;combine=multiply;dirs=16;tree=uv"), d, "uv"));
  EXPECT_FALSE(
      isDefaultRow(row("lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=adaptive"), d, "spatial"));
  EXPECT_FALSE(
      isDefaultRow(row("lod=0.5;dirs=16;tree=uv;combine=multiply;kernel=adaptive"), d, "uv"));
  EXPECT_FALSE(
      isDefaultRow(row("lod=0.25;dirs=160;tree=uv;combine=multiply;kernel=adaptive"), d, "uv"));
  EXPECT_FALSE(isDefaultRow(row("lod=0.25;dirs=16;tree=uv;combine=exp;kernel=adaptive"), d, "uv"));
  EXPECT_FALSE(isDefaultRow(row("lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=cap"), d, "uv"));
  EXPECT_FALSE(
      isDefaultRow(row("lod=0.25;dirs=16;tree=uv;combine=multiply"), d, "uv"));  // no kernel named
  EXPECT_FALSE(isDefaultRow(row("rays=16"), d, "uv"));
  // The near field: a row without `near=` (results from before it was an axis) is off.
  EXPECT_TRUE(isDefaultRow(
      row("lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=adaptive;near=off"), d, "uv"));
  EXPECT_FALSE(isDefaultRow(
      row("lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=adaptive;near=exact"), d, "uv"));
  DiskDefaults exact = d;
  exact.nearField = "exact";
  EXPECT_TRUE(isDefaultRow(
      row("lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=adaptive;near=exact"), exact, "uv"));
  EXPECT_FALSE(
      isDefaultRow(row("lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=adaptive"), exact, "uv"));
}

TEST(BenchFront, TreeAgainstEmbreeAtEqualOrLowerError) {
  // Tree T0 (10, .05), T1 (4, .2), T2 (2, NaN). Embree E0 (1, .3): cheapest tree at
  // <= .3 is T1, .25x; E1 (50, .06): T0, 5x; E2 (200, .01): no tree that accurate;
  // E3 unmeasured: left out; E4 (8, .2): T1 at exactly equal error, 2x.
  const std::vector<BenchRow> rows = {point(10, 0.05), point(4, 0.2),   point(2, NAN),
                                      point(1, 0.3),   point(50, 0.06), point(200, 0.01),
                                      point(3, NAN),   point(8, 0.2)};
  const std::vector<SpeedMatch> m =
      treeAgainstEmbree(rows, {0, 1, 2}, {3, 4, 5, 6, 7}, &BenchRow::errorRef1024);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].embree, 3u);
  EXPECT_EQ(m[0].tree, 1u);
  EXPECT_DOUBLE_EQ(m[0].speedup, 0.25);
  EXPECT_EQ(m[1].tree, 0u);
  EXPECT_DOUBLE_EQ(m[1].speedup, 5.0);
  EXPECT_FALSE(m[2].tree.has_value());
  EXPECT_TRUE(std::isnan(m[2].speedup));
  EXPECT_EQ(m[3].embree, 7u);
  EXPECT_EQ(m[3].tree, 1u);
  EXPECT_DOUBLE_EQ(m[3].speedup, 2.0);
  const std::optional<SpeedMatch> best = bestSpeedup(m);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->embree, 4u);
  EXPECT_EQ(best->tree, 0u);
  // No tree as accurate as any Embree: no best.
  EXPECT_FALSE(bestSpeedup(treeAgainstEmbree(rows, {1}, {5}, &BenchRow::errorRef1024)).has_value());
}

}  // namespace
}  // namespace envlight::bench
