#include "envlight/sh/dering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/latlong.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/coefficients.h"
#include "envlight/sh/project.h"
#include "envlight/sh/sphere_minimum.h"

namespace envlight::sh {
namespace {

using std::numbers::pi;

// Directions the floor is checked at, apart from the library's own minimum search.
constexpr int kCheckDirections = 20000;

// A bright half-sky over a dark ground with a bright strip on it: the step edges of an
// interior lit through a window, which ring at any order.
ImageRGB edgeMap() {
  ImageRGB map(256, 128, glm::vec3(0.02f));
  for (int j = 0; j < map.height; ++j)
    for (int i = 0; i < map.width; ++i) {
      const glm::dvec3 d = latlong::pixelCentreDirection(i, j, map.width, map.height);
      if (d.y > 0.1) map.at(i, j) = glm::vec3(2.0f, 2.5f, 3.0f);
      if (std::abs(d.x) < 0.15 && d.y < -0.2) map.at(i, j) = glm::vec3(4.0f, 3.0f, 2.0f);
    }
  return map;
}

glm::dvec3 meanOf(const ShRgb& sh) {
  return sh.coeffs[0] / std::sqrt(4.0 * pi);
}

glm::dvec3 sampledMinimum(const ShRgb& sh) {
  glm::dvec3 m(INFINITY);
  for (const glm::dvec3& d : fibonacciSphere(kCheckDirections)) m = glm::min(m, sh.eval(d));
  return m;
}

// `sh` >= -floor per channel, by the library's exact minimum and at kCheckDirections, and
// `reported` the exact minimum.
void expectAtOrAboveTheFloor(const ShRgb& sh, const glm::dvec3& floor, const glm::dvec3& reported) {
  const glm::dvec3 exact = minimumPerChannel(sh), sampled = sampledMinimum(sh);
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_GE(exact[ch], -floor[ch]) << ch;
    EXPECT_GE(sampled[ch], -floor[ch]) << ch;
    EXPECT_EQ(reported[ch], exact[ch]) << ch;
  }
}

// The raw projection rings below the floor somewhere.
void expectRingingBelow(const ShRgb& raw, const glm::dvec3& floor) {
  const glm::dvec3 before = minimumPerChannel(raw);
  ASSERT_LT(std::min({before.r + floor.r, before.g + floor.g, before.b + floor.b}), 0.0)
      << "the edges must ring below the floor unwindowed";
}

TEST(Dering, KeepsTheLowBandsExactlyAndLiftsTheRingingToTheFloor) {
  for (int order : {4, 6, 8}) {
    SCOPED_TRACE(order);
    const ShRgb raw = projectLatLong(edgeMap(), order);
    const glm::dvec3 floor = 0.01 * meanOf(raw);
    expectRingingBelow(raw, floor);
    glm::dvec3 reported(0.0);
    const std::optional<ShRgb> d = deringKeepingLowBands(raw, 2, floor, &reported);
    ASSERT_TRUE(d.has_value());
    for (int k = 0; k < coefficientCount(2); ++k) EXPECT_EQ(d->coeffs[k], raw.coeffs[k]) << k;
    expectAtOrAboveTheFloor(*d, floor, reported);
    // So the irradiance through bands 0..2 is the raw projection's: only bands >= 3 moved,
    // whose clamped-cosine factors are zero (odd) or at most pi / 24 (l = 4).
    const ShRgb eRaw = irradianceFromRadiance(raw), eDering = irradianceFromRadiance(*d);
    for (int k = 0; k < coefficientCount(2); ++k) EXPECT_EQ(eDering.coeffs[k], eRaw.coeffs[k]);
    for (int l = 3; l <= order; l += 2)
      for (int m = -l; m <= l; ++m) EXPECT_EQ(eDering.coeffs[index(l, m)], glm::dvec3(0.0));
  }
}

TEST(Dering, LeavesAFunctionAtItsFloorAlone) {
  ShRgb sh(4);
  sh.coeffs[0] = glm::dvec3(std::sqrt(4.0 * pi));  // radiance 1 everywhere
  sh.coeffs[index(3, 1)] = glm::dvec3(0.05);       // a ripple that stays far above -1 %
  glm::dvec3 reported(0.0);
  const std::optional<ShRgb> d = deringKeepingLowBands(sh, 2, glm::dvec3(0.01), &reported);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->coeffs, sh.coeffs);
  EXPECT_EQ(reported, minimumPerChannel(sh));
}

TEST(Dering, SaysSoWhereTheFloorIsOutOfReach) {
  // Nothing above the kept bands to change: an order-2 model of a small bright cap rings
  // (its minimum is about -0.1 of the peak's projection) and keeping bands 0..2 leaves it so.
  ImageRGB map(128, 64, glm::vec3(0.0f));
  map.at(40, 20) = glm::vec3(1000.0f);
  const ShRgb raw = projectLatLong(map, 2);
  EXPECT_FALSE(deringKeepingLowBands(raw, 2, 0.01 * meanOf(raw)).has_value());
  // A point source at order 6 with bands 0..4 kept: the kept part alone is far below the
  // floor and two bands cannot lift it everywhere (the iteration stalls).
  const ShRgb point = projectLatLong(map, 6);
  EXPECT_FALSE(deringKeepingLowBands(point, 4, 0.01 * meanOf(point)).has_value());
}

// The change in irradiance between two radiances, as an L2 norm over the sphere relative to
// the first one's: sqrt(sum A_l^2 |dL_lm|^2) / (A_0 L_00), per channel the largest.
double irradianceChange(const ShRgb& a, const ShRgb& b) {
  double worst = 0.0;
  for (int ch = 0; ch < 3; ++ch) {
    double sum = 0.0;
    for (int l = 0; l <= a.order; ++l)
      for (int m = -l; m <= l; ++m) {
        const double d =
            clampedCosineBand(l) * (a.coeffs[index(l, m)][ch] - b.coeffs[index(l, m)][ch]);
        sum += d * d;
      }
    worst = std::max(worst, std::sqrt(sum) / (clampedCosineBand(0) * a.coeffs[0][ch]));
  }
  return worst;
}

TEST(Dering, TheLeastIrradianceChangeIsTheSmallest) {
  // On the edges of a room lit through a window, at orders 4-8: the floor is met exactly
  // and at 20000 directions, and the irradiance moves less than with bands 0..2 kept and
  // the rest lifted (measured: 7.6, 6.0 and 3.7 times less at orders 4, 6 and 8).
  for (int order : {4, 6, 8}) {
    SCOPED_TRACE(order);
    const ShRgb raw = projectLatLong(edgeMap(), order);
    const glm::dvec3 floor = 0.01 * meanOf(raw);
    expectRingingBelow(raw, floor);
    glm::dvec3 reported(0.0);
    const std::optional<ShRgb> d = deringLeastIrradianceChange(raw, floor, &reported);
    ASSERT_TRUE(d.has_value());
    expectAtOrAboveTheFloor(*d, floor, reported);
    const double least = irradianceChange(raw, *d);
    EXPECT_LT(least, 0.002);  // 0.2 % of the mean irradiance, as an L2 norm
    const std::optional<ShRgb> kept = deringKeepingLowBands(raw, 2, floor);
    ASSERT_TRUE(kept.has_value());
    EXPECT_LT(3.0 * least, irradianceChange(raw, *kept));
  }
  // An order-2 model of a small bright cap, where keeping bands 0..2 leaves nothing to
  // change (Dering.SaysSoWhereTheFloorIsOutOfReach): the least change still reaches it.
  ImageRGB map(128, 64, glm::vec3(0.0f));
  map.at(40, 20) = glm::vec3(1000.0f);
  const ShRgb point = projectLatLong(map, 2);
  const glm::dvec3 floor = 0.01 * meanOf(point);
  const std::optional<ShRgb> d = deringLeastIrradianceChange(point, floor);
  ASSERT_TRUE(d.has_value());
  EXPECT_GE(minimumPerChannel(*d).g, -floor.g);
  EXPECT_GE(sampledMinimum(*d).g, -floor.g);
  // At a price an order-2 model of a point cannot avoid (57 % measured), which the bake's
  // error check then turns down.
  EXPECT_GT(irradianceChange(point, *d), 0.1);
}

TEST(Dering, TheLeastChangeLeavesAFunctionAtItsFloorAlone) {
  ShRgb sh(4);
  sh.coeffs[0] = glm::dvec3(std::sqrt(4.0 * pi));
  sh.coeffs[index(3, 1)] = glm::dvec3(0.05);
  glm::dvec3 reported(0.0);
  const std::optional<ShRgb> d = deringLeastIrradianceChange(sh, glm::dvec3(0.01), &reported);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->coeffs, sh.coeffs);
  EXPECT_EQ(reported, minimumPerChannel(sh));
}

TEST(Dering, TheLeastChangeLiftsOrderOneAndLeavesAChannelWithNoFloor) {
  // Order 1: 1 + 1.5 cos(theta) about +Y in radiance (L00 = sqrt(4 pi), L10 = 1.5 sqrt(4 pi
  // / 3)) is -0.5 at the nadir. The least change lifts it to the floor; only bands 0 and 1
  // exist, so the irradiance must move, and by the least it can: band 1 less than band 0
  // would cost (A_1 < A_0), so L10 falls and L00 rises by less than the whole 0.5.
  ShRgb sh(1);
  sh.coeffs[index(0, 0)] = glm::dvec3(std::sqrt(4.0 * pi));
  sh.coeffs[index(1, 0)] = glm::dvec3(1.5 * std::sqrt(4.0 * pi / 3.0));
  const glm::dvec3 floor(0.01, 0.0, 0.01);  // green has no floor: left as it is
  const std::optional<ShRgb> d = deringLeastIrradianceChange(sh, floor);
  ASSERT_TRUE(d.has_value());
  const glm::dvec3 lowest = minimumPerChannel(*d);
  EXPECT_GE(lowest.r, -0.01);
  EXPECT_GE(lowest.b, -0.01);
  EXPECT_LT(lowest.r, 0.0);  // lifted to the floor, not far past it
  EXPECT_EQ(d->coeffs[index(0, 0)].g, sh.coeffs[index(0, 0)].g);
  EXPECT_EQ(d->coeffs[index(1, 0)].g, sh.coeffs[index(1, 0)].g);
  EXPECT_LT(d->coeffs[index(1, 0)].r, sh.coeffs[index(1, 0)].r);
  EXPECT_LT(d->coeffs[index(0, 0)].r - sh.coeffs[index(0, 0)].r, 0.5 * std::sqrt(4.0 * pi));
}

TEST(Dering, TheLeastChangeWeighsTheDimDirectionsByTheirIrradiance) {
  // With reference irradiances, the change is measured relative to them: a dark half of the
  // sphere weighs more, so the irradiance there moves less than with the uniform norm.
  const ShRgb raw = projectLatLong(edgeMap(), 4);
  const glm::dvec3 floor = 0.01 * meanOf(raw);
  IrradianceWeights weights;
  weights.normals = fibonacciSphere(1024);
  const ShRgb e = irradianceFromRadiance(raw);
  for (const glm::dvec3& n : weights.normals) weights.irradiance.push_back(e.eval(n).g);
  const std::optional<ShRgb> uniform = deringLeastIrradianceChange(raw, floor);
  const std::optional<ShRgb> weighted = deringLeastIrradianceChange(raw, floor, nullptr, &weights);
  ASSERT_TRUE(uniform.has_value() && weighted.has_value());
  const auto relativeChange = [&](const ShRgb& d) {
    const ShRgb ed = irradianceFromRadiance(d);
    double sum = 0.0;
    for (std::size_t j = 0; j < weights.normals.size(); ++j) {
      const double r =
          (ed.eval(weights.normals[j]).g - e.eval(weights.normals[j]).g) / weights.irradiance[j];
      sum += r * r;
    }
    return std::sqrt(sum / double(weights.normals.size()));
  };
  EXPECT_LT(relativeChange(*weighted), relativeChange(*uniform));
  EXPECT_GE(minimumPerChannel(*weighted).g, -floor.g);
}

TEST(Dering, BadArgumentsAreUsageErrors) {
  EXPECT_THROW(deringKeepingLowBands(ShRgb(4), -1, glm::dvec3(0.01)), Error);
  ShRgb tooHigh;
  tooHigh.order = kMaxOrder + 1;
  EXPECT_THROW(deringLeastIrradianceChange(tooHigh, glm::dvec3(0.01)), Error);
  IrradianceWeights mismatched;
  mismatched.normals = fibonacciSphere(16);
  mismatched.irradiance.assign(15, 1.0);
  EXPECT_THROW(deringLeastIrradianceChange(projectLatLong(edgeMap(), 4), glm::dvec3(0.01), nullptr,
                                           &mismatched),
               Error);
}

}  // namespace
}  // namespace envlight::sh
