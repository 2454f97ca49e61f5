// Temporal stability: flicker of the disk tree under slow animation against the Embree
// reference, and LOD popping as the threshold moves smoothly.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/stability/stability_helpers.h"

namespace envlight {
namespace {

// Mean over vertices and frame pairs of |AO(f + 1) - AO(f)|.
double meanFrameChange(const std::vector<std::vector<float>>& frames) {
  double s = 0.0;
  for (std::size_t f = 1; f < frames.size(); ++f) s += test::meanAbsDiff(frames[f], frames[f - 1]);
  return s / double(frames.size() - 1);
}

// The twisting torus over its first 16 of 120 frames (a slow twist): the tree's frame-to-
// frame AO change must not exceed the reference's by more than 0.002 (the flicker figure:
// the tree's mean |dAO / frame| minus Embree's at 256 rays per vertex, fixed seed).
TEST(StabilityTemporal, TwistingTorusFlickerAgainstEmbree) {
  const Mesh torus = makeTwistingTorus(120);
  std::vector<std::vector<float>> tree, ref;
  for (int f = 0; f < 16; ++f) {
    const std::vector<glm::vec3>& pose = torus.keyframes[std::size_t(f)];
    const MeshShadingResult r = test::treeAo(torus, 0.25f, 16, "auto", &pose);
    ASSERT_TRUE(test::finiteIn01(r.occlusion.ao));
    tree.push_back(r.occlusion.ao);
    ref.push_back(test::embreeAo(torus, pose, r.disks));
  }
  const double treeChange = meanFrameChange(tree), refChange = meanFrameChange(ref);
  std::printf("flicker: tree %.5f, Embree %.5f, difference %.5f per frame\n", treeChange, refChange,
              treeChange - refChange);
  RecordProperty("flicker", std::to_string(treeChange - refChange));
  EXPECT_GT(refChange, 0.0);  // the animation changes the occlusion at all
  EXPECT_LT(treeChange - refChange, 0.002);
}

// LOD popping: moving the threshold from 0.20 to 0.30 in steps of 0.005 changes the AO
// smoothly -- no step moves the mean by more than 0.002 or any vertex by more than 0.05.
TEST(StabilityTemporal, LodPoppingIsSmall) {
  const Mesh torus = makeTorus();
  std::vector<float> previous = test::treeAo(torus, 0.20f).occlusion.ao;
  double worstMean = 0.0, worstVertex = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const std::vector<float> ao = test::treeAo(torus, 0.20f + 0.005f * float(k)).occlusion.ao;
    worstMean = std::max(worstMean, test::meanAbsDiff(ao, previous));
    for (std::size_t i = 0; i < ao.size(); ++i)
      worstVertex = std::max(worstVertex, double(std::abs(ao[i] - previous[i])));
    previous = ao;
  }
  std::printf("lod popping: worst step mean %.5f, worst vertex %.4f\n", worstMean, worstVertex);
  RecordProperty("worst_step_mean", std::to_string(worstMean));
  EXPECT_LT(worstMean, 0.002);
  EXPECT_LT(worstVertex, 0.05);
}

}  // namespace
}  // namespace envlight
