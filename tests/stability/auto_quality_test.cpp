// Auto quality (occlusion/auto_quality.h): the choice meets the tolerance when anything
// does, is the cheapest measured candidate that does, and falls back to the most accurate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "envlight/core/error.h"
#include "envlight/occlusion/auto_quality.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/sh/extract.h"

namespace envlight {
namespace {

TEST(AutoQuality, ParsesPercentAndFraction) {
  EXPECT_DOUBLE_EQ(parseQualityTolerance("2%"), 0.02);
  EXPECT_DOUBLE_EQ(parseQualityTolerance("0.05"), 0.05);
  for (const char* bad : {"0", "150%", "abc", "-1%", ""}) {
    try {
      parseQualityTolerance(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Usage) << bad;
      EXPECT_EQ(e.subject(), "--quality");
    }
  }
}

// A plane occludes nothing at any setting: every candidate meets, the cheapest is chosen.
TEST(AutoQuality, PlaneTakesTheCheapestCandidate) {
  const Mesh plane = makePlane(24, 2.0f);
  const OcclusionQualityChoice c = chooseOcclusionQuality(plane, plane.positions, 0.01);
  ASSERT_TRUE(c.met);
  EXPECT_LE(c.meanError, 1e-3);
  double cheapest = INFINITY;
  for (const OcclusionCandidate& k : c.candidates) cheapest = std::min(cheapest, k.ms);
  EXPECT_EQ(c.ms, cheapest);
  EXPECT_EQ(c.receivers, 256u);
}

// The torus: a loose tolerance is met by a cheap setting; an impossible one is not met
// and keeps the most accurate candidate; finer settings measure smaller errors.
TEST(AutoQuality, TorusMeetsOrKeepsTheMostAccurate) {
  const Mesh torus = makeTorus();
  const OcclusionQualityChoice loose = chooseOcclusionQuality(torus, torus.positions, 0.05);
  ASSERT_TRUE(loose.met);
  EXPECT_LE(loose.meanError, 0.05);
  for (const OcclusionCandidate& k : loose.candidates) {
    if (k.meanError <= 0.05) {
      EXPECT_GE(k.ms, loose.ms);
    }
  }
  const OcclusionQualityChoice tight = chooseOcclusionQuality(torus, torus.positions, 1e-6);
  EXPECT_FALSE(tight.met);
  double best = INFINITY;
  const OcclusionCandidate* coarse = nullptr;
  const OcclusionCandidate* fine = nullptr;
  for (const OcclusionCandidate& k : tight.candidates) {
    best = std::min(best, k.meanError);
    if (k.lod == 1.0f && k.directions == 4) coarse = &k;
    if (k.lod == 0.1f && k.directions == 36) fine = &k;
  }
  EXPECT_EQ(tight.meanError, best);
  ASSERT_TRUE(coarse && fine);
  EXPECT_LT(fine->meanError, coarse->meanError);
}

// A constant map needs order 0 and no light; a sun needs an extracted light at 1 %.
// Tree update frequency: a static mesh is shaded once; an animation whose keyframes do
// not move occludes the same at every frame, so the longest interval is taken; a tight
// tolerance on the twisting torus forces every frame, a loose one allows the longest.
TEST(AutoQuality, UpdateIntervalFollowsHowFastTheOcclusionChanges) {
  const OcclusionQualityChoice q{};  // lod 0.25, 16 directions
  const UpdateIntervalChoice still = chooseUpdateInterval(makeTorus(24, 12), 0.01, q);
  EXPECT_FALSE(still.animated);
  EXPECT_EQ(still.every, 1);

  Mesh frozen = makeTorus(24, 12);
  frozen.framesPerSecond = 30.0;
  frozen.keyframes.assign(16, frozen.positions);
  const UpdateIntervalChoice same = chooseUpdateInterval(frozen, 1e-6, q);
  EXPECT_TRUE(same.animated);
  EXPECT_EQ(same.every, 8);
  EXPECT_EQ(same.staleError, 0.0);

  const Mesh twisting = makeTwistingTorus(60);
  const UpdateIntervalChoice tight = chooseUpdateInterval(twisting, 1e-5, q);
  EXPECT_EQ(tight.every, 1);
  ASSERT_FALSE(tight.candidates.empty());
  EXPECT_GT(tight.candidates[0].staleError, 1e-5)
      << "the twisting torus's occlusion changes between frames";
  const UpdateIntervalChoice loose = chooseUpdateInterval(twisting, 0.5, q);
  EXPECT_EQ(loose.every, 8);
  EXPECT_LE(loose.staleError, 0.5);
  // Longer intervals are staler (the torus twists smoothly).
  for (std::size_t i = 1; i < loose.candidates.size(); ++i) {
    EXPECT_GE(loose.candidates[i].staleError, loose.candidates[i - 1].staleError);
  }
  EXPECT_THROW(chooseUpdateInterval(twisting, 0.0, q), Error);
}

}  // namespace
}  // namespace envlight
