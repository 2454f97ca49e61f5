// The random numbers of the ray-traced references: a per-receiver generator (so results
// do not depend on threads or schedule) and jittered-grid stratification of [0, 1]^2.
// Private to occlusion/src.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>

namespace envlight::sampling {

// splitmix64 (Steele, Lea & Flood 2014): a tiny generator, seeded per receiver.
class Rng {
 public:
  Rng(std::uint32_t seed, std::uint64_t index, std::uint64_t stream) {
    state_ = mix(std::uint64_t(seed) ^ (stream << 32)) ^ mix(index + 0x632be59bd9b4e019ull);
  }
  std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ull;
    return mix(state_);
  }
  float uniform() { return float(next() >> 40) * 0x1.0p-24f; }  // [0, 1)

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

// Stratification of S samples over [0, 1]^2: an m x m jittered grid when S = m^2.
struct Strata {
  int count = 1;
  int side = 0;  // m, or 0 when S is not a perfect square (plain uniform samples)
  explicit Strata(int s) : count(s) {
    const int m = int(std::lround(std::sqrt(double(s))));
    side = m * m == s ? m : 0;
  }
  glm::vec2 sample(int s, Rng& rng) const {
    const float a = rng.uniform(), b = rng.uniform();
    if (side == 0) return {a, b};
    return {(float(s % side) + a) / float(side), (float(s / side) + b) / float(side)};
  }
};

}  // namespace envlight::sampling
