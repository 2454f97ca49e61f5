#include "envlight/occlusion/ray_shading.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <oneapi/tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/latlong.h"
#include "envlight/occlusion/directions.h"
#include "stratified_sampling.h"

namespace envlight {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::uint64_t kStreamCosine = 11, kStreamMap = 12;

double luminance(const glm::vec3& c) {
  return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
}

void checkInputs(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                 const RayShadingOptions& options) {
  if (positions.size() != normals.size())
    throwUsageError("traceShading", "positions and normals differ in size");
  if (options.samples < 1) throwUsageError("traceShading", "samples must be >= 1");
  if (options.lightRays < 1) throwUsageError("traceShading", "lightRays must be >= 1");
}

// A cosine-distributed direction about n from a point of [0, 1]^2 (the concentric map
// lifted to the hemisphere, as the direction cells are): pdf cos / pi.
glm::vec3 cosineDirection(glm::vec2 u, const glm::vec3& n) {
  glm::vec3 t, b;
  tangentFrame(n, t, b);
  const glm::vec3 local = liftToHemisphere(concentricSquareToDisk(u));
  return glm::normalize(local.x * t + local.y * b + local.z * n);
}

// Sampling the piecewise-constant map in proportion to luminance x texel solid angle: a
// marginal over rows and a conditional per row. Inside a texel the sample is uniform in
// azimuth and cos(theta), so the pdf over solid angle is the texel's probability over its
// solid angle. A floor of 1e-3 of the mean keeps every texel reachable.
class MapSampler {
 public:
  explicit MapSampler(const ImageRGB& map) : map_(map), w_(map.width), h_(map.height) {
    rowCdf_.assign(std::size_t(h_) + 1, 0.0);
    columnCdf_.assign(std::size_t(h_) * (w_ + 1), 0.0);
    double total = 0.0;
    for (const glm::vec3& p : map.pixels) total += std::max(luminance(p), 0.0);
    const double floor = 1e-3 * total / double(map.pixels.size()) + 1e-30;
    for (int j = 0; j < h_; ++j) {
      const double omega = latlong::rowTexelSolidAngle(j, w_, h_);
      double* cdf = &columnCdf_[std::size_t(j) * (w_ + 1)];
      for (int i = 0; i < w_; ++i)
        cdf[i + 1] = cdf[i] + (std::max(luminance(map.at(i, j)), 0.0) + floor) * omega;
      rowCdf_[j + 1] = rowCdf_[j] + cdf[w_];
    }
    norm_ = rowCdf_[h_];
  }

  // Direction for a point of [0, 1)^2, its radiance and its pdf over solid angle.
  glm::vec3 sample(glm::vec2 u, glm::vec3& radiance, double& pdf) const {
    const int j = pick(rowCdf_.data(), h_, double(u.y) * norm_);
    const double* cdf = &columnCdf_[std::size_t(j) * (w_ + 1)];
    const int i = pick(cdf, w_, double(u.x) * cdf[w_]);
    // Re-use the leftover of u within the chosen texel for the position inside it.
    const double fu = std::clamp(
        (double(u.x) * cdf[w_] - cdf[i]) / std::max(cdf[i + 1] - cdf[i], 1e-300), 0.0, 1.0);
    const double fv = std::clamp(
        (double(u.y) * norm_ - rowCdf_[j]) / std::max(rowCdf_[j + 1] - rowCdf_[j], 1e-300), 0.0,
        1.0);
    const double cos0 = std::cos(kPi * j / h_), cos1 = std::cos(kPi * (j + 1) / h_);
    const double cosTheta = cos0 + (cos1 - cos0) * fv;
    const double uu = (i + fu) / w_;
    const double v = std::acos(std::clamp(cosTheta, -1.0, 1.0)) / kPi;
    radiance = map_.at(i, j);
    pdf = texelPdf(i, j);
    return glm::vec3(latlong::uvToDirection({uu, v}));
  }

  // The pdf over solid angle of direction d (for the other strategy's MIS weight).
  double pdf(const glm::vec3& d, glm::vec3& radiance) const {
    const glm::dvec2 uv = latlong::directionToUv(glm::dvec3(d));
    const int i = std::clamp(int(uv.x * w_), 0, w_ - 1), j = std::clamp(int(uv.y * h_), 0, h_ - 1);
    radiance = map_.at(i, j);
    return texelPdf(i, j);
  }

 private:
  double texelPdf(int i, int j) const {
    const double* cdf = &columnCdf_[std::size_t(j) * (w_ + 1)];
    return (cdf[i + 1] - cdf[i]) / norm_ / latlong::rowTexelSolidAngle(j, w_, h_);
  }
  // The bin k of a cumulative table (n bins, cdf[0] = 0) with cdf[k] <= x < cdf[k + 1].
  static int pick(const double* cdf, int n, double x) {
    const double* it = std::upper_bound(cdf + 1, cdf + n + 1, x);
    return std::clamp(int(it - cdf) - 1, 0, n - 1);
  }

  const ImageRGB& map_;
  int w_, h_;
  std::vector<double> rowCdf_, columnCdf_;
  double norm_ = 1.0;
};

}  // namespace

std::vector<glm::vec3> traceEnvironmentShading(const RayScene& scene,
                                               const std::vector<glm::vec3>& positions,
                                               const std::vector<glm::vec3>& normals,
                                               const ImageRGB& environment,
                                               const RayShadingOptions& options) {
  checkInputs(positions, normals, options);
  if (environment.empty())
    throwUsageError("traceEnvironmentShading", "the environment map is empty");
  const MapSampler map(environment);
  const sampling::Strata strata(options.samples);
  const float offset = options.rays.offsetScale * scene.boundingRadius();
  const double scale = options.albedo / kPi;
  std::vector<glm::vec3> out(positions.size());
  tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t r) {
    const glm::vec3 n = glm::normalize(normals[r]);
    const glm::vec3 origin = positions[r] + n * offset;
    sampling::Rng cosineRng(options.rays.seed, r, kStreamCosine),
        mapRng(options.rays.seed, r, kStreamMap);
    glm::dvec3 sum(0.0);
    for (int s = 0; s < options.samples; ++s) {
      // Cosine strategy: pdf_c = cos / pi.
      {
        const glm::vec3 w = cosineDirection(strata.sample(s, cosineRng), n);
        const double c = glm::dot(n, w);
        glm::vec3 l;
        const double pm = map.pdf(w, l);
        if (c > 0.0 && luminance(l) > 0.0 &&
            !scene.occluded(origin, w, kRayStartShare * offset, INFINITY)) {
          sum += glm::dvec3(l) * c / (c / kPi + pm);
        }
      }
      // Map strategy.
      {
        glm::vec3 l;
        double pm = 0.0;
        const glm::vec3 w = map.sample(strata.sample(s, mapRng), l, pm);
        const double c = glm::dot(n, w);
        if (c > 0.0 && !scene.occluded(origin, w, kRayStartShare * offset, INFINITY))
          sum += glm::dvec3(l) * c / (c / kPi + pm);
      }
    }
    out[r] = glm::vec3(sum / double(options.samples) * scale);
  });
  return out;
}

std::vector<glm::vec3> traceModelShading(const RayScene& scene,
                                         const std::vector<glm::vec3>& positions,
                                         const std::vector<glm::vec3>& normals,
                                         const sh::LightingModel& model,
                                         const RayShadingOptions& options) {
  checkInputs(positions, normals, options);
  const sh::ShRgb radiance = model.windowedResidual();
  const sampling::Strata strata(options.samples);
  const float offset = options.rays.offsetScale * scene.boundingRadius();
  const double scale = options.albedo / kPi;
  std::vector<glm::dvec3> e(positions.size(), glm::dvec3(0.0));
  tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t r) {
    const glm::vec3 n = glm::normalize(normals[r]);
    const glm::vec3 origin = positions[r] + n * offset;
    sampling::Rng rng(options.rays.seed, r, kStreamCosine);
    glm::dvec3 sum(0.0);
    for (int s = 0; s < options.samples; ++s) {
      const glm::vec3 w = cosineDirection(strata.sample(s, rng), n);
      if (scene.occluded(origin, w, kRayStartShare * offset, INFINITY)) continue;
      sum += glm::max(radiance.eval(glm::dvec3(w)), glm::dvec3(0.0));
      // Hemisphere lights are radiance over the whole sphere, not caps: sampled here.
      for (const sh::Light& light : model.lights) {
        if (light.type == sh::LightType::Hemisphere)
          sum += sh::exactRadiance(light, glm::dvec3(origin), glm::dvec3(w));
      }
    }
    e[r] = sum * kPi / double(options.samples);  // E = pi * mean of L V under cosine sampling
  });
  for (const sh::Light& light : model.lights) {
    if (light.type == sh::LightType::Hemisphere) continue;
    const std::vector<float> v =
        traceLightVisibility(scene, positions, normals, light, options.lightRays, options.rays);
    for (std::size_t r = 0; r < positions.size(); ++r) {
      e[r] += sh::exactIrradiance(light, glm::dvec3(positions[r]),
                                  glm::normalize(glm::dvec3(normals[r]))) *
              double(v[r]);
    }
  }
  std::vector<glm::vec3> out(positions.size());
  for (std::size_t r = 0; r < positions.size(); ++r) out[r] = glm::vec3(e[r] * scale);
  return out;
}

}  // namespace envlight
