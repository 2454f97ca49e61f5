#include "envlight/occlusion/sub_directions.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace envlight {

int subDirectionsPerSide(int side) {
  return std::max(2, int(std::lround(16.0 / std::max(side, 1))));
}

int blendCellsPerSide(int q) {
  return std::clamp(int(std::lround(4.0 / std::max(q, 1))), 1, kMaxBlendSide);
}

SubDirections makeSubDirections(const HemisphereDirections& dirs) {
  SubDirections s;
  const int side = dirs.side, q = subDirectionsPerSide(side), m = side * q;
  s.cells = dirs.count;
  s.side = side;
  s.perCell = q * q;
  s.blendSide = blendCellsPerSide(q);
  // Every sub-cell has the same projected solid angle (the concentric map preserves
  // area); its solid angle is that over the cosine at its centre.
  const double projected = std::numbers::pi / double(m * m);
  for (int k = 0; k < dirs.count; ++k) {
    const int ci = k % side, cj = k / side;
    double bound = 0.0;
    for (int b = 0; b < q; ++b) {
      for (int a = 0; a < q; ++a) {
        const glm::vec2 u((float(ci * q + a) + 0.5f) / float(m),
                          (float(cj * q + b) + 0.5f) / float(m));
        const glm::vec3 d = glm::normalize(liftToHemisphere(concentricSquareToDisk(u)));
        const double omega = projected / std::max(double(d.z), 1e-3);
        const double yb = omega / (2.0 * std::numbers::pi);  // 1 - cos b
        const double radius = std::acos(1.0 - yb);
        s.x.push_back(d.x);
        s.y.push_back(d.y);
        s.z.push_back(d.z);
        s.yb.push_back(float(yb));
        s.sb.push_back(float(std::sin(radius)));
        const double angle =
            std::acos(std::clamp(double(glm::dot(d, dirs.local[std::size_t(k)])), -1.0, 1.0));
        bound = std::max(bound, angle + radius);
      }
    }
    // A little slack: the cull must never cut a coverage the loop would find (float).
    bound += 1e-3;
    s.cellDir.push_back(dirs.local[std::size_t(k)]);
    s.cosBound.push_back(float(std::cos(bound)));
    s.sinBound.push_back(float(std::sin(bound)));
  }
  return s;
}

}  // namespace envlight
