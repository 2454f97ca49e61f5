#include "polygon_lights.h"

#include <glm/geometric.hpp>

#include "envlight/sh/polygon_light.h"

namespace envlight::view {

glm::dvec3 polygonCentre(const sh::Light& light) {
  glm::dvec3 sum(0.0);
  for (const glm::dvec3& v : light.vertices) sum += v;
  return light.vertices.empty() ? sum : sum / double(light.vertices.size());
}

void placePolygon(sh::Light& light, const glm::dvec3& centre) {
  if (light.rect) {
    sh::setRectCorners(light, centre, light.rectAxes[0], light.rectAxes[1]);
    return;
  }
  if (!light.positioned) return;  // a distant polygon's corners are directions
  const glm::dvec3 shift = centre - polygonCentre(light);
  for (glm::dvec3& v : light.vertices) v += shift;
}

sh::Light defaultRect() {
  sh::Light light;
  light.positioned = true;
  light.intensity = 5.0;
  sh::setRectCorners(light, {0.0, 2.0, 0.0}, {0.5, 0.0, 0.0}, {0.0, 0.0, 0.5});  // u x v = -y
  return light;
}

std::vector<glm::vec3> polygonMarkerPoints(const sh::Light& light, const glm::vec3& centre,
                                           float reach) {
  std::vector<glm::vec3> points;
  for (const glm::dvec3& v : light.vertices) {
    points.push_back(light.positioned ? glm::vec3(v)
                                      : centre + reach * glm::normalize(glm::vec3(v)));
  }
  return points;
}

}  // namespace envlight::view
