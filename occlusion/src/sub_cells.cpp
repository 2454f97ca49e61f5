#include "envlight/occlusion/sub_cells.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "envlight/occlusion/kernel.h"

namespace envlight {

SubCells makeSubCells(const HemisphereDirections& dirs) {
  SubCells cells;
  const int s = dirs.side, m = s * kSub;
  const float subWeight = dirs.weight / float(kSub * kSub);
  for (int k = 0; k < dirs.count; ++k) {
    const int ci = k % s, cj = k / s;
    for (int b = 0; b < kSub; ++b)
      for (int a = 0; a < kSub; ++a) {
        const glm::vec2 u((ci * kSub + a + 0.5f) / m, (cj * kSub + b + 0.5f) / m);
        const glm::vec3 d = glm::normalize(liftToHemisphere(concentricSquareToDisk(u)));
        const float omega = subWeight / std::max(d.z, 1e-3f);  // projected solid angle / cos
        cells.local.push_back(d);
        cells.omega.push_back(omega);
        cells.radius.push_back(kernel::capRadius(omega));
      }
    float bound = 0.0f;
    for (std::size_t q = std::size_t(k) * kSub * kSub; q < cells.local.size(); ++q) {
      const float angle =
          std::acos(std::clamp(glm::dot(cells.local[q], dirs.local[k]), -1.0f, 1.0f));
      bound = std::max(bound, angle + cells.radius[q]);
    }
    float omega = 0.0f;
    for (std::size_t q = std::size_t(k) * kSub * kSub; q < cells.local.size(); ++q)
      omega += cells.omega[q];
    cells.cellOmega.push_back(omega);
    cells.cellRadius.push_back(kernel::capRadius(omega));
    // The bound must also hold the cell's own cap (the cheap kernels), or the cull would
    // cut a coverage that is not yet 0 and CPU and GPU rounding could flip it.
    bound = std::max(bound, cells.cellRadius.back());
    cells.cellBound.push_back(bound);
    cells.cosBound.push_back(std::cos(bound));
    cells.sinBound.push_back(std::sin(bound));
  }
  return cells;
}

}  // namespace envlight
