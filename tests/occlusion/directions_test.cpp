#include "envlight/occlusion/directions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"

namespace envlight {
namespace {

TEST(Directions, WeightsSumToPiSoTheWhiteFurnaceIsExact) {
  for (int n : {1, 4, 9, 16, 25, 36, 64}) {
    const HemisphereDirections dirs = makeHemisphereDirections(n);
    ASSERT_EQ(int(dirs.local.size()), n);
    EXPECT_NEAR(dirs.weight * float(n), std::numbers::pi_v<float>, 1e-6f);
    for (const glm::vec3& d : dirs.local) {
      EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
      EXPECT_GT(d.z, 0.0f);
    }
  }
}

TEST(Directions, ConcentricCellsHaveEqualDiskArea) {
  // The concentric map preserves area, so each cell of the s x s grid maps to pi / s^2 of
  // the unit disk (and, lifted, to pi / n of projected solid angle). Measure each cell's
  // image as the sum of its 50 x 50 sub-squares' mapped quadrilaterals (shoelace).
  const int s = 4, sub = 50;
  for (int cj = 0; cj < s; ++cj)
    for (int ci = 0; ci < s; ++ci) {
      double area = 0.0;
      for (int j = 0; j < sub; ++j)
        for (int i = 0; i < sub; ++i) {
          const float h = 1.0f / (s * sub);
          const float x0 = ci / float(s) + i * h, y0 = cj / float(s) + j * h;
          const glm::vec2 q[4] = {
              concentricSquareToDisk({x0, y0}), concentricSquareToDisk({x0 + h, y0}),
              concentricSquareToDisk({x0 + h, y0 + h}), concentricSquareToDisk({x0, y0 + h})};
          double twice = 0.0;
          for (int k = 0; k < 4; ++k)
            twice += double(q[k].x) * q[(k + 1) % 4].y - double(q[(k + 1) % 4].x) * q[k].y;
          area += 0.5 * std::abs(twice);
        }
      EXPECT_NEAR(area, M_PI / (s * s), 0.01 * M_PI / (s * s)) << ci << " " << cj;
    }
}

TEST(Directions, NonSquareCountsAreUsageErrors) {
  for (int n : {0, -4, 10, 65, 100}) EXPECT_THROW(makeHemisphereDirections(n), Error) << n;
}

TEST(Directions, TangentFramesAreOrthonormalAndRightHanded) {
  for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0),
                            glm::vec3(0, 0, -1), glm::normalize(glm::vec3(0.3f, -0.8f, 0.5f))}) {
    glm::vec3 t, b;
    tangentFrame(n, t, b);
    EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(b, n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::cross(t, b), n), 1.0f, 1e-5f);
    const HemisphereDirections dirs = makeHemisphereDirections(16);
    for (int k = 0; k < 16; ++k) EXPECT_GT(glm::dot(worldDirection(dirs, k, n), n), 0.0f);
  }
}

}  // namespace
}  // namespace envlight
