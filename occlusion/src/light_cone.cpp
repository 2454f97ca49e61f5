#include "envlight/occlusion/light_cone.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "envlight/sh/polygon_light.h"

namespace envlight {

std::string gpuLightLimit(const sh::Light& light) {
  if (light.type != sh::LightType::Polygon ||
      light.vertices.size() <= std::size_t(kGpuPolygonCorners))
    return {};
  return "a polygon light of " + std::to_string(light.vertices.size()) +
         " corners: the GPU shading path takes at most " + std::to_string(kGpuPolygonCorners) +
         " (split it into polygons of fewer corners, or use --backend cpu)";
}

LightCone lightConeAsSeenFrom(const sh::Light& light, const glm::dvec3& probe) {
  LightCone cone;
  if (light.type == sh::LightType::Polygon)
    return polygonBoundingCone(sh::polygonAsSeenFrom(light, probe));
  const sh::CapView cap = sh::capAsSeenFrom(light, probe);
  cone.visible = cap.visible;
  cone.axis = cap.axis;
  cone.radius = cap.radius;
  return cone;
}

LightCone polygonBoundingCone(const std::vector<glm::dvec3>& corners) {
  LightCone cone;
  if (corners.size() < 3) return cone;
  // The axis: the polygon's solid-angle centroid, the direction of the integral of w over
  // it, (1/2) sum_i theta_i gamma_i (Lambert's formula without the normal,
  // polygon_light.h), signed towards the corners. The corners' mean direction would do
  // for a small light, but from under a large one its corners are nearly opposite and
  // their sum cancels: the axis would swing on the receiver's position, and the cone
  // widen past 90 degrees.
  glm::dvec3 sum(0.0), centroid(0.0);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const glm::dvec3 a = glm::normalize(corners[i]);
    const glm::dvec3 b = glm::normalize(corners[(i + 1) % corners.size()]);
    const glm::dvec3 g = glm::cross(a, b);
    const double s = glm::length(g);
    if (s > 0.0) centroid += g * (2.0 * std::asin(std::min(1.0, 0.5 * glm::length(a - b))) / s);
    sum += a;
  }
  if (glm::dot(centroid, sum) < 0.0) centroid = -centroid;
  const double length = glm::length(centroid);
  if (!(length > 0.0)) return cone;
  cone.axis = centroid / length;
  // The angle by its chord, 2 asin(|a - b| / 2): accurate for the smallest cones too, where
  // acos of a cosine near 1 keeps few digits (light_cap.glsl uses the same form in float).
  for (const glm::dvec3& c : corners) {
    const double chord = glm::length(cone.axis - glm::normalize(c));
    cone.radius = std::max(cone.radius, 2.0 * std::asin(std::min(1.0, 0.5 * chord)));
  }
  cone.visible = true;
  return cone;
}

}  // namespace envlight
