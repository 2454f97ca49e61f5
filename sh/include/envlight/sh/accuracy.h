// Ground truth and error measures for baked lighting: the brute-force irradiance
// integral of an image, and the irradiance error of an SH model against it.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "envlight/core/image.h"
#include "envlight/sh/coefficients.h"
#include "envlight/sh/lights.h"

namespace envlight::sh {

// n nearly uniform unit directions (the Fibonacci lattice): test normals.
std::vector<glm::dvec3> fibonacciSphere(int n);

// n nearly uniform unit directions in antipodal pairs: the upper half of the Fibonacci
// lattice of 2 ceil(n / 2) points, then the negations of its first floor(n / 2). The
// irradiance at -d is that at d minus d . (the map's first moment), exactly, so a reference
// integrates only half of them (hierarchicalIrradiance): the bake's error normals.
std::vector<glm::dvec3> antipodalFibonacciSphere(int n);

// E(n) = integral of L(w) max(0, n . w) dw for the piecewise-constant lat-long image,
// directly (no SH): exact for texels off the horizon (closed-form texel integrals of w),
// texels that straddle it split 16 x 16. O(W H) per normal, normals in parallel.
std::vector<glm::dvec3> bruteForceIrradiance(const ImageRGB& map,
                                             const std::vector<glm::dvec3>& normals);

// The lighting model a bake produces: SH coefficients of what is left of the
// environment plus analytic lights evaluated exactly, seen from `probe`.
struct LightingModel {
  ShRgb residual;              // radiance coefficients
  std::vector<double> window;  // per-band factors applied to `residual` (empty: none)
  std::vector<Light> lights;
  glm::dvec3 probe{0.0};

  glm::dvec3 irradiance(const glm::dvec3& n) const;  // SH irradiance + exact lights
  glm::dvec3 radiance(const glm::dvec3& d) const;    // SH radiance + exact light radiance
  ShRgb windowedResidual() const;
};

struct IrradianceError {
  double meanRelative = 0.0;  // mean over normals of |E - E_ref| / E_ref (luminance)
  double maxOfMean = 0.0;     // max over normals of |E - E_ref|, over the mean of E_ref
  double meanIrradiance = 0.0;
};

// Errors of `model` against reference irradiances `reference` at `normals`, on Rec.709
// luminance (0.2126 R + 0.7152 G + 0.0722 B).
IrradianceError irradianceError(const LightingModel& model, const std::vector<glm::dvec3>& normals,
                                const std::vector<glm::dvec3>& reference);

}  // namespace envlight::sh
