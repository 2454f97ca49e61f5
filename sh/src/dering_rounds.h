// The rounds both derings of dering.h share. Each solves a channel for a target on a set
// of samples; between the samples a band-limited function dips a little lower than at
// them, so the exact minimum over the sphere (sphere_minimum.h) is checked after each
// round, and a channel still below its floor is solved again with its target raised.
#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/sh/coefficients.h"
#include "envlight/sh/sphere_minimum.h"

namespace envlight::sh::detail {

// `radiance` with every channel c >= -floor[c] over the sphere (a channel with floor <= 0
// left as it is), unchanged where it already is, or nothing. Each round calls
// solve(channel, round, exactMinimum, coefficients) for each channel below its floor, the
// one furthest below first (where one gives up, the others are moot); it changes that
// channel's coefficients in place, from the last round's, and returns false to give up.
// `minimum`, if given, gets the result's minimum per channel (minimumPerChannel).
template <typename Solve>
std::optional<ShRgb> liftToFloor(const ShRgb& radiance, const glm::dvec3& floor,
                                 glm::dvec3* minimum, int rounds, Solve&& solve) {
  glm::dvec3 after = minimumPerChannel(radiance);
  if (minimum) *minimum = after;
  // A NaN minimum counts as below: it must not pass for a function at its floor.
  const auto below = [&](int ch) { return floor[ch] > 0.0 && !(after[ch] >= -floor[ch]); };
  if (!below(0) && !below(1) && !below(2)) return radiance;
  ShRgb out = radiance;
  std::vector<double> c(out.coeffs.size());
  for (int round = 0; round < rounds; ++round) {
    std::array<int, 3> channels = {0, 1, 2};
    std::sort(channels.begin(), channels.end(),
              [&](int a, int b) { return after[a] + floor[a] < after[b] + floor[b]; });
    bool done = true;
    for (int ch : channels) {
      if (!below(ch)) continue;
      done = false;
      for (std::size_t k = 0; k < c.size(); ++k) c[k] = out.coeffs[k][ch];
      if (!solve(ch, round, after[ch], c)) return std::nullopt;
      for (std::size_t k = 0; k < c.size(); ++k) out.coeffs[k][ch] = c[k];
    }
    if (done) return out;
    after = minimumPerChannel(out);
    if (minimum) *minimum = after;
  }
  if (below(0) || below(1) || below(2)) return std::nullopt;
  return out;
}

}  // namespace envlight::sh::detail
