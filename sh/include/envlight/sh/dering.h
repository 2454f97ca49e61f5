// Deringing that keeps the irradiance: a band-limited radiance whose negative lobes (Gibbs
// ringing) are removed by changing only its bands above `keptOrder`.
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

}  // namespace envlight::sh
