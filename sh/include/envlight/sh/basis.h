// Real orthonormal spherical harmonics (docs/conventions.md).
//
// Basis: polar axis +Y (world up, the lat-long map's pole), polar angle theta from +Y,
// azimuth phi = atan2(x, -z) -- the lat-long map's own azimuth (phi = 0 looks down -Z,
// phi = pi/2 down +X, u = 0.5 + phi / (2 pi)) -- and no Condon-Shortley phase:
//   Y_l^0 = K_l^0 P_l^0(cos theta),  Y_l^m = sqrt(2) K_l^m P_l^m(cos theta) cos(m phi),
//   Y_l^-m = sqrt(2) K_l^m P_l^m(cos theta) sin(m phi),  m > 0; index k = l (l + 1) + m.
// Sharing the map's pole makes lat-long projection separable (project.cpp). In world
// coordinates of a unit direction (x, y, z) the first nine are
//   Y00 = 0.282095      Y1-1 = 0.488603 x      Y10 = 0.488603 y      Y11 = -0.488603 z
//   Y2-2 = -1.092548 x z   Y2-1 = 1.092548 x y   Y20 = 0.315392 (3 y^2 - 1)
//   Y21 = -1.092548 y z    Y22 = 0.546274 (z^2 - x^2)
// (the table of Ramamoorthi & Hanrahan 2001 with their (x, y, z) read as (-z, x, y)).
// Higher bands follow from the normalised associated-Legendre recurrence in
// basis.cpp, which is stable in double precision far beyond order 16.
#pragma once

#include <span>

#include <glm/vec3.hpp>

namespace envlight::sh {

// Number of coefficients of order L (bands 0..L).
constexpr int coefficientCount(int order) {
  return (order + 1) * (order + 1);
}
constexpr int index(int l, int m) {
  return l * (l + 1) + m;
}

// Highest order evalBasis supports (the recurrence itself has no limit; this bounds
// stack buffers and file sizes).
constexpr int kMaxOrder = 32;

// Writes Y_k(d) for k < coefficientCount(order) into `out` (size at least that).
// `d` must be unit length. Double precision throughout.
void evalBasis(int order, const glm::dvec3& d, std::span<double> out);

// The normalised associated Legendre part Lambda_l^m(theta) = K_l^m P_l^m(cos theta)
// for 0 <= m <= l <= order, at index(l, m), so that Y_l^m = sqrt(2) Lambda_l^m cos(m phi)
// (m > 0). `sinTheta` = sqrt(1 - cosTheta^2) >= 0, passed to avoid a square root.
void evalLegendre(int order, double cosTheta, double sinTheta, std::span<double> out);

// The hard-coded polynomials above for order <= 2 (the fast path for shading);
// tests hold them equal to evalBasis.
void evalBasisOrder2(const glm::dvec3& d, std::span<double, 9> out);

// Hard-coded polynomials to order 4 (25 values), written in the basis frame
// (xb, yb, zb) = (-z, x, y) as in Sloan 2008, "Stupid SH tricks", appendix, without the
// Condon-Shortley sign; tests hold them equal to evalBasis.
void evalBasisOrder4(const glm::dvec3& d, std::span<double, 25> out);

}  // namespace envlight::sh
