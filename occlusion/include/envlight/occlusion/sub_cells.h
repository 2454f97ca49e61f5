// The hemisphere cells as the occlusion kernel sees them, shared by the CPU and GPU
// paths (the GPU uploads these tables).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "envlight/occlusion/directions.h"

namespace envlight {

// The cells as the kernel sees them. A cell of the concentric grid is a curved
// annular sector, far from round: near the horizon it spans a wide range of elevations.
// Each cell is therefore split into kSub x kSub sub-cells of equal projected solid angle,
// each taken as a cap of its own solid angle, and the cell's coverage is the mean of its
// sub-cells' coverages (a cap of the whole cell's solid angle misjudges the coverage of a
// large occluder by up to 0.17 AO, 3 x 3 sub-cells by 0.03; 5 x 5 keep the closed-form
// case within 2%). A bounding cone per cell skips the cells an occluder cannot touch.
inline constexpr int kSub = 5;

struct SubCells {
  std::vector<glm::vec3> local;  // tangent space, kSub^2 per cell, cell-major
  std::vector<float> radius, omega;
  std::vector<float>
      cellBound;  // per cell: angle from its centre direction that bounds its sub-caps
  // Per cell, for the cheap kernels (CoverageKernel::Cap, Adaptive): the cell as ONE cap
  // of its whole solid angle (the sum of its sub-cells') around its centre direction,
  // and cos / sin of cellBound, so that the cull costs one trig pair per occluder
  // instead of a cos per cell (cos(a + b) = cos a cos b - sin a sin b).
  std::vector<float> cellRadius, cellOmega, cosBound, sinBound;
};

SubCells makeSubCells(const HemisphereDirections& dirs);

}  // namespace envlight
