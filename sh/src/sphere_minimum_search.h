// The search for the minimum over the sphere of a band-limited function, shared by
// minimumOverSphere (sphere_minimum.h) and autoWindow (window.cpp), which searches many
// windowed versions of one function and restarts each search where the last one ended.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/sh/coefficients.h"

namespace envlight::sh::detail {

// A point where an earlier search's Newton run ended, kept for the next one.
struct Seed {
  glm::dvec3 where;
  int channel;
  double value;
};

struct ChannelMinimum {
  double value = std::numeric_limits<double>::infinity();
  glm::dvec3 where{0, 1, 0};
};

// What the search is for: the overall minimum, each channel's minimum, or only whether
// any value is below a level (stopping at the first one found).
enum class Goal { Overall, PerChannel, BelowLevel };

// The grid samples of one function, every band apart, so that windowed versions of it are
// evaluated on the grid in one pass (sphere_minimum.cpp).
class SphereSampler;

class MinimumSearch {
 public:
  explicit MinimumSearch(const ShRgb& sh);
  ~MinimumSearch();
  MinimumSearch(const MinimumSearch&) = delete;
  MinimumSearch& operator=(const MinimumSearch&) = delete;

  // Minima of applyWindow(sh, w) over the sphere (sphere_minimum.cpp, searchMinima); end
  // points are appended to `seeds` when given, and the search starts from them.
  std::array<ChannelMinimum, 3> search(const std::vector<double>& w, const ShRgb& windowed,
                                       Goal goal, double level = 0.0,
                                       std::vector<Seed>* seeds = nullptr) const;

 private:
  std::unique_ptr<SphereSampler> sampler_;
};

}  // namespace envlight::sh::detail
