#include "envlight/occlusion/shading.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>

#include <glm/common.hpp>

#include "envlight/core/error.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/lights.h"

namespace envlight {

ShadingMode parseShadingMode(const std::string& name) {
  if (name == "none") return ShadingMode::None;
  if (name == "ao") return ShadingMode::Ao;
  if (name == "aniso") return ShadingMode::Aniso;
  throwUsageError("--mode", "unknown mode '" + name + "' (none, ao, aniso, reference)");
}

sh::ShRgb prefilterForCells(const sh::ShRgb& radiance, int cellCount) {
  // A cell covers pi / n of projected solid angle, about 2 pi / n of solid angle.
  const double omega = 2.0 * std::numbers::pi / std::max(cellCount, 1);
  const double radius = std::acos(std::clamp(1.0 - omega / (2.0 * std::numbers::pi), -1.0, 1.0));
  const std::vector<double> z = sh::capZonalCoefficients(radius, radiance.order);
  sh::ShRgb out = radiance;
  for (int l = 0; l <= out.order; ++l) {
    // Funk-Hecke factor of the normalised cap kernel: sqrt(4 pi / (2l + 1)) z_l / z_0-scaled.
    const double f = std::sqrt(4.0 * std::numbers::pi / (2.0 * l + 1.0)) * z[l] /
                     (std::sqrt(4.0 * std::numbers::pi) * z[0]);
    for (int m = -l; m <= l; ++m) out.coeffs[sh::index(l, m)] *= f;
  }
  return out;
}

Cubemap cellRadianceCubemap(const sh::LightingModel& lighting, int cellCount, int size) {
  const sh::ShRgb filtered = prefilterForCells(lighting.windowedResidual(), cellCount);
  return cubemapFromFunction(
      [&](const glm::dvec3& d) { return glm::max(filtered.eval(d), glm::dvec3(0.0)); }, size);
}

std::vector<glm::vec3> shadeReceivers(const ShadingInput& input,
                                      const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::vec3>& normals,
                                      const HemisphereDirections& dirs,
                                      const std::vector<float>& visibility,
                                      const std::vector<float>& ao,
                                      const std::vector<std::vector<float>>& lightVisibility) {
  const sh::LightingModel& model = *input.lighting;
  const sh::ShRgb radiance = model.windowedResidual();
  const sh::ShRgb irradiance = sh::irradianceFromRadiance(radiance);
  const sh::ShRgb filtered = prefilterForCells(radiance, dirs.count);
  const double scale = input.albedo / std::numbers::pi;
  std::vector<glm::vec3> out(positions.size());
  tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t r) {
    const glm::dvec3 n(normals[r]);
    glm::dvec3 e(0.0);
    switch (input.mode) {
      case ShadingMode::None:
        e = glm::max(irradiance.eval(n), glm::dvec3(0.0));
        break;
      case ShadingMode::Ao:
        e = glm::max(irradiance.eval(n), glm::dvec3(0.0)) * double(ao[r]);
        break;
      case ShadingMode::Aniso: {
        // The n-direction sum estimates the occluded irradiance; its ratio to the same sum
        // unoccluded scales the exact SH irradiance. Unoccluded receivers then get exactly
        // E(n) (the plain sum is off by the quadrature error of n samples, ~4 % at n = 16),
        // and occlusion still weights each direction by the light arriving from it.
        glm::dvec3 occluded(0.0), open(0.0);
        for (int k = 0; k < dirs.count; ++k) {
          const glm::dvec3 w(worldDirection(dirs, k, normals[r]));
          const glm::dvec3 lw = input.radianceCube
                                    ? glm::dvec3(sampleCubemap(*input.radianceCube, w))
                                    : filtered.eval(w);
          const glm::dvec3 l = glm::max(lw, glm::dvec3(0.0)) * double(dirs.weight);
          occluded += l * double(visibility[r * dirs.count + k]);
          open += l;
        }
        const glm::dvec3 exact = glm::max(irradiance.eval(n), glm::dvec3(0.0));
        for (int c = 0; c < 3; ++c)
          e[c] = open[c] > 0.0 ? exact[c] * occluded[c] / open[c] : exact[c] * double(ao[r]);
        break;
      }
    }
    for (std::size_t l = 0; l < model.lights.size(); ++l) {
      // Positioned lights are seen from the receiver itself, not from the probe.
      const glm::dvec3 el = sh::exactIrradiance(model.lights[l], glm::dvec3(positions[r]), n);
      const double v = input.mode == ShadingMode::None ? 1.0 : double(lightVisibility[l][r]);
      e += el * v;
    }
    out[r] = glm::vec3(e * scale);
  });
  return out;
}

}  // namespace envlight
