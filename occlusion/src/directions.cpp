#include "envlight/occlusion/directions.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"

namespace envlight {

glm::vec2 concentricSquareToDisk(glm::vec2 u) {
  const glm::vec2 p = 2.0f * u - glm::vec2(1.0f);
  if (p.x == 0.0f && p.y == 0.0f) return glm::vec2(0.0f);
  constexpr float quarterPi = std::numbers::pi_v<float> / 4.0f;
  float r, theta;
  if (std::abs(p.x) > std::abs(p.y)) {
    r = p.x;
    theta = quarterPi * (p.y / p.x);
  } else {
    r = p.y;
    theta = 2.0f * quarterPi - quarterPi * (p.x / p.y);
  }
  return r * glm::vec2(std::cos(theta), std::sin(theta));
}

glm::vec3 liftToHemisphere(glm::vec2 disk) {
  return {disk.x, disk.y, std::sqrt(std::max(0.0f, 1.0f - disk.x * disk.x - disk.y * disk.y))};
}

HemisphereDirections makeHemisphereDirections(int n) {
  const int side = int(std::lround(std::sqrt(double(std::max(n, 0)))));
  if (n < 1 || n > 64 || side * side != n) {
    throwUsageError(
        "--dirs",
        std::to_string(n) + " is not a perfect square from 1 to 64 (e.g. 4, 9, 16, 25, 36, 64)");
  }
  HemisphereDirections dirs;
  dirs.count = n;
  dirs.side = side;
  dirs.weight = std::numbers::pi_v<float> / float(n);
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      const glm::vec2 centre((i + 0.5f) / side, (j + 0.5f) / side);
      dirs.local.push_back(glm::normalize(liftToHemisphere(concentricSquareToDisk(centre))));
    }
  }
  return dirs;
}

void tangentFrame(const glm::vec3& n, glm::vec3& tangent, glm::vec3& bitangent) {
  // Project +X unless the normal is within 30 degrees of it (|n.x| > cos 30).
  const glm::vec3 reference = std::abs(n.x) < 0.8660254f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
  tangent = glm::normalize(reference - glm::dot(reference, n) * n);
  bitangent = glm::cross(n, tangent);
}

glm::vec3 worldDirection(const HemisphereDirections& dirs, int k, const glm::vec3& n) {
  glm::vec3 t, b;
  tangentFrame(n, t, b);
  const glm::vec3& l = dirs.local[k];
  return l.x * t + l.y * b + l.z * n;
}

}  // namespace envlight
