#include "envlight/sh/project.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <numbers>
#include <utility>

#include <glm/geometric.hpp>

#include "envlight/core/image_io.h"
#include "envlight/core/latlong.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/cubemap_projection.h"
#include "tests/test_paths.h"

namespace envlight::sh {
namespace {

using std::numbers::pi;

TEST(Projection, WhiteFurnaceGivesSqrtFourPiAndIrradiancePi) {
  const ImageRGB furnace = loadImage(test::sourcePath("envmaps/furnace.exr")).image;
  const ShRgb radiance = projectLatLong(furnace, 8);
  EXPECT_NEAR(radiance.coeffs[0].r, std::sqrt(4.0 * pi), 1e-6);
  for (int k = 1; k < coefficientCount(8); ++k) EXPECT_NEAR(radiance.coeffs[k].g, 0.0, 1e-6) << k;
  const ShRgb irradiance = irradianceFromRadiance(radiance);
  for (const glm::dvec3 n : {glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1)}) {
    EXPECT_NEAR(irradiance.eval(n).b, pi, 1e-6);
  }
}

TEST(Projection, TinyMapsAreExactForConstants) {
  // A 2x1 map is two hemispheres; a constant still projects exactly (texel integrals).
  for (auto [w, h] : {std::pair{1, 1}, std::pair{4, 2}, std::pair{3, 7}}) {
    const ShRgb c = projectLatLong(ImageRGB(w, h, glm::vec3(2.0f)), 6);
    EXPECT_NEAR(c.coeffs[0].r, 2.0 * std::sqrt(4.0 * pi), 1e-12) << w << "x" << h;
    for (int k = 1; k < coefficientCount(6); ++k) EXPECT_NEAR(c.coeffs[k].r, 0.0, 1e-12) << k;
  }
}

TEST(Projection, HalfBrightHemisphereHasTheClosedFormBand1) {
  // Radiance 1 for y > 0, 0 below: L10 = int_upper Y10 = 2 pi * 0.488603 / 2, and
  // L00 = 2 pi * 0.282095; exact for the 2-row map whose rows are the hemispheres.
  const ImageRGB map = [] {
    ImageRGB m(8, 2);
    for (int i = 0; i < 8; ++i) m.at(i, 0) = glm::vec3(1.0f);
    return m;
  }();
  const ShRgb c = projectLatLong(map, 3);
  EXPECT_NEAR(c.coeffs[0].r, 2.0 * pi * 0.28209479177387814, 1e-12);
  EXPECT_NEAR(c.coeffs[index(1, 0)].r, pi * 0.4886025119029199, 1e-12);
  EXPECT_NEAR(c.coeffs[index(2, 0)].r, 0.0, 1e-12);  // int_0^1 (3z^2 - 1) dz = 0
  EXPECT_NEAR(c.coeffs[index(1, 1)].r, 0.0, 1e-12);
}

TEST(Projection, RecoversAnOrder2Function) {
  // f(d) = 1 + 2 Y10(d) - 3 Y2-2(d): a fine map projects back onto the same coefficients,
  // to the map's midpoint-rule error (~1/H^2).
  const int w = 1024, h = 512;
  ImageRGB map(w, h);
  std::vector<double> y(9);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      evalBasisOrder2(latlong::pixelCentreDirection(i, j, w, h), std::span<double, 9>(y.data(), 9));
      map.at(i, j) = glm::vec3(float(1.0 + 2.0 * y[index(1, 0)] - 3.0 * y[index(2, -2)]));
    }
  }
  const ShRgb c = projectLatLong(map, 3);
  EXPECT_NEAR(c.coeffs[0].r, std::sqrt(4.0 * pi), 1e-4);
  EXPECT_NEAR(c.coeffs[index(1, 0)].r, 2.0, 1e-4);
  EXPECT_NEAR(c.coeffs[index(2, -2)].r, -3.0, 1e-4);
  for (int k : {1, 3, 5, 6, 7, 8, 9, 12, 15}) EXPECT_NEAR(c.coeffs[k].r, 0.0, 1e-4) << k;
}

TEST(Projection, RowsSumToTheWholeAndAChangeInRowsIsItsRowsOnly) {
  // projectLatLongRows is the projection's sum over a band of rows: the bands add up to the
  // whole, and a map changed in rows 40..59 projects onto the old coefficients minus those
  // rows' old projection plus their new one (what the bake's extraction levels use).
  ImageRGB map(128, 64);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 128; ++i) map.at(i, j) = glm::vec3(0.1f * (i % 7) + 0.01f * j, 1.0f, 0.5f);
  const ShRgb whole = projectLatLong(map, 8);
  const ShRgb top = projectLatLongRows(map, 8, -5, 20), bottom = projectLatLongRows(map, 8, 20, 99);
  ImageRGB changed = map;
  for (int j = 40; j < 60; ++j)
    for (int i = 30; i < 50; ++i) changed.at(i, j) = glm::vec3(50.0f, 0.0f, 3.0f);
  const ShRgb direct = projectLatLong(changed, 8);
  const ShRgb before = projectLatLongRows(map, 8, 40, 60),
              after = projectLatLongRows(changed, 8, 40, 60);
  for (std::size_t k = 0; k < whole.coeffs.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(top.coeffs[k][c] + bottom.coeffs[k][c], whole.coeffs[k][c], 1e-12) << k;
      EXPECT_NEAR(whole.coeffs[k][c] - before.coeffs[k][c] + after.coeffs[k][c],
                  direct.coeffs[k][c], 1e-12)
          << k;
    }
  }
  for (const glm::dvec3& c : projectLatLongRows(map, 8, 30, 30).coeffs)
    EXPECT_EQ(c, glm::dvec3(0.0));
}

TEST(Projection, IsTheSameBitsOnAnyNumberOfThreads) {
  // A bake's auto choice compares errors with a tolerance, so a last-bit difference can
  // change the order it picks: the projection (lat-long and cube) sums in a fixed order.
  ImageRGB map(256, 128);
  for (int j = 0; j < 128; ++j)
    for (int i = 0; i < 256; ++i)
      map.at(i, j) = glm::vec3(std::sin(0.37f * float(i)) + 1.3f, 0.01f * float(j), 0.5f);
  Cubemap cube(32, glm::vec3(0.0f));
  for (int f = 0; f < kCubeFaceCount; ++f)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
        cube.face(kCubeFaces[f]).at(i, j) = glm::vec3(0.1f * float(f) + 0.03f * float(i * j % 11));
  const auto project = [&](int threads) {
    tbb::task_arena arena(threads);
    std::pair<ShRgb, ShRgb> both;
    arena.execute([&] { both = {projectLatLong(map, 8), projectCubemap(cube, 8)}; });
    return both;
  };
  const auto one = project(1), two = project(2), many = project(7);
  EXPECT_EQ(one.first.coeffs, two.first.coeffs);
  EXPECT_EQ(one.first.coeffs, many.first.coeffs);
  EXPECT_EQ(one.second.coeffs, two.second.coeffs);
  EXPECT_EQ(one.second.coeffs, many.second.coeffs);
}

TEST(BruteForce, MatchesAnIndependentSupersampledSum) {
  // An independent integral of max(0, n . w) L(w): every texel split 64 x 64 into
  // sub-cells with their own exact solid angles and centre directions, no shared code
  // beyond the lat-long mapping. The reference's closed-form texel vectors agree with it.
  const int w = 16, h = 8, split = 64;
  ImageRGB map(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) map.at(i, j) = glm::vec3(float(1 + (i * 7 + j * 3) % 5));
  const std::vector<glm::dvec3> normals = {
      {0, 1, 0}, {1, 0, 0}, {0, 0, -1}, glm::normalize(glm::dvec3(0.3, -0.5, 0.8))};
  const std::vector<glm::dvec3> fast = bruteForceIrradiance(map, normals);
  for (std::size_t k = 0; k < normals.size(); ++k) {
    double sum = 0.0;
    for (int j = 0; j < h * split; ++j) {
      const double dOmega = latlong::rowTexelSolidAngle(j, w * split, h * split);
      for (int i = 0; i < w * split; ++i) {
        const glm::dvec3 d = latlong::pixelCentreDirection(i, j, w * split, h * split);
        sum += map.at(i / split, j / split).r * std::max(0.0, glm::dot(normals[k], d)) * dOmega;
      }
    }
    EXPECT_NEAR(fast[k].r, sum, 1e-4 * sum) << k;
  }
}

}  // namespace
}  // namespace envlight::sh
