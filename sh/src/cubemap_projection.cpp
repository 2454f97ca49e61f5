#include "envlight/sh/cubemap_projection.h"

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "envlight/core/error.h"
#include "envlight/sh/basis.h"
#include "row_blocks.h"

namespace envlight::sh {

ShRgb projectCubemap(const Cubemap& cube, int order) {
  if (order < 0 || order > kMaxOrder) {
    throwUsageError("order", "SH order must be in [0, " + std::to_string(kMaxOrder) + "], got " +
                                 std::to_string(order));
  }
  if (!cube.valid()) {
    throwInputError("", "cannot project the cubemap: its faces are not all " +
                            std::to_string(cube.size) + "x" + std::to_string(cube.size));
  }
  const int n = cube.size, count = coefficientCount(order);

  // Solid angles depend on (i, j) only, the same on all six faces: one table per cube.
  std::vector<double> solidAngle(std::size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) solidAngle[std::size_t(j) * n + i] = cube::texelSolidAngle(i, j, n);

  // Face rows (6 n in all) in a fixed order (row_blocks.h). The texel values are floats;
  // everything from the weight on is double.
  std::vector<glm::dvec3> total = detail::sumRowBlocks(
      0, kCubeFaceCount * n, count, [&](int firstRow, int endRow, std::vector<glm::dvec3>& acc) {
        std::array<double, coefficientCount(kMaxOrder)> y{};
        for (int r = firstRow; r < endRow; ++r) {
          const CubeFace face = kCubeFaces[r / n];
          const int j = r % n;
          const ImageRGB& img = cube.face(face);
          for (int i = 0; i < n; ++i) {
            evalBasis(order, cube::texelCentreDirection(face, i, j, n), y);
            const double w = solidAngle[std::size_t(j) * n + i];
            const glm::dvec3 weighted = glm::dvec3(img.at(i, j)) * w;
            for (int k = 0; k < count; ++k) acc[k] += weighted * y[k];
          }
        }
      });
  ShRgb result(order);
  result.coeffs = std::move(total);
  return result;
}

}  // namespace envlight::sh
