#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace envlight::view {

viewer::Camera cameraFor(const OrbitPose& pose, const Bounds& bounds, float fovYDegrees) {
  viewer::Camera c = viewer::Camera::framing(bounds, pose.azimuth, pose.elevation, fovYDegrees);
  const float radius = std::max(bounds.radius(), 1e-6f);
  const glm::vec3 back = c.eye - c.target;
  const float distance = glm::length(back) * pose.distanceScale;
  const glm::vec3 forward = -glm::normalize(back);
  const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
  const glm::vec3 up = glm::cross(right, forward);
  const glm::vec3 pan = radius * (pose.panX * right + pose.panY * up);
  c.target += pan;
  c.eye = c.target - forward * distance;
  // Near/far still bracket the bounding sphere, wherever the pan moved it.
  const float reach = 2.0f * radius + glm::length(pan);
  c.nearPlane = std::max(distance - reach, distance * 1e-3f);
  c.farPlane = distance + reach;
  return c;
}

void orbitBy(OrbitPose& pose, float dx, float dy) {
  pose.azimuth = std::remainder(pose.azimuth - dx * 0.3f, 360.0f);
  pose.elevation = std::clamp(pose.elevation + dy * 0.3f, -89.0f, 89.0f);
}

void panBy(OrbitPose& pose, float dx, float dy, int viewportHeight) {
  // One viewport height of drag moves the view by about the framed diameter.
  const float scale = 2.2f * pose.distanceScale / float(std::max(viewportHeight, 1));
  pose.panX = std::clamp(pose.panX - dx * scale, -100.0f, 100.0f);
  pose.panY = std::clamp(pose.panY + dy * scale, -100.0f, 100.0f);
}

void zoomBy(OrbitPose& pose, float steps) {
  pose.distanceScale = std::clamp(pose.distanceScale * std::pow(0.9f, steps), 0.05f, 20.0f);
}

void frameMesh(OrbitPose& pose) {
  pose.distanceScale = 1.0f;
  pose.panX = pose.panY = 0.0f;
}

}  // namespace envlight::view
