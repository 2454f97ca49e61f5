#include "envlight/core/latlong.h"

#include <gtest/gtest.h>

#include <numbers>

#include <glm/geometric.hpp>

namespace envlight {
namespace {

constexpr double kTol = 1e-12;  // pure double arithmetic on O(1) values

struct AxisCase {
  glm::dvec3 direction;
  glm::dvec2 uv;  // docs/conventions.md: centre = -Z, u = 0.75 = +X, u = 0.25 = -X, v = 0 = +Y
};

TEST(LatLong, SixAxisDirectionsMapAsConventionsSay) {
  const AxisCase cases[] = {
      {{0, 0, -1}, {0.5, 0.5}}, {{1, 0, 0}, {0.75, 0.5}}, {{-1, 0, 0}, {0.25, 0.5}},
      {{0, 0, 1}, {0.0, 0.5}},  {{0, 1, 0}, {0.5, 0.0}},  {{0, -1, 0}, {0.5, 1.0}},
  };
  for (const AxisCase& c : cases) {
    const glm::dvec2 uv = latlong::directionToUv(c.direction);
    EXPECT_NEAR(uv.x, c.uv.x, kTol)
        << c.direction.x << " " << c.direction.y << " " << c.direction.z;
    EXPECT_NEAR(uv.y, c.uv.y, kTol);
    const glm::dvec3 back = latlong::uvToDirection(c.uv);
    EXPECT_NEAR(glm::length(back - c.direction), 0.0, 1e-12);
  }
}

TEST(LatLong, PixelCentresRoundTrip) {
  const int w = 64, h = 32;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const glm::dvec2 uv = latlong::directionToUv(latlong::pixelCentreDirection(i, j, w, h));
      EXPECT_NEAR(uv.x, (i + 0.5) / w, 1e-12);
      EXPECT_NEAR(uv.y, (j + 0.5) / h, 1e-12);
    }
  }
}

TEST(LatLong, TexelSolidAnglesSumToFourPi) {
  for (int h : {1, 2, 7, 256}) {
    const int w = 2 * h;
    double total = 0.0;
    for (int j = 0; j < h; ++j) total += w * latlong::rowTexelSolidAngle(j, w, h);
    EXPECT_NEAR(total, 4.0 * std::numbers::pi, 1e-12) << h;
  }
}

TEST(LatLong, PolarRowsAreSmallerThanEquatorRows) {
  EXPECT_LT(latlong::rowTexelSolidAngle(0, 512, 256), latlong::rowTexelSolidAngle(128, 512, 256));
  EXPECT_NEAR(latlong::rowTexelSolidAngle(0, 512, 256), latlong::rowTexelSolidAngle(255, 512, 256),
              1e-15);
}

}  // namespace
}  // namespace envlight
