// Shading with anisotropic occlusion (paper, sec. 3, eq. 2-4, with the weights of
// directions.h): per receiver, Lambertian exit radiance
//   Lo = (a / pi) [ E(n) S_V / S_1  +  sum_lights E_l(n) V_l ],
//   S_V = sum_k (pi / n) L~(w_k) V_k,  S_1 = the same with V = 1,
// where E is the exact SH irradiance, L~ the SH radiance pre-filtered by a cap of one
// cell's solid angle (so the n samples see the light of their whole cell, not an aliased
// point), V_k the cell's visibility, E_l a light's exact irradiance and V_l its own
// occlusion query. The paper's sum S_V alone is E(n) only to the quadrature error of n
// samples; the ratio keeps its directional weighting and makes unoccluded receivers exact.
// A white furnace (L = 1, V = 1, a = 1) gives exactly 1.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/core/cubemap.h"
#include "envlight/occlusion/directions.h"
#include "envlight/sh/accuracy.h"

namespace envlight {

enum class ShadingMode {
  None,   // unshadowed: (a / pi) (E_sh(n) + sum E_l(n))
  Ao,     // scalar: (a / pi) (E_sh(n) AO + sum E_l(n) V_l)
  Aniso,  // per direction, as above (the paper)
};

// "none" | "ao" | "aniso"; throws Error(Usage, "--mode").
ShadingMode parseShadingMode(const std::string& name);

// The SH radiance pre-filtered for n directions: each band scaled by the zonal
// coefficients of a unit cap of solid angle 2 pi / n (about a cell), normalised to keep
// band 0.
sh::ShRgb prefilterForCells(const sh::ShRgb& radiance, int cellCount);

// The paper's way of lighting the n directions (sec. 3): a radiance cubemap sampled at
// each w_k, here the cell-prefiltered SH radiance (prefilterForCells) baked into a cube of
// face size `size` (core/cubemap.h's OpenGL layout). Against evaluating the SH at w_k it
// trades an O(order^2) sum per direction for one bilinear lookup; any other cube (a
// prefiltered full-resolution map, say) can stand in for it.
Cubemap cellRadianceCubemap(const sh::LightingModel& lighting, int cellCount, int size);

struct ShadingInput {
  const sh::LightingModel* lighting = nullptr;  // residual SH + analytic lights
  float albedo = 0.8f;
  ShadingMode mode = ShadingMode::Aniso;
  // Aniso: L~(w_k) from this cube (bilinear, sampleCubemap) instead of the SH; the exact
  // SH irradiance E(n) still scales the ratio. Null: the SH.
  const Cubemap* radianceCube = nullptr;
};

// positions/normals per receiver; visibility receivers x dirs.count; ao per receiver;
// lightVisibility[l][receiver] for each light of the model (1 = unshadowed).
std::vector<glm::vec3> shadeReceivers(const ShadingInput& input,
                                      const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::vec3>& normals,
                                      const HemisphereDirections& dirs,
                                      const std::vector<float>& visibility,
                                      const std::vector<float>& ao,
                                      const std::vector<std::vector<float>>& lightVisibility);

}  // namespace envlight
