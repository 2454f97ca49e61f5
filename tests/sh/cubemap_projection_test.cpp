#include "envlight/sh/cubemap_projection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "envlight/core/cubemap.h"
#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/project.h"
#include "tests/test_paths.h"

namespace envlight::sh {
namespace {

using std::numbers::pi;

// A cube whose texels hold f(centre direction) in every channel.
Cubemap cubeOf(int n, const std::function<double(const glm::dvec3&)>& f) {
  Cubemap c(n);
  for (CubeFace face : kCubeFaces)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        c.face(face).at(i, j) = glm::vec3(float(f(cube::texelCentreDirection(face, i, j, n))));
  return c;
}

TEST(CubemapProjection, WhiteFurnaceGivesSqrtFourPi) {
  // Exact solid angles: the constant is integrated to rounding at every size, even 1.
  // Bands 1 to 3 vanish to rounding too: odd bands cancel between opposite texels, and
  // band 2 has no function invariant under the cube's symmetry group.
  for (int n : {1, 3, 32}) {
    const ShRgb c = projectCubemap(Cubemap(n, glm::vec3(1.0f)), 3);
    EXPECT_NEAR(c.coeffs[0].r, std::sqrt(4.0 * pi), 1e-12) << n;
    EXPECT_NEAR(c.coeffs[0].b, std::sqrt(4.0 * pi), 1e-12) << n;
    for (int k = 1; k < coefficientCount(3); ++k) {
      EXPECT_NEAR(c.coeffs[k].g, 0.0, 1e-12) << n << " " << k;
    }
  }
}

TEST(CubemapProjection, FurnaceLeaksIntoCubicBandsAtSecondOrder) {
  // Bands 4, 6, 8 hold cube-invariant harmonics, which point sampling at texel centres
  // does not integrate to zero: the midpoint-rule error, O(h^2) with h = 2 / size
  // (measured: L40 = -1.67 / size^2, so the error quarters when the size doubles).
  double previous = 0.0;
  for (int n : {32, 64}) {
    const ShRgb c = projectCubemap(Cubemap(n, glm::vec3(1.0f)), 8);
    EXPECT_NEAR(c.coeffs[0].r, std::sqrt(4.0 * pi), 1e-12) << n;
    for (int k = 1; k < coefficientCount(8); ++k) {
      EXPECT_NEAR(c.coeffs[k].g, 0.0, 2.0 / (n * n)) << n << " " << k;
    }
    const double l40 = std::abs(c.coeffs[index(4, 0)].g);
    if (previous > 0.0) {
      EXPECT_NEAR(previous / l40, 4.0, 0.1);
    }
    previous = l40;
  }
}

TEST(CubemapProjection, Y10ProjectsOntoItself) {
  // f = Y10 = sqrt(3 / 4 pi) y. L10 = sum Omega Y10^2 is exact: the cube's symmetry makes
  // the sums of x^2, y^2, z^2 equal and together they are sum Omega = 4 pi, so only the
  // float storage of the texels shows. The point-sampling error appears as leakage into
  // Y30 (same symmetry), of second order: |L30| ~ 0.41 / size^2.
  auto y10 = [](const glm::dvec3& d) { return std::sqrt(3.0 / (4.0 * pi)) * d.y; };
  double previous = 0.0;
  for (int n : {16, 32, 64}) {
    const ShRgb c = projectCubemap(cubeOf(n, y10), 4);
    EXPECT_NEAR(c.coeffs[index(1, 0)].r, 1.0, 1e-6) << n;
    for (int k = 0; k < coefficientCount(4); ++k) {
      if (k == index(1, 0) || k == index(3, 0)) continue;
      EXPECT_NEAR(c.coeffs[k].r, 0.0, 1e-6) << n << " " << k;
    }
    const double leak = std::abs(c.coeffs[index(3, 0)].r);
    EXPECT_LT(leak, 0.6 / (n * n)) << n;
    if (previous > 0.0) {
      EXPECT_NEAR(previous / leak, 4.0, 0.1) << n;
    }
    previous = leak;
  }
}

TEST(CubemapProjection, AnOrder2FunctionIsRecovered) {
  // f = 1 + 2 Y1-1 - 3 Y2-2 + 0.5 Y20 on a 128 cube: each coefficient to ~1/size^2.
  auto f = [](const glm::dvec3& d) {
    std::vector<double> y(9);
    evalBasis(2, d, y);
    return 1.0 + 2.0 * y[index(1, -1)] - 3.0 * y[index(2, -2)] + 0.5 * y[index(2, 0)];
  };
  const ShRgb c = projectCubemap(cubeOf(128, f), 3);
  const double expected[16] = {
      std::sqrt(4.0 * pi), 2.0, 0, 0, -3.0, 0, 0.5, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 16; ++k) EXPECT_NEAR(c.coeffs[k].g, expected[k], 1e-3) << k;
}

TEST(CubemapProjection, AgreesWithTheLatLongProjectionOfTheSameMap) {
  // city.exr (512x256) resampled bilinearly to a 128 cube, both projected at order 4.
  // They differ by (a) the bilinear resampling, a low-pass filter whose effect on band l
  // is ~ (l h)^2 with h ~ 1/128, and (b) the cube's midpoint rule, also O(h^2). Measured,
  // max |difference| / L00 over all 25 x 3 coefficients: 4.0e-3 at size 32, 9.7e-4 at 64,
  // 2.1e-4 at 128 (second order). The bound of 1e-3 of L00 leaves a factor ~5 yet catches
  // any face, orientation or solid-angle mistake, which moves coefficients by O(L00).
  const ImageRGB map = loadImage(test::sourcePath("envmaps/city.exr")).image;
  const ShRgb ll = projectLatLong(map, 4);
  const ShRgb cc = projectCubemap(cubemapFromLatLong(map, 128), 4);
  const double scale = ll.coeffs[0].g;
  ASSERT_GT(scale, 0.0);
  double worst = 0.0;
  for (int k = 0; k < coefficientCount(4); ++k) {
    for (int ch = 0; ch < 3; ++ch) {
      const double d = std::abs(cc.coeffs[k][ch] - ll.coeffs[k][ch]) / scale;
      worst = std::max(worst, d);
      EXPECT_LT(d, 1e-3) << "k " << k << " channel " << ch;
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));  // in --gtest_output
}

TEST(CubemapProjection, BadArgumentsAreRefused) {
  EXPECT_EQ(test::errorKindOf([] { projectCubemap(Cubemap(2), -1); }), ErrorKind::Usage);
  EXPECT_EQ(test::errorKindOf([] { projectCubemap(Cubemap(2), kMaxOrder + 1); }), ErrorKind::Usage);
  EXPECT_EQ(test::errorKindOf([] { projectCubemap(Cubemap(), 2); }), ErrorKind::Input);
  Cubemap bad(4);
  bad.face(CubeFace::PosZ) = ImageRGB(4, 2);
  EXPECT_EQ(test::errorKindOf([&] { projectCubemap(bad, 2); }), ErrorKind::Input);
}

}  // namespace
}  // namespace envlight::sh
