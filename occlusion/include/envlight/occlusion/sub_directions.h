// The sub-directions of the union kernel (docs/design.md, "The union kernel"): every
// hemisphere cell of directions.h split into q x q sub-cells of the same concentric grid,
// so each has the projected solid angle pi / (n q^2), taken as its lifted centre and a cap
// of its own solid angle. Occluders mark the sub-directions they cover; a sub-direction's
// coverage saturates at 1, so surfaces that overlap in one cell (a limb in front of a
// body) are not counted twice, and a cell's visibility is the mean over its
// sub-directions. q is chosen so that the hemisphere has about 256 sub-directions for any
// cell count (q = 4 at the default 16 cells).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "envlight/occlusion/directions.h"

namespace envlight {

struct SubDirections {
  int cells = 0;    // n, as HemisphereDirections::count
  int side = 0;     // cells per side of the square grid
  int perCell = 0;  // q * q
  // Cells per side of a block that cellOccluded blends as one (union_coverage.glsl's
  // blockCellOccluded): about 4 sub-directions across, 1 unless a cell is smaller.
  int blendSide = 1;
  // Per sub-direction, cell-major (cell k holds [k * perCell, (k + 1) * perCell)), in the
  // tangent frame (z along the normal), structure of arrays for vectorised loops.
  std::vector<float> x, y, z;
  std::vector<float> yb;  // 1 - cos of its cap's angular radius (its solid angle / 2 pi)
  std::vector<float> sb;  // sin of that radius
  // Per cell: its centre direction and the cosine / sine of an angle that bounds all of
  // its sub-caps around that direction (the cull: an occluder of angular radius a misses
  // the cell when its angle to the centre exceeds a + bound).
  std::vector<glm::vec3> cellDir;
  std::vector<float> cosBound, sinBound;
};

// The sub-cells per side of a cell for `side` x `side` cells: about 16 / side, at least 2.
int subDirectionsPerSide(int side);

// blendSide for q sub-directions per cell side (q >= 2, so at most kMaxBlendSide).
constexpr int kMaxBlendSide = 2;
int blendCellsPerSide(int q);

SubDirections makeSubDirections(const HemisphereDirections& dirs);

}  // namespace envlight
