// The per-direction occlusion kernel: how much of hemisphere cell k an occluding disk
// covers, seen from a receiver (paper, sec. 3, eq. 5 -- garbled in the text and not
// dimensionless as printed; docs/design.md, "The kernel"). Derived here instead:
//
// 1. The disk (centre c, unit normal m, area A, radius r = sqrt(A / pi)) seen from the
//    receiver p at distance d subtends the solid angle of a disk of radius r_e, where
//    r_e^2 = r^2 |m . w| is the radius of its projection onto the plane normal to the
//    view direction w = (c - p) / d:  Omega = 2 pi (1 - d / sqrt(d^2 + r_e^2)).
//    That is the exact on-axis solid angle of a disk, right in the near field, and tends
//    to the form factor A |m . w| / d^2 far away. A receiver right over the disk (its foot
//    on the disk's plane inside the disk) also sees the exact sub-disk around that foot;
//    the two views are blended by solid angle.
// 2. Clipped at the receiver's tangent plane: only the part of the disk above the plane
//    occludes. Omega is scaled by the fraction of the disk's area above it (a circular
//    segment), so coplanar neighbours on a flat plane and the neighbours on a convex mesh
//    (which dip below the tangent plane) occlude nothing or next to nothing.
// 3. The silhouette is taken as a spherical cap of that solid angle, each sub-cell of a
//    cell (sub_cells.h) as a cap of its own solid angle, and the coverage is the solid
//    angle of their intersection (capIntersection) over the sub-cell's. The cheaper
//    kernels of occlusion.h's CoverageKernel take the whole cell as one cap of its solid
//    angle instead: one intersection per touched cell, exact for an occluder inside the
//    cell, off by the cell's shape (an annular sector, not a disk) at its rim.
//
// Written in float with GLM in GLSL's vocabulary (dot, sqrt, asin, clamp):
// occlusion/shaders/occlusion.comp.glsl follows it line for line and the tests hold the
// two equal.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace envlight::kernel {

constexpr float kPi = std::numbers::pi_v<float>;

// Angular radius of a cap of solid angle `omega` (0..4 pi): omega = 2 pi (1 - cos a)
// = 4 pi sin^2(a / 2), in the half-angle form that stays accurate for tiny caps.
inline float capRadius(float omega) {
  return 2.0f * std::asin(std::sqrt(std::clamp(omega / (4.0f * kPi), 0.0f, 1.0f)));
}

// Solid angle of a cap of angular radius a, accurate for tiny caps.
inline float capSolidAngle(float a) {
  const float s = std::sin(0.5f * a);
  return 4.0f * kPi * s * s;
}

// Solid angle of the intersection of two caps of angular radii a1, a2 whose centres are
// g apart (all radians). The closed form for two caps (Tovchigrechko & Vakser 2001)
// subtracts nearly equal angles when a cap is small, so it is used only when both are
// large; a GPU's acos (Mesa's is a polynomial good to ~1e-4) would otherwise turn the
// coverage of a small cell into noise. Smaller caps use well-conditioned planar forms:
//   - one cap much smaller than the other (a_small < a_large / 4): the large cap's rim is
//     a straight line across the small one, which it cuts as a circular segment;
//   - both small (a1 + a2 < 0.8): the lens of two circles in the tangent plane;
// both exact to O(a^2) of the small radius. CPU and GPU use this same piecewise form.
inline float circularSegmentFraction(float x) {  // area share of a unit disk beyond a chord at x
  x = std::clamp(x, -1.0f, 1.0f);
  return (std::acos(x) - x * std::sqrt(std::max(0.0f, 1.0f - x * x))) / kPi;
}

// The CPU's std::acos / std::asin are correct to an ulp; Mesa's GLSL acos and asin are
// polynomials good to ~1e-4, which the closed form for two large caps amplifies (three
// angles subtracted) into 1e-3 of a cell's coverage once a cell is one cap
// (CoverageKernel::Cap). occlusion.comp.glsl therefore takes both from atan (~1e-6).
// The lens of two circles of radii a1, a2 (small the smaller) g apart in the tangent
// plane, scaled to the caps' true solid angles (4 pi sin^2(a/2) vs pi a^2).
inline float planarLens(float a1, float a2, float g, float small, float smallCap) {
  const float x1 = std::clamp((g * g + a1 * a1 - a2 * a2) / (2.0f * g * a1), -1.0f, 1.0f);
  const float x2 = std::clamp((g * g + a2 * a2 - a1 * a1) / (2.0f * g * a2), -1.0f, 1.0f);
  const float k = std::max(0.0f, (-g + a1 + a2) * (g + a1 - a2) * (g - a1 + a2) * (g + a1 + a2));
  const float lens = a1 * a1 * std::acos(x1) + a2 * a2 * std::acos(x2) - 0.5f * std::sqrt(k);
  return std::clamp(lens * smallCap / (kPi * small * small), 0.0f, smallCap);
}

// The exact closed form for two caps (Tovchigrechko & Vakser 2001).
inline float capPairClosedForm(float a1, float a2, float g, float smallCap) {
  const float c1 = std::cos(a1), c2 = std::cos(a2), cg = std::cos(g);
  const float s1 = std::sin(a1), s2 = std::sin(a2), sg = std::sin(g);
  const float t0 = std::acos(std::clamp((cg - c1 * c2) / (s1 * s2), -1.0f, 1.0f));
  const float t1 = std::acos(std::clamp((c2 - cg * c1) / (sg * s1), -1.0f, 1.0f));
  const float t2 = std::acos(std::clamp((c1 - cg * c2) / (sg * s2), -1.0f, 1.0f));
  return std::clamp(2.0f * (kPi - t0 - c1 * t1 - c2 * t2), 0.0f, smallCap);
}

// The forms hand over linearly across narrow bands (segment to pair for small / large
// in [0.2, 0.25], lens to closed form for a1 + a2 in [0.6, 0.8]) instead of switching:
// at a switch the forms differ by their O(a^2) error, a few per cent, and a radius the
// CPU and the GPU round 1e-7 apart would land on different sides (1.5e-3 of a cell's
// coverage on the character with one cap per cell).
inline float capIntersection(float a1, float a2, float g) {
  if (g >= a1 + a2) return 0.0f;
  const float small = std::min(a1, a2), large = std::max(a1, a2);
  const float smallCap = capSolidAngle(small);
  if (g <= large - small) return smallCap;
  const float ratio = small / large;
  float segment = 0.0f, pair = 0.0f;
  if (ratio < 0.25f) {
    // The rim of the large cap passes (large - g) inside the small cap's centre.
    segment = smallCap * circularSegmentFraction((g - large) / small);
    if (ratio <= 0.2f) return segment;
  }
  const float u = std::clamp((a1 + a2 - 0.6f) / 0.2f, 0.0f, 1.0f);
  const float lens = u < 1.0f ? planarLens(a1, a2, g, small, smallCap) : 0.0f;
  const float exact = u > 0.0f ? capPairClosedForm(a1, a2, g, smallCap) : 0.0f;
  pair = lens + u * (exact - lens);
  if (ratio >= 0.25f) return pair;
  const float v = (ratio - 0.2f) / 0.05f;
  return segment + v * (pair - segment);
}

// Fraction of a disk's area on the positive side of a plane at signed distance `h` of
// its centre, the disk's extent along the plane normal being `reach` = r sin(beta).
inline float fractionAbovePlane(float h, float reach) {
  if (!(reach > 0.0f)) return h > 0.0f ? 1.0f : 0.0f;
  const float x = std::clamp(-h / reach, -1.0f, 1.0f);  // the chord's offset, in radii
  return (std::acos(x) - x * std::sqrt(std::max(0.0f, 1.0f - x * x))) / kPi;
}

// What a receiver sees of one occluding disk: its direction, the cap's angular radius,
// and whether it is visible at all (above the tangent plane, not degenerate).
struct DiskView {
  glm::vec3 direction{0.0f};
  float capRadius = 0.0f;
  float omega = 0.0f;  // the cap's solid angle (the union kernel takes it as it is)
  bool visible = false;
};

// `bunnell`: Bunnell 2005's element form factor (GPU Gems 2, ch. 14) in place of step 1,
// for comparison (OcclusionOptions::solidAngle): Omega = 2 pi (1 - 1 / sqrt(1 + r^2 / d^2))
// |m . w|, the on-axis disk's solid angle times the cosine at the occluder, with no sub-disk
// for a receiver over the disk. Both are exact on the disk's axis; off it, Bunnell scales
// the solid angle by the cosine where step 1 scales the radius squared.
inline DiskView viewDisk(const glm::vec3& p, const glm::vec3& n, const glm::vec3& c,
                         const glm::vec3& m, float area, bool bunnell = false) {
  // Float throughout, as occlusion.comp.glsl computes it: the CPU is the GPU's reference.
  DiskView view;
  const glm::vec3 v = c - p;
  const float d2 = glm::dot(v, v);
  if (!(d2 > 0.0f) || !(area > 0.0f)) return view;
  const float d = std::sqrt(d2);
  const glm::vec3 w = v / d;
  const float r2 = area / kPi;
  const float mn = glm::dot(m, n);
  const float sinBeta = std::sqrt(std::max(0.0f, 1.0f - mn * mn));
  const float above = fractionAbovePlane(glm::dot(v, n), std::sqrt(r2) * sinBeta);
  // Wholly below the tangent plane: so is the sub-disk of the near field. Most occluders
  // of a curved surface end here, before the costly part.
  if (!(above > 0.0f)) return view;
  if (bunnell) {
    const float hb = std::sqrt(d2 + r2);
    const float omegaB = 2.0f * kPi * (r2 / (hb * (hb + d))) * std::abs(glm::dot(m, w)) * above;
    if (!(omegaB > 0.0f)) return view;
    view.direction = w;
    view.omega = omegaB;
    view.capRadius = 2.0f * std::asin(std::sqrt(std::min(1.0f, omegaB / (4.0f * kPi))));
    view.visible = true;
    return view;
  }
  const float re2 = r2 * std::abs(glm::dot(m, w));
  // 1 - d / sqrt(d^2 + re^2) without the cancellation that loses far disks.
  const float hyp = std::sqrt(d2 + re2);
  float omega = 2.0f * kPi * (re2 / (hyp * (hyp + d))) * above;
  glm::vec3 dir = w;
  // Near field over the disk: a receiver whose foot on the disk's plane falls inside the
  // disk (radial offset rho < r) sees at least the sub-disk of radius r - rho centred at
  // the foot, exactly: 2 pi (1 - h / sqrt(h^2 + (r - rho)^2)) -- nearly a hemisphere when
  // it lies close above the disk, where the centre's grazing view sees almost nothing.
  const float hm = glm::dot(v, m);
  const glm::vec3 perp = m * hm;
  const float rho = glm::length(v - perp), r = std::sqrt(r2), h = std::abs(hm);
  if (rho < r && h > 0.0f) {
    const float rs = r - rho;
    const float nearAbove = fractionAbovePlane(glm::dot(perp, n), rs * sinBeta);
    const float hypNear = std::sqrt(h * h + rs * rs);
    const float nearOmega = 2.0f * kPi * (rs * rs / (hypNear * (hypNear + h))) * nearAbove;
    // Blend the two views by their solid angles, so the cap neither jumps between
    // directions nor between sizes as the receiver moves across the disk's rim.
    const float t = nearOmega / (nearOmega + omega);
    dir = glm::normalize((1.0f - t) * w + t * (perp / h));
    omega = std::max(omega, nearOmega);
  }
  if (!(omega > 0.0f)) return view;
  view.direction = dir;
  view.omega = omega;
  view.capRadius = 2.0f * std::asin(std::sqrt(std::min(1.0f, omega / (4.0f * kPi))));
  view.visible = true;
  return view;
}

// The angle between unit vectors from the chord, 2 asin(|a - b| / 2): acos of a dot
// product near 1 loses half its digits exactly where small caps need them.
inline float angleBetween(const glm::vec3& a, const glm::vec3& b) {
  return 2.0f * std::asin(std::min(1.0f, 0.5f * glm::length(a - b)));
}

// The cull of the cell loop: a cap of radius a (cos ca, sin sa) can touch a cell bounded by
// b around its centre only where the cosine of their centres' angle exceeds cos(a + b),
// taken from precomputed cosines; -1 (never cull) when a + b reaches pi.
inline float touchCosine(float a, float ca, float sa, float b, float cb, float sb) {
  return a + b >= kPi ? -1.0f : ca * cb - sa * sb;
}

// Coverage of a cell (unit direction `cellDir`, angular radius `cellRadius`, solid angle
// `cellOmega`) by a disk view, in [0, 1].
inline float coverage(const DiskView& view, const glm::vec3& cellDir, float cellRadius,
                      float cellOmega) {
  // The angle from the chord, 2 asin(|a - b| / 2): acos of a dot product near 1 loses
  // half its digits exactly where small caps need them.
  const float g = 2.0f * std::asin(std::min(1.0f, 0.5f * glm::length(view.direction - cellDir)));
  return std::min(1.0f, capIntersection(view.capRadius, cellRadius, g) / cellOmega);
}

}  // namespace envlight::kernel
