// Whole-image measures the image tests assert on: mean Rec.709 luminance, and the largest
// or mean per-channel difference of two images of the same size.
#pragma once

#include <algorithm>
#include <cstddef>

#include <glm/common.hpp>

#include "envlight/core/image.h"
#include "envlight/core/luminance.h"

namespace envlight::test {

inline double meanLuminance(const ImageRGB& image) {
  double sum = 0.0;
  for (const glm::vec3& p : image.pixels) sum += double(luminance(p));
  return sum / double(std::max<std::size_t>(image.pixels.size(), 1));
}

inline double maxDifference(const ImageRGB& a, const ImageRGB& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const glm::vec3 d = glm::abs(a.pixels[i] - b.pixels[i]);
    worst = std::max({worst, double(d.x), double(d.y), double(d.z)});
  }
  return worst;
}

// Mean over pixels of the sum of the three channels' absolute differences.
inline double meanAbsDifference(const ImageRGB& a, const ImageRGB& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const glm::vec3 d = glm::abs(a.pixels[i] - b.pixels[i]);
    sum += double(d.x + d.y + d.z);
  }
  return sum / double(std::max<std::size_t>(a.pixels.size(), 1));
}

}  // namespace envlight::test
