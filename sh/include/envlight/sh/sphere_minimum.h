// The minimum of a band-limited function over the whole sphere: what ringing is measured
// by (a reconstruction's negative lobes) and what autoWindow (window.h) searches on.
#pragma once

#include <glm/vec3.hpp>

#include "envlight/sh/coefficients.h"

namespace envlight::sh {

// The smallest value any of the three channels takes over the whole sphere, and in `where`
// (if given) the unit direction where it does. Dense product-grid sampling sized to the
// order (spacing pi / (4 (L + 1)), so every direction is within ~0.55 / (L + 1) of a
// sample), then damped Newton on the sphere from every sample that could be the nearest
// one of a minimum lower than the best found: a minimum along one of the grid's lines
// (which keeps the floor of troughs narrower than the grid) whose local quadratic model,
// with a safety factor, can reach that low. The value is an exact evaluation at the point
// found, so it is never below the true minimum by more than rounding; it was checked
// against 10^6-direction sampling for maps and synthetic suns at orders 1-32.
double minimumOverSphere(const ShRgb& sh, glm::dvec3* where = nullptr);

// The same per channel: (min r, min g, min b), each over the sphere.
glm::dvec3 minimumPerChannel(const ShRgb& sh);

}  // namespace envlight::sh
