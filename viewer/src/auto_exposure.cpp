#include "envlight/viewer/auto_exposure.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "envlight/core/luminance.h"

namespace envlight::viewer {

double logAverageLuminance(const std::vector<glm::vec3>& positions,
                           const std::vector<glm::uvec3>& triangles,
                           const std::vector<glm::vec3>& vertexRadiance,
                           std::size_t triangleCount) {
  std::vector<double> weight(positions.size(), 0.0);
  for (std::size_t i = 0; i < std::min(triangleCount, triangles.size()); ++i) {
    const glm::uvec3& t = triangles[i];
    if (t.x >= positions.size() || t.y >= positions.size() || t.z >= positions.size()) continue;
    const double a = 0.5 * double(glm::length(glm::cross(positions[t.y] - positions[t.x],
                                                         positions[t.z] - positions[t.x])));
    for (int k = 0; k < 3; ++k) weight[t[k]] += a / 3.0;
  }
  const std::size_t n = std::min(positions.size(), vertexRadiance.size());
  double total = 0.0, mean = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    const double y = luminance(glm::dvec3(vertexRadiance[v]));
    if (!std::isfinite(y)) continue;
    if (weight[v] == 0.0) continue;
    total += weight[v];
    mean += weight[v] * std::max(y, 0.0);
  }
  if (!(total > 0.0) || !(mean > 0.0)) return 0.0;
  const double floor = 1e-6 * mean / total;
  double logSum = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    const double y = luminance(glm::dvec3(vertexRadiance[v]));
    if (std::isfinite(y) && weight[v] > 0.0) logSum += weight[v] * std::log(std::max(y, floor));
  }
  return std::exp(logSum / total);
}

float autoExposureEv(const std::vector<glm::vec3>& positions,
                     const std::vector<glm::uvec3>& triangles,
                     const std::vector<glm::vec3>& vertexRadiance, std::size_t triangleCount) {
  const double key = logAverageLuminance(positions, triangles, vertexRadiance, triangleCount);
  return key > 0.0 ? float(std::log2(kMidGrey / key)) : 0.0f;
}

}  // namespace envlight::viewer
