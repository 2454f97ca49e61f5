// Lighting models the GPU shading tests share: an SH sky, and the sky with one light of
// each kind the cone query supports.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>

#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/polygon_light.h"

namespace envlight::test {

// A sky-like order-4 environment: bright above, coloured, with every band and both
// signs of m present, and a window so windowedResidual matters.
inline sh::LightingModel sky() {
  sh::LightingModel model;
  model.residual = sh::ShRgb(4);
  model.residual.coeffs[0] = {2.0, 1.8, 1.6};
  model.residual.coeffs[sh::index(1, 0)] = {1.0, 1.0, 1.3};    // +Y: the sky
  model.residual.coeffs[sh::index(1, 1)] = {-0.3, -0.1, 0.0};  // towards +Z
  model.residual.coeffs[sh::index(1, -1)] = {0.2, 0.25, 0.1};  // towards +X
  model.residual.coeffs[sh::index(2, -2)] = {0.15, 0.1, 0.05};
  model.residual.coeffs[sh::index(2, 0)] = {0.3, 0.2, 0.1};
  model.residual.coeffs[sh::index(2, 1)] = {-0.1, 0.05, 0.1};
  model.residual.coeffs[sh::index(3, -3)] = {0.05, 0.04, 0.03};
  model.residual.coeffs[sh::index(3, 2)] = {-0.06, 0.02, 0.05};
  model.residual.coeffs[sh::index(4, 0)] = {0.05, 0.05, 0.02};
  model.residual.coeffs[sh::index(4, -3)] = {0.03, -0.02, 0.01};
  model.window = {1.0, 0.95, 0.85, 0.7, 0.5};
  return model;
}

// sky() plus one light of each kind the cone query supports (docs/cli.md's lights.json),
// polygons included.
inline sh::LightingModel skyWithLights() {
  sh::LightingModel model = sky();
  sh::Light directional;
  directional.direction = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
  directional.color = {1.0, 0.95, 0.9};
  directional.intensity = 3.0;
  sh::Light sun;
  sun.type = sh::LightType::Sphere;
  sun.direction = glm::normalize(glm::dvec3(0.0, 1.0, 1.0));
  sun.angularRadius = 0.27 * 3.14159265358979 / 180.0;
  sun.intensity = 20.0;
  sh::Light bulb;
  bulb.type = sh::LightType::Sphere;
  bulb.positioned = true;
  bulb.position = {2.0, 3.0, 0.0};
  bulb.radius = 0.5;
  bulb.intensity = 40.0;
  sh::Light point;
  point.type = sh::LightType::Point;
  point.positioned = true;
  point.position = {0.0, 2.0, 1.0};
  point.intensity = 10.0;
  sh::Light spot;
  spot.type = sh::LightType::Spot;
  spot.positioned = true;
  spot.position = {0.0, 4.0, 0.0};
  spot.spotAxis = {0.0, -1.0, 0.0};
  spot.coneAngle = 30.0 * 3.14159265358979 / 180.0;
  spot.intensity = 50.0;
  // A positioned rect above the scenes, facing down, and a distant pentagon of directions
  // (polygon_light.h): the polygon lights' bounding cones and Lambert's irradiance.
  sh::Light rect;
  rect.positioned = true;
  rect.intensity = 30.0;
  rect.color = {0.9, 1.0, 0.8};
  sh::setRectCorners(rect, {0.5, 3.0, 0.3}, {0.8, 0.0, 0.0}, {0.0, 0.0, 0.5});
  sh::Light pentagon;
  pentagon.type = sh::LightType::Polygon;
  pentagon.intensity = 50.0;
  const glm::dvec3 axis = glm::normalize(glm::dvec3(-0.5, 1.0, 0.3));
  const glm::dvec3 t = glm::normalize(glm::cross(axis, glm::dvec3(0.0, 0.0, 1.0)));
  const glm::dvec3 b = glm::cross(axis, t);
  for (int i = 0; i < 5; ++i) {
    const double a = 2.0 * 3.14159265358979 * i / 5.0;
    pentagon.vertices.push_back(axis + 0.18 * (std::cos(a) * t + std::sin(a) * b));
  }
  model.lights = {directional, sun, bulb, point, spot, rect, pentagon};
  return model;
}

}  // namespace envlight::test
