// Stability of the SH path where methods fail: a delta sun, extreme dynamic range,
// negative and non-finite pixels, tiny maps, cubemap seams. Each case asserts finite,
// bounded output against a known answer, or a clear envlight::Error.
#include <gtest/gtest.h>

#include <cmath>

#include "envlight/core/cubemap.h"
#include "envlight/core/error.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/cubemap_projection.h"
#include "envlight/sh/extract.h"
#include "envlight/sh/hygiene.h"
#include "envlight/sh/project.h"
#include "envlight/sh/window.h"

namespace envlight {
namespace {

bool allFinite(const sh::ShRgb& sh) {
  for (const glm::dvec3& c : sh.coeffs)
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return false;
  return true;
}

sh::LightingModel modelOf(const ImageRGB& map, int order, std::vector<sh::Light> lights = {}) {
  sh::LightingModel m;
  m.residual = sh::projectLatLong(map, order);
  m.lights = std::move(lights);
  return m;
}

// One texel at 1e6 over a background of 1: plain SH rings (negative radiance), the bright
// source is extracted as one light conserving its flux, and SH + light then matches the
// brute-force irradiance far better than SH alone.
TEST(StabilitySh, DeltaSunIsExtractedAndFluxConserved) {
  ImageRGB map(128, 64, glm::vec3(1.0f));
  map.at(40, 20) = glm::vec3(1e6f);
  const std::vector<glm::dvec3> normals = sh::fibonacciSphere(256);
  const std::vector<glm::dvec3> reference = sh::bruteForceIrradiance(map, normals);
  const sh::LightingModel plain = modelOf(map, 4);
  ASSERT_TRUE(allFinite(plain.residual));
  EXPECT_LT(sh::minimumOverSphere(plain.residual), 0.0);  // it rings: the reason to extract
  ImageRGB residual = map;
  const std::vector<sh::ExtractedLight> found = sh::extractLights(residual, 4);
  ASSERT_EQ(found.size(), 1u);
  const sh::LightingModel split = modelOf(residual, 4, {found[0].light});
  const double plainError = sh::irradianceError(plain, normals, reference).meanRelative;
  const double splitError = sh::irradianceError(split, normals, reference).meanRelative;
  EXPECT_TRUE(std::isfinite(splitError));
  EXPECT_LT(splitError, 0.01);
  EXPECT_LT(splitError, 0.2 * plainError);
}

// 3e4:1 between a small bright window and the rest: the automatic window makes the
// reconstruction non-negative and keeps band 0 (the mean) exactly.
TEST(StabilitySh, DynamicRange3e4AutoWindowIsNonNegative) {
  ImageRGB map(128, 64, glm::vec3(1.0f));
  for (int y = 10; y < 16; ++y)
    for (int x = 60; x < 70; ++x) map.at(x, y) = glm::vec3(3e4f);
  const sh::ShRgb coeffs = sh::projectLatLong(map, 8);
  ASSERT_TRUE(allFinite(coeffs));
  const sh::AutoWindowResult w = sh::autoWindow(coeffs);
  EXPECT_LT(w.minimumBefore, 0.0);
  const sh::ShRgb windowed = sh::applyWindow(coeffs, w.factors);
  EXPECT_GE(sh::minimumOverSphere(windowed), -1e-9 * coeffs.coeffs[0].y / std::sqrt(4.0 * M_PI));
  EXPECT_DOUBLE_EQ(windowed.coeffs[0].y, coeffs.coeffs[0].y);
}

// Negative pixels are clamped to zero and counted; the projection then sees a
// non-negative map (a constant map with a few negatives projects to less than its mean).
TEST(StabilitySh, NegativePixelsAreClampedAndCounted) {
  ImageRGB map(32, 16, glm::vec3(2.0f));
  map.at(3, 3) = glm::vec3(-1.0f, -2.0f, 0.5f);
  map.at(7, 9).x = -5.0f;
  const sh::HygieneReport r = sh::sanitiseEnvironment(map, "negatives");
  EXPECT_EQ(r.clampedNegatives, 3u);
  EXPECT_GT(r.clampedEnergyShare, 0.0);
  EXPECT_LT(r.clampedEnergyShare, 0.01);
  for (const glm::vec3& p : map.pixels) EXPECT_GE(std::min({p.x, p.y, p.z}), 0.0f);
  const sh::ShRgb coeffs = sh::projectLatLong(map, 2);
  EXPECT_TRUE(allFinite(coeffs));
  EXPECT_LE(coeffs.coeffs[0].x, 2.0 * std::sqrt(4.0 * M_PI));
}

// NaN and Inf pixels are an Error(Input) naming the map; with fixNonFinite they are
// replaced by their neighbours (a constant map stays constant).
TEST(StabilitySh, NonFinitePixelsAreAnErrorOrFixed) {
  ImageRGB map(16, 8, glm::vec3(1.0f));
  map.at(2, 2).y = std::nanf("");
  map.at(5, 5).z = INFINITY;
  ImageRGB copy = map;
  try {
    sh::sanitiseEnvironment(copy, "broken.exr");
    FAIL() << "no error for NaN/Inf pixels";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.subject(), "broken.exr");
  }
  const sh::HygieneReport r = sh::sanitiseEnvironment(map, "broken.exr", true);
  EXPECT_EQ(r.fixedNonFinite, 2u);
  for (const glm::vec3& p : map.pixels) EXPECT_EQ(p, glm::vec3(1.0f));
}

// A 1x1 map is a constant: exact L00 and irradiance pi L at any normal; it supports order 0.
TEST(StabilitySh, OneByOneMapIsAnExactConstant) {
  const ImageRGB map(1, 1, glm::vec3(3.0f));
  EXPECT_EQ(sh::maxSupportedOrder(1, 1), 0);
  const sh::ShRgb c = sh::projectLatLong(map, 0);
  EXPECT_NEAR(c.coeffs[0].x, 3.0 * std::sqrt(4.0 * M_PI), 1e-9);
  const sh::LightingModel m = modelOf(map, 0);
  EXPECT_NEAR(m.irradiance(glm::dvec3(0.3, 0.8, -0.5) / std::sqrt(0.98)).x, 3.0 * M_PI, 1e-9);
  const std::vector<glm::dvec3> e =
      sh::bruteForceIrradiance(map, {glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0)});
  EXPECT_NEAR(e[0].x, 3.0 * M_PI, 1e-6);
  EXPECT_NEAR(e[1].x, 3.0 * M_PI, 1e-6);
}

// A 4x2 map supports order 1 and projects a non-constant map to finite coefficients
// whose irradiance matches the brute force of the same map at order 1 for band <= 1 data.
TEST(StabilitySh, FourByTwoMapSupportsOrderOne) {
  ImageRGB map(4, 2, glm::vec3(1.0f));
  for (int x = 0; x < 4; ++x) map.at(x, 0) = glm::vec3(2.0f);  // brighter upper half
  EXPECT_EQ(sh::maxSupportedOrder(4, 2), 1);
  const sh::ShRgb c = sh::projectLatLong(map, 1);
  ASSERT_TRUE(allFinite(c));
  EXPECT_NEAR(c.coeffs[0].x, 1.5 * std::sqrt(4.0 * M_PI), 1e-9);  // the mean
  EXPECT_GT(c.coeffs[sh::index(1, 0)].x, 0.0);                    // brighter towards +Y
  const std::vector<glm::dvec3> normals = sh::fibonacciSphere(64);
  const double err =
      sh::irradianceError(modelOf(map, 1), normals, sh::bruteForceIrradiance(map, normals))
          .meanRelative;
  EXPECT_LT(err, 0.05);
}

// A cube resampled from a smooth lat-long map (1 + 0.5 y + 0.3 x: bands 0 and 1 only) is
// continuous across every face edge, and its own projection recovers the coefficients.
TEST(StabilitySh, CubemapSeamsAreContinuous) {
  ImageRGB map(256, 128);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const double theta = M_PI * (y + 0.5) / map.height,
                   phi = 2.0 * M_PI * ((x + 0.5) / map.width - 0.5);
      // latlong.h: u = 0.5 + atan2(x, -z) / 2 pi, v = acos(y) / pi.
      const glm::dvec3 d(std::sin(theta) * std::sin(phi), std::cos(theta),
                         -std::sin(theta) * std::cos(phi));
      map.at(x, y) = glm::vec3(float(1.0 + 0.5 * d.y + 0.3 * d.x));
    }
  }
  const Cubemap cube = cubemapFromLatLong(map, 32);
  // Across the 12 edges: directions just either side sample within a texel's gradient.
  const double eps = 1e-3;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sa : {-1, 1}) {
      for (int sb : {-1, 1}) {
        glm::dvec3 d(0.0);
        d[axis] = 0.3;
        d[(axis + 1) % 3] = sa;
        d[(axis + 2) % 3] = sb;
        glm::dvec3 a = d, b = d;
        a[(axis + 1) % 3] *= 1.0 + eps;
        b[(axis + 2) % 3] *= 1.0 + eps;
        const float va = sampleCubemap(cube, a).x, vb = sampleCubemap(cube, b).x;
        EXPECT_NEAR(va, vb, 0.01) << "edge axis " << axis << " " << sa << " " << sb;
      }
    }
  }
  const sh::ShRgb c = sh::projectCubemap(cube, 2);
  ASSERT_TRUE(allFinite(c));
  EXPECT_NEAR(c.coeffs[0].x, std::sqrt(4.0 * M_PI), 2e-3);
  EXPECT_NEAR(c.coeffs[sh::index(1, 0)].x, 0.5 * std::sqrt(4.0 * M_PI / 3.0), 5e-3);
  for (int k = 4; k < 9; ++k)
    EXPECT_NEAR(c.coeffs[std::size_t(k)].x, 0.0, 5e-3) << "band 2, k " << k;
}

}  // namespace
}  // namespace envlight
