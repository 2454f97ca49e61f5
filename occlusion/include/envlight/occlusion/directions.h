// The n hemisphere directions of anisotropic occlusion (paper, sec. 3) and their
// weights, in a tangent frame per receiver.
//
// The paper divides the hemisphere "by a uniform grid in the xz plane" and weights each
// direction 2 pi / n times (n . w) (its eq. 3). A uniform grid on the disk lifted to the
// hemisphere is cosine distributed (Malley's method), so that weighting counts the cosine
// twice (docs/design.md, "Directions"). Here the s x s grid is mapped to the unit disk by
// the concentric map of Shirley & Chiu 1997, which preserves area, so every cell has the
// same projected solid angle pi / n; direction k is the lifted centre of cell k and the
// irradiance of radiance L is approximately sum_k (pi / n) L(w_k). A white furnace is
// exact: sum_k pi / n = pi.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace envlight {

struct HemisphereDirections {
  int count = 0;                 // n = s * s
  int side = 0;                  // s
  std::vector<glm::vec3> local;  // unit, tangent space: z along the normal
  float weight = 0.0f;           // pi / n: projected solid angle of each cell
};

// n must be a perfect square from 1 to 64 (4, 9, 16, 25, 36, 64 are the usual ones);
// throws Error(Usage, "--dirs") otherwise.
HemisphereDirections makeHemisphereDirections(int n);

// The concentric map (Shirley & Chiu 1997) from [0, 1]^2 to the unit disk, and its
// lift to the hemisphere z = sqrt(1 - x^2 - y^2).
glm::vec2 concentricSquareToDisk(glm::vec2 u);
glm::vec3 liftToHemisphere(glm::vec2 disk);

// A tangent frame for a unit normal: tangent, bitangent, normal, right-handed. The
// tangent is the world +X axis projected onto the tangent plane, or +Z where the normal
// is within 30 degrees of +-X: continuous over a mesh except across those two small
// caps, and it only turns with the normal, so it is stable under animation.
void tangentFrame(const glm::vec3& n, glm::vec3& tangent, glm::vec3& bitangent);

// Direction k of `dirs` in world space at a receiver with unit normal n.
glm::vec3 worldDirection(const HemisphereDirections& dirs, int k, const glm::vec3& n);

}  // namespace envlight
