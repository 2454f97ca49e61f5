// Deringing that keeps the irradiance: a band-limited radiance whose negative lobes (Gibbs
// ringing) are removed, two ways: by changing only its bands above a kept order
// (deringKeepingLowBands), or by the least change in irradiance
// (deringLeastIrradianceChange, below).
//
// Why. Irradiance is the radiance convolved with the clamped cosine, whose band factors
// A_l are pi, 2 pi / 3, pi / 4 for l = 0, 1, 2, zero for odd l >= 3 and small for even
// l >= 4 (pi / 24 at l = 4; Ramamoorthi & Hanrahan 2001, "An efficient representation for
// irradiance environment maps"). A window (window.h) scales bands 1 and 2 too: the Gaussian
// the floor needs on a map with sharp edges (a sky above a dark ground, a lit window)
// removes several percent of bands 1 and 2, and with them of the irradiance. Bands above 2
// carry the ringing but hardly any irradiance, so they are where it can be removed.
//
// How. The functions with bands 0..keptOrder fixed and no band above the order form an
// affine set A; those at or above a target a convex set B. Alternating projections
// between them (von Neumann / POCS: Bregman 1965; Youla & Webb 1982, "Image restoration by
// the method of convex projections") reach a point of their intersection when it has one
// inside: on a product grid (Gauss-Legendre in the polar angle, uniform in azimuth, exact
// for the products of two band-limited functions, so projecting onto A is one synthesis
// and one analysis), the values below the target are raised to it (over-relaxed), and the
// result projected back onto A. The target starts at zero, a margin above the floor; once
// the grid is within half the floor of it, the exact minimum over the sphere
// (sphere_minimum.h) is checked, and where the function dips between the samples below
// the floor, the target is raised by what it missed and the iteration goes on. Returns
// nothing where the iteration stalls (the floor may be out of reach with these bands
// fixed: an order-2 model of a sun, a dark room's walls beside a bright floor): the caller
// then keeps a window.
#pragma once

#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/sh/coefficients.h"

namespace envlight::sh {

// Bands 0..keptOrder of `radiance` exactly, channel c >= -floor[c] everywhere on the
// sphere (floor[c] > 0; a channel with floor <= 0 is left as it is), or nothing. A
// radiance already at or above its floors comes back unchanged. `minimum`, if given, gets
// the result's minimum over the sphere per channel (minimumPerChannel). Throws
// Error(Usage, "--window") for keptOrder < 0 or an order outside 0..kMaxOrder.
std::optional<ShRgb> deringKeepingLowBands(const ShRgb& radiance, int keptOrder,
                                           const glm::dvec3& floor, glm::dvec3* minimum = nullptr);

// Reference irradiances that weigh a change of irradiance relative to them.
struct IrradianceWeights {
  std::vector<glm::dvec3> normals;  // unit
  std::vector<double> irradiance;   // the reference at each normal (luminance)
};

// Deringing by the least change in irradiance: the coefficients nearest `radiance` in the
// norm of their irradiance (each band's change weighted by its clamped-cosine factor A_l,
// so the odd bands above 1, which carry none, are nearly free), with every channel c >=
// -floor[c] everywhere on the sphere (a channel with floor <= 0 left as it is), or
// nothing. Where deringKeepingLowBands holds bands 0..2 fixed and moves band 4 as far as
// the floor needs, this moves whatever costs the irradiance least: on a step edge at
// orders 4-8 its irradiance changes 3.7-7.6 times less
// (Dering.TheLeastIrradianceChangeIsTheSmallest).
//
// How. A convex quadratic programme: minimise |c - c0|_M^2 subject to Y(w_i) . c >=
// target at a Fibonacci sphere of directions (64 per coefficient, at least 4000), solved
// per channel by an exterior quadratic penalty whose weight grows eightfold a round, each
// round by Newton steps on the directions below the target with a backtracking line
// search. The target starts half the floor above -floor; where the exact minimum over the
// sphere (sphere_minimum.h) still dips below the floor between the directions, the target
// is raised by the miss and the programme solved again. The norm M is that of the
// irradiance change relative to `weights`' reference irradiance at its normals (dim
// directions count more, as the bake's mean relative error does; a reference at or below
// a hundredth of their mean counts as that), or over the sphere without them (or when
// their mean is not positive), plus a little (1e-4 of band 0's) of the radiance change
// itself, so that the odd bands do not wander. Nothing when the penalty stalls, the last
// rounds ill-conditioned (not seen: every function has a feasible change, a larger band
// 0). `minimum` as deringKeepingLowBands. Throws Error(Usage, "--window") for an order
// outside 0..kMaxOrder or weights with other than one irradiance per normal.
std::optional<ShRgb> deringLeastIrradianceChange(const ShRgb& radiance, const glm::dvec3& floor,
                                                 glm::dvec3* minimum = nullptr,
                                                 const IrradianceWeights* weights = nullptr);

}  // namespace envlight::sh
