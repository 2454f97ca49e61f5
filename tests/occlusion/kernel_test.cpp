// The per-direction occlusion kernel (kernel.h) against closed forms: a disk's solid angle
// on and off its axis (derived and Bunnell's), and the intersection of two caps.
#include "envlight/occlusion/kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/occlusion/occlusion.h"

namespace envlight {
namespace {

TEST(Kernel, BunnellsFormFactorIsTheDiskOnItsAxisAndScalesTheSolidAngleOffIt) {
  // A disk of radius r, its centre d above the receiver: on its axis both views subtend
  // 2 pi (1 - d / sqrt(d^2 + r^2)); tilted by t, the derived view shrinks the radius squared
  // by cos t, Bunnell's the solid angle.
  const float r = 0.5f, d = 2.0f, pi = kernel::kPi;
  const glm::vec3 p(0.0f), n(0, 1, 0), c(0, d, 0);
  auto omega = [](const kernel::DiskView& v) { return kernel::capSolidAngle(v.capRadius); };
  const float onAxis = 2 * pi * (1 - d / std::sqrt(d * d + r * r));
  for (bool bunnell : {false, true}) {
    const kernel::DiskView v = kernel::viewDisk(p, n, c, {0, -1, 0}, pi * r * r, bunnell);
    ASSERT_TRUE(v.visible);
    EXPECT_NEAR(omega(v), onAxis, 1e-4f * onAxis) << bunnell;
  }
  const float t = std::numbers::pi_v<float> / 3;
  const glm::vec3 tilted(std::sin(t), -std::cos(t), 0.0f);
  const float derived = 2 * pi * (1 - d / std::sqrt(d * d + r * r * std::cos(t)));
  EXPECT_NEAR(omega(kernel::viewDisk(p, n, c, tilted, pi * r * r, false)), derived,
              1e-4f * derived);
  EXPECT_NEAR(omega(kernel::viewDisk(p, n, c, tilted, pi * r * r, true)), onAxis * std::cos(t),
              1e-4f * onAxis);
  EXPECT_EQ(parseSolidAngleModel("bunnell"), SolidAngleModel::Bunnell);
  EXPECT_EQ(solidAngleModelName(parseSolidAngleModel("disk")), "disk");
  EXPECT_THROW(parseSolidAngleModel("exact"), Error);
}

TEST(Kernel, CapIntersectionHasKnownValues) {
  const float pi = kernel::kPi;
  EXPECT_NEAR(kernel::capIntersection(pi / 2, pi / 2, pi / 2), pi,
              1e-5f);  // two hemispheres at 90 deg: a quarter sphere
  EXPECT_NEAR(kernel::capIntersection(0.3f, 0.1f, 0.05f), 2 * pi * (1 - std::cos(0.1f)),
              1e-6f);                                          // nested
  EXPECT_EQ(kernel::capIntersection(0.3f, 0.1f, 0.5f), 0.0f);  // apart
  // Two equal caps by Monte Carlo-free quadrature: integrate the indicator on a fine grid.
  const float a = 0.4f, g = 0.5f;
  double sum = 0.0;
  const int nt = 2000, np = 2000;
  for (int i = 0; i < nt; ++i) {
    const double theta = (i + 0.5) * 0.9 / nt;  // covers both caps around +Z... first cap at +Z
    for (int j = 0; j < np; ++j) {
      const double phi = (j + 0.5) * 2 * M_PI / np;
      const glm::dvec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta));
      const glm::dvec3 c2(std::sin(g), 0.0, std::cos(g));
      if (d.z >= std::cos(a) && glm::dot(d, c2) >= std::cos(a))
        sum += std::sin(theta) * (0.9 / nt) * (2 * M_PI / np);
    }
  }
  EXPECT_NEAR(kernel::capIntersection(a, a, g), sum, 2e-4);
}

}  // namespace
}  // namespace envlight
