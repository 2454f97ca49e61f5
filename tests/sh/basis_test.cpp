#include "envlight/sh/basis.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "envlight/core/latlong.h"
#include "envlight/sh/coefficients.h"
#include "envlight/sh/quadrature.h"

namespace envlight::sh {
namespace {

using std::numbers::pi;

// Gauss-Legendre nodes in cos(theta) times a uniform rule in phi integrate products of
// SH up to order 2N - 1 exactly (to rounding); quadrature of order 16 products needs
// N >= 17 in theta and > 32 samples in phi.
struct Quadrature {
  std::vector<glm::dvec3> directions;
  std::vector<double> weights;
};

Quadrature gaussLegendreSphere(int n) {
  const QuadratureRule rule = gaussLegendre(n);
  const std::vector<double>& x = rule.nodes;
  const std::vector<double>& w = rule.weights;
  Quadrature q;
  const int nPhi = 2 * n + 1;
  for (int i = 0; i < n; ++i) {
    const double s = std::sqrt(1.0 - x[i] * x[i]);
    for (int j = 0; j < nPhi; ++j) {
      const double phi = 2.0 * pi * j / nPhi;
      q.directions.emplace_back(s * std::cos(phi), s * std::sin(phi), x[i]);
      q.weights.push_back(w[i] * 2.0 * pi / nPhi);
    }
  }
  return q;
}

TEST(Quadrature, GaussLegendreIntegratesPolynomialsExactly) {
  const QuadratureRule rule = gaussLegendre(9);  // exact to degree 17
  for (int k = 0; k <= 17; ++k) {
    double sum = 0.0;
    for (int i = 0; i < 9; ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], k);
    EXPECT_NEAR(sum, k % 2 ? 0.0 : 2.0 / (k + 1), 1e-14) << k;
  }
}

constexpr double kOrthoTol = 1e-10;  // the bound; quadrature is exact to ~1e-14

TEST(Basis, OrthonormalToOrder16ByQuadrature) {
  const int order = 16, n = coefficientCount(order);
  const Quadrature q = gaussLegendreSphere(order + 2);
  std::vector<double> gram(std::size_t(n) * n, 0.0), y(n);
  for (std::size_t s = 0; s < q.directions.size(); ++s) {
    evalBasis(order, q.directions[s], y);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b <= a; ++b) gram[a * n + b] += q.weights[s] * y[a] * y[b];
  }
  double worst = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b <= a; ++b)
      worst = std::max(worst, std::abs(gram[a * n + b] - (a == b ? 1.0 : 0.0)));
  EXPECT_LT(worst, kOrthoTol);
}

TEST(Basis, HardCodedOrder2EqualsRecurrence) {
  const Quadrature q = gaussLegendreSphere(7);
  std::array<double, 9> fast{};
  std::vector<double> general(9);
  for (const glm::dvec3& d : q.directions) {
    evalBasisOrder2(d, fast);
    evalBasis(2, d, general);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(fast[k], general[k], 1e-14) << k;
  }
}

TEST(Basis, HardCodedOrder4EqualsRecurrence) {
  const Quadrature q = gaussLegendreSphere(9);
  std::array<double, 25> fast{};
  std::vector<double> general(25);
  for (const glm::dvec3& d : q.directions) {
    evalBasisOrder4(d, fast);
    evalBasis(4, d, general);
    for (int k = 0; k < 25; ++k) EXPECT_NEAR(fast[k], general[k], 1e-13) << k;
  }
}

TEST(Basis, ConventionPolynomialsInWorldCoordinates) {
  // Y1-1 = 0.488603 x, Y10 = 0.488603 y, Y11 = -0.488603 z, Y22 = 0.546274 (z^2 - x^2)
  // (basis.h: pole +Y, azimuth of the lat-long map).
  std::vector<double> y(9);
  evalBasis(2, {1, 0, 0}, y);
  EXPECT_NEAR(y[index(1, -1)], 0.4886025119029199, 1e-15);
  EXPECT_NEAR(y[index(2, 2)], -0.5462742152960396, 1e-15);
  evalBasis(2, {0, 1, 0}, y);
  EXPECT_NEAR(y[index(1, 0)], 0.4886025119029199, 1e-15);
  EXPECT_NEAR(y[index(2, 0)], 2.0 * 0.31539156525252005, 1e-15);
  evalBasis(2, {0, 0, 1}, y);
  EXPECT_NEAR(y[index(1, 1)], -0.4886025119029199, 1e-15);
  const double s = std::sqrt(0.5);
  evalBasis(2, {s, s, 0}, y);
  EXPECT_NEAR(y[index(2, -1)], 1.0925484305920792 * 0.5, 1e-15);
}

TEST(ClampedCosine, BandsMatchRamamoorthiHanrahan) {
  EXPECT_NEAR(clampedCosineBand(0), pi, 1e-15);
  EXPECT_NEAR(clampedCosineBand(1), 2.0 * pi / 3.0, 1e-15);
  EXPECT_NEAR(clampedCosineBand(2), pi / 4.0, 1e-15);
  EXPECT_EQ(clampedCosineBand(3), 0.0);
  EXPECT_NEAR(clampedCosineBand(4), -pi / 24.0, 1e-15);
  EXPECT_NEAR(clampedCosineBand(6), pi / 64.0, 1e-15);
}

TEST(ClampedCosine, BandsEqualTheProjectedKernel) {
  // Funk-Hecke (Ramamoorthi & Hanrahan 2001, eq. 9): A_l = sqrt(4 pi / (2l + 1)) k_l, with
  // k_l = integral over the sphere of max(0, cos theta) Y_l0 = 2 pi int_0^1 z Y_l0(z) dz, a
  // polynomial integral that Gauss-Legendre on [0, 1] computes exactly.
  const int order = 12;
  const Quadrature q = gaussLegendreSphere(order + 2);  // reuse its nodes in z only
  std::vector<double> y(coefficientCount(order));
  std::vector<double> k(order + 1, 0.0);
  const int nPhi = 2 * (order + 2) + 1;
  for (std::size_t s = 0; s < q.directions.size(); s += nPhi) {
    const double x = q.directions[s].z,
                 w = q.weights[s] * nPhi / (2.0 * pi);  // node, weight on [-1, 1]
    const double z = 0.5 * (x + 1.0);
    evalBasis(order, {std::sqrt(1.0 - z * z), z, 0.0}, y);  // pole +Y
    for (int l = 0; l <= order; ++l) k[l] += 2.0 * pi * 0.5 * w * z * y[index(l, 0)];
  }
  for (int l = 0; l <= order; ++l) {
    EXPECT_NEAR(clampedCosineBand(l), std::sqrt(4.0 * pi / (2.0 * l + 1.0)) * k[l], 1e-13) << l;
  }
}

}  // namespace
}  // namespace envlight::sh
