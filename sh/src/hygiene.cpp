#include "envlight/sh/hygiene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "envlight/core/error.h"

namespace envlight::sh {

namespace {

// Replaces non-finite channel values by the mean of their finite 8-neighbours, sweeping
// until none is left; returns how many were replaced.
std::size_t fillNonFinite(ImageRGB& map) {
  const int w = map.width, h = map.height;
  std::size_t fixed = 0;
  for (int c = 0; c < 3; ++c) {
    bool anyFinite = false, anyBad = false;
    for (const glm::vec3& p : map.pixels) (std::isfinite(p[c]) ? anyFinite : anyBad) = true;
    if (!anyBad) continue;
    if (!anyFinite) {
      for (glm::vec3& p : map.pixels) p[c] = 0.0f, ++fixed;
      continue;
    }
    for (bool changed = true; changed;) {
      changed = false;
      std::vector<float> next(map.pixels.size());
      for (std::size_t i = 0; i < map.pixels.size(); ++i) next[i] = map.pixels[i][c];
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
          if (std::isfinite(map.at(i, j)[c])) continue;
          double sum = 0.0;
          int count = 0;
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
              const int jj = j + dj, ii = ((i + di) % w + w) % w;
              if ((di || dj) && jj >= 0 && jj < h && std::isfinite(map.at(ii, jj)[c]))
                sum += map.at(ii, jj)[c], ++count;
            }
          if (count > 0) {
            next[std::size_t(j) * w + i] = float(sum / count);
            ++fixed;
            changed = true;
          }
        }
      for (std::size_t i = 0; i < map.pixels.size(); ++i) map.pixels[i][c] = next[i];
    }
  }
  return fixed;
}

}  // namespace

HygieneReport sanitiseEnvironment(ImageRGB& map, const std::string& source, bool fixNonFinite) {
  std::size_t fixedNonFinite = fixNonFinite ? fillNonFinite(map) : 0;
  std::size_t nonFinite = 0, first = 0;
  double negativeEnergy = 0.0, totalEnergy = 0.0;
  HygieneReport report;
  for (std::size_t i = 0; i < map.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      float& v = map.pixels[i][c];
      if (!std::isfinite(v)) {
        if (nonFinite++ == 0) first = i;
        continue;
      }
      totalEnergy += std::abs(v);
      if (v < 0.0f) {
        negativeEnergy -= v;
        ++report.clampedNegatives;
        v = 0.0f;
      }
    }
  }
  if (nonFinite > 0) {
    const int w = std::max(map.width, 1);
    throwInputError(source, std::to_string(nonFinite) +
                                " non-finite (NaN/Inf) channel values, first at pixel (" +
                                std::to_string(first % w) + ", " + std::to_string(first / w) +
                                "); --fix-nonfinite replaces them by their neighbours");
  }
  report.clampedEnergyShare = negativeEnergy / std::max(totalEnergy, 1e-300);
  report.fixedNonFinite = fixedNonFinite;
  return report;
}

std::string describe(const HygieneReport& report) {
  std::string fixed;
  if (report.fixedNonFinite > 0) {
    fixed = "replaced " + std::to_string(report.fixedNonFinite) +
            " non-finite channel values by their neighbours";
  }
  if (report.clampedNegatives == 0) return fixed;
  char share[32];
  std::snprintf(share, sizeof share, "%.3g%%", 100.0 * report.clampedEnergyShare);
  return (fixed.empty() ? "" : fixed + "; ") + "clamped " +
         std::to_string(report.clampedNegatives) + " negative channel values to zero (" + share +
         " of the absolute energy)";
}

}  // namespace envlight::sh
