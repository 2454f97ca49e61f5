// Ray-traced ground truth for shading: the exit radiance of a Lambertian receiver,
// (albedo / pi) * integral of L(w) V(w) max(0, n . w) dw, with V traced by Embree. Two
// lightings, so that occlusion error and lighting-representation error can be reported
// apart (issue: "occlusion error and lighting-representation error separately"):
//  - the full-resolution environment map itself (piecewise constant per texel), by
//    multiple importance sampling of the map (luminance x texel solid angle) and of the
//    cosine lobe, balance heuristic (Veach 1997, ch. 9); suns of 10^4 x the mean are
//    found by the map strategy, dark skies over open receivers by the cosine strategy;
//  - a LightingModel (SH residual + analytic lights, what envlight shades with): the SH
//    part by cosine-weighted rays, each light by traceLightVisibility.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "envlight/core/image.h"
#include "envlight/occlusion/ray_reference.h"
#include "envlight/sh/accuracy.h"

namespace envlight {

struct RayShadingOptions {
  int samples = 256;  // per receiver and strategy (a perfect square is stratified)
  float albedo = 0.8f;
  int lightRays = 64;        // per analytic light (LightingModel only)
  RayReferenceOptions rays;  // offset and seed; raysPerCell is not used
};

// Exit radiance per receiver under the lat-long `environment` (scene-linear, finite,
// non-negative). Throws Error(Usage) for mismatched sizes, samples < 1, an empty map.
std::vector<glm::vec3> traceEnvironmentShading(const RayScene& scene,
                                               const std::vector<glm::vec3>& positions,
                                               const std::vector<glm::vec3>& normals,
                                               const ImageRGB& environment,
                                               const RayShadingOptions& options);

// Exit radiance per receiver under `model`: its windowed SH residual (clamped at zero, as
// envlight's shading clamps it) plus each analytic light with its traced visibility.
std::vector<glm::vec3> traceModelShading(const RayScene& scene,
                                         const std::vector<glm::vec3>& positions,
                                         const std::vector<glm::vec3>& normals,
                                         const sh::LightingModel& model,
                                         const RayShadingOptions& options);

}  // namespace envlight
