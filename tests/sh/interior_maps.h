// Synthetic interiors lit through windows, for the extraction and auto-bake tests: a dim
// room (walls, a brighter floor, a ceiling, a little texture) and windows, rectangles in
// azimuth (phi = atan2(x, -z), docs/conventions.md) and elevation, in degrees, brighter
// towards their tops as a sky is and parted into panes by mullions.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "envlight/core/image.h"
#include "envlight/core/latlong.h"

namespace envlight::test {

struct Window {
  double azimuth0, azimuth1, elevation0, elevation1;  // degrees
  glm::vec3 radiance;                                 // at its foot; 1.3x at its top
  std::vector<double> mullionAzimuths = {}, mullionElevations = {};
  double mullionWidth = 2.0;  // degrees
};

struct Sun {
  double azimuth, elevation, radius;  // degrees
  float radiance;
};

inline ImageRGB interior(const std::vector<Window>& windows, const std::vector<Sun>& suns = {},
                         int width = 512) {
  constexpr double degree = std::numbers::pi / 180.0;
  ImageRGB map(width, width / 2);
  for (int j = 0; j < map.height; ++j)
    for (int i = 0; i < map.width; ++i) {
      const glm::dvec3 d = latlong::pixelCentreDirection(i, j, map.width, map.height);
      const double elevation = std::asin(std::clamp(d.y, -1.0, 1.0)) / degree;
      const double azimuth = std::atan2(d.x, -d.z) / degree;
      const glm::vec3 room = elevation > 40.0    ? glm::vec3(0.05f)
                             : elevation < -30.0 ? glm::vec3(0.09f, 0.07f, 0.05f)
                                                 : glm::vec3(0.04f, 0.035f, 0.03f);
      glm::vec3 c = room * float(1.0 + 0.15 * std::sin(0.07 * i) * std::cos(0.05 * j));
      for (const Window& w : windows) {
        if (azimuth < w.azimuth0 || azimuth > w.azimuth1 || elevation < w.elevation0 ||
            elevation > w.elevation1)
          continue;
        const auto onMullion = [&](const std::vector<double>& at, double x) {
          return std::any_of(at.begin(), at.end(),
                             [&](double m) { return std::abs(x - m) < 0.5 * w.mullionWidth; });
        };
        if (onMullion(w.mullionAzimuths, azimuth) || onMullion(w.mullionElevations, elevation))
          continue;
        const double up = (elevation - w.elevation0) / (w.elevation1 - w.elevation0);
        c = w.radiance * float(1.0 + 0.3 * up);
      }
      for (const Sun& s : suns) {
        const glm::dvec3 axis(std::cos(s.elevation * degree) * std::sin(s.azimuth * degree),
                              std::sin(s.elevation * degree),
                              -std::cos(s.elevation * degree) * std::cos(s.azimuth * degree));
        if (glm::dot(d, axis) >= std::cos(s.radius * degree)) c = glm::vec3(s.radiance);
      }
      map.at(i, j) = c;
    }
  return map;
}

}  // namespace envlight::test
