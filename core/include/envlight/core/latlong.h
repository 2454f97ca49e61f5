// The lat-long (equirectangular) mapping of docs/conventions.md, the single definition
// every module uses:
//   u = 0.5 + atan2(x, -z) / (2 pi),  v = acos(y) / pi,  row 0 = +Y,
// so the image centre looks down -Z, u = 0.75 down +X, u = 0.25 down -X.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace envlight::latlong {

// Unit direction -> (u, v) in [0, 1) x [0, 1]. `d` must be unit length.
glm::dvec2 directionToUv(const glm::dvec3& d);

// (u, v) -> unit direction; the inverse of directionToUv.
glm::dvec3 uvToDirection(const glm::dvec2& uv);

// Centre direction of pixel (i, j) of a width x height map.
glm::dvec3 pixelCentreDirection(int i, int j, int width, int height);

// Exact solid angle of any texel in row j: (2 pi / W) (cos theta0 - cos theta1).
// Summed over all texels it is 4 pi to rounding.
double rowTexelSolidAngle(int j, int width, int height);

}  // namespace envlight::latlong
