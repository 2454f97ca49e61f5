// report.md's occlusion section states the knee, the defaults on or off the front and the
// tree-vs-Embree verdict for a hand-made scene, in words a reader can check.
#include <gtest/gtest.h>

#include "bench/sweep/report.h"

namespace envlight::bench {
namespace {

BenchRow row(const std::string& method, const std::string& params, double ms, double error) {
  return BenchRow{.group = "occlusion",
                  .method = method,
                  .scene = "scene",
                  .params = params,
                  .ms = ms,
                  .error = error,
                  .errorRef1024 = error,
                  .vertices = 100};
}

const DiskDefaults kDefaults{.lod = 0.25, .dirs = 16, .kernel = "adaptive", .combine = "multiply"};
const std::string kDef = "lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=adaptive";
const std::string kFast = "lod=1;dirs=16;tree=uv;combine=multiply;kernel=adaptive";
const std::string kCap = "lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=cap";

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(BenchReport, DefaultsOffTheFrontNameWhatBeatsThem) {
  // The cheap lod-1 row beats the defaults in both; the cap kernel is the accurate end.
  const std::vector<BenchRow> rows = {
      row("embree", "rays=16", 50, 0.02), row("disk-cpu", kDef, 20, 0.015),
      row("disk-cpu", kFast, 10, 0.014), row("disk-cpu", kCap, 30, 0.010)};
  std::string md;
  occlusionSection(md, rows, kDefaults);
  EXPECT_TRUE(has(md, "lod 0.25, 16 directions, kernel adaptive, combine multiply")) << md;
  EXPECT_TRUE(has(md, "**not on the front**: beaten by `" + kFast + "` (10.0 ms, error 0.014)"))
      << md;
  // Front: kFast, kCap; 2 points: the knee is the cheaper.
  EXPECT_TRUE(has(md, "Knee: `" + kFast + "`")) << md;
  // Embree 16 rays (50 ms, 0.02) against the cheapest tree at <= 0.02 (10 ms): 5x.
  EXPECT_TRUE(has(
      md, "**>= 5x at equal or lower error** (against 1 of 1 Embree configurations); best 5.00x"))
      << md;
  // The kernel axis at the default lod and dirs lists both kernels.
  EXPECT_TRUE(has(md, "| uv | cap | multiply | 30.0 | 0.01 |")) << md;
  EXPECT_TRUE(has(md, "on at least one scene): met on scene**; the best is 5.00x on scene.")) << md;
}

TEST(BenchReport, DefaultsOnTheFrontAndNoTreeAsAccurateAsEmbree) {
  const std::vector<BenchRow> rows = {row("embree", "rays=256", 80, 0.004),
                                      row("disk-cpu", kDef, 20, 0.015),
                                      row("disk-cpu", kFast, 10, 0.03)};
  std::string md;
  occlusionSection(md, rows, kDefaults);
  EXPECT_TRUE(has(md, "`" + kDef + "` (20.0 ms, error 0.015) -- **on the front**")) << md;
  EXPECT_TRUE(
      has(md, "**No tree configuration is as accurate as any swept Embree configuration here**"))
      << md;
  EXPECT_TRUE(has(md, "| scene | " + kFast + " | 10.0 | 0.03 | 20.0 | 0.015 | yes | none")) << md;
}

TEST(BenchReport, DefaultsMissingFromTheSweepAreSaidSo) {
  const std::vector<BenchRow> rows = {row("embree", "rays=1", 1, 0.1),
                                      row("disk-cpu", kFast, 10, 0.03)};
  std::string md;
  occlusionSection(md, rows, kDefaults);
  EXPECT_TRUE(has(md, "not measured on this scene")) << md;
  EXPECT_TRUE(has(
      md,
      "**Not >= 5x at equal or lower error** (against 0 of 1 Embree configurations); best 0.10x"))
      << md;
  EXPECT_TRUE(
      has(md, "on at least one scene): not met on any scene**; the best is 0.10x on scene."))
      << md;
}

}  // namespace
}  // namespace envlight::bench
