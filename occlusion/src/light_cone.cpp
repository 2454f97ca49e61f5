#include "envlight/occlusion/light_cone.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "envlight/sh/polygon_light.h"

namespace envlight {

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
  glm::dvec3 sum(0.0);
  for (const glm::dvec3& c : corners) sum += glm::normalize(c);
  const double length = glm::length(sum);
  if (!(length > 0.0)) return cone;
  cone.axis = sum / length;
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
