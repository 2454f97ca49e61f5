// The exposure of a first picture that is neither blown out nor black: the lit mesh's
// log-average luminance (Reinhard et al. 2002, "Photographic tone reproduction", eq. 1,
// the "key" of the scene) put at mid-grey, 0.18. What `envlight render` and envlight-view
// use unless --exposure is given.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace envlight::viewer {

inline constexpr double kMidGrey = 0.18;

// exp(sum_v w_v log(max(Y_v, floor)) / sum_v w_v) over the mesh's vertices, Y the Rec.709
// luminance of their radiance and w_v a third of the area of the triangles around each
// (so dense regions do not outweigh large ones). The floor (1e-6 of the mean luminance)
// keeps a black vertex from sending the average to zero. 0 for no lit area. Only the
// first `triangleCount` triangles count: a ground appended to the mesh (occlusion/ground.h)
// is left out, so the picture is exposed for the mesh.
double logAverageLuminance(const std::vector<glm::vec3>& positions,
                           const std::vector<glm::uvec3>& triangles,
                           const std::vector<glm::vec3>& vertexRadiance,
                           std::size_t triangleCount = SIZE_MAX);

// log2(kMidGrey / logAverageLuminance), in EV; 0 when there is nothing lit to expose for.
// Scaling all radiance by s shifts it by -log2(s) exactly, so the picture is the same.
float autoExposureEv(const std::vector<glm::vec3>& positions,
                     const std::vector<glm::uvec3>& triangles,
                     const std::vector<glm::vec3>& vertexRadiance,
                     std::size_t triangleCount = SIZE_MAX);

}  // namespace envlight::viewer
