// The cone a light's shadow query runs over, as one receiver sees it (the per-light query
// of occlusion.h's coneVisibility): a cap light's own cap, and for a polygon light the cap
// that bounds its corners as seen from the receiver (docs/design.md, "Polygon lights'
// visibility"). light_cap.glsl computes the same cone on the GPU, in float.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/sh/lights.h"

namespace envlight {

// The most corners a polygon light has on the GPU path (light_cap.glsl's Light.corners);
// lights.json allows more, which the GPU path refuses (gpuLightLimit).
inline constexpr int kGpuPolygonCorners = 8;

// Why the GPU shading path cannot take `light`, or empty when it can: a polygon of more
// than kGpuPolygonCorners corners, with the way out. One wording for the pipeline's refusal
// (gpu_frame_pipeline.cpp, which knows the light's index in the lighting) and its callers'
// (cli/lighting_input.h names the lights file, the viewer its settings).
std::string gpuLightLimit(const sh::Light& light);

struct LightCone {
  bool visible = false;  // false: the receiver sees none of the light (axis, radius unused)
  glm::dvec3 axis{0.0, 1.0, 0.0};
  double radius = 0.0;  // angular radius, radians (0: a delta light)
};

// A cap light's cap (sh::capAsSeenFrom); a polygon's bounding cone (polygonBoundingCone of
// sh::polygonAsSeenFrom). Hemisphere lights are not cones: not visible.
LightCone lightConeAsSeenFrom(const sh::Light& light, const glm::dvec3& probe);

// The cap about the solid-angle centroid of the convex polygon with corners `corners`
// (vectors from the receiver) whose radius is the largest angle to a corner: it holds the
// whole polygon when that radius is at most 90 degrees (a cap that small is convex on the
// sphere, and the polygon's edges are great arcs between its corners). Not visible for
// fewer than three corners or a degenerate polygon.
LightCone polygonBoundingCone(const std::vector<glm::dvec3>& corners);

}  // namespace envlight
