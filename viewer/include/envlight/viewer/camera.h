// A perspective camera in the world frame of docs/conventions.md (OpenGL: looks down -Z
// with identity orientation).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "envlight/occlusion/mesh.h"

namespace envlight::viewer {

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 40.0f;
  float nearPlane = 0.01f;
  float farPlane = 100.0f;

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Looks at the bounds from azimuth/elevation (degrees; azimuth 0 = from +Z) so the
  // bounding sphere fills the vertical field of view with a small margin.
  static Camera framing(const Bounds& bounds, float azimuthDegrees = 30.0f,
                        float elevationDegrees = 20.0f, float fovYDegrees = 40.0f);
};

}  // namespace envlight::viewer
