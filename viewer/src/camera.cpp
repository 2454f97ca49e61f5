#include "envlight/viewer/camera.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace envlight::viewer {

glm::mat4 Camera::view() const {
  return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

Camera Camera::framing(const Bounds& bounds, float azimuthDegrees, float elevationDegrees,
                       float fovYDegrees) {
  Camera c;
  c.fovYDegrees = fovYDegrees;
  c.target = bounds.centre();
  const float radius = std::max(bounds.radius(), 1e-6f);
  const float distance = 1.1f * radius / std::sin(0.5f * glm::radians(fovYDegrees));
  const float az = glm::radians(azimuthDegrees), el = glm::radians(elevationDegrees);
  c.eye = c.target + distance * glm::vec3(std::sin(az) * std::cos(el), std::sin(el),
                                          std::cos(az) * std::cos(el));
  // Near/far bracket the bounding sphere: depth precision scales with the mesh.
  c.nearPlane = std::max(distance - 2.0f * radius, distance * 1e-3f);
  c.farPlane = distance + 2.0f * radius;
  return c;
}

}  // namespace envlight::viewer
