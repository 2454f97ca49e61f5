#include "source_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/core/luminance.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/polygon_light.h"

namespace envlight::sh::detail {

std::optional<Light> fitRect(std::span<const RegionTexel> texels, const glm::dvec3& c,
                             const glm::dvec3& flux, double minHalf) {
  const glm::dvec3 helper = std::abs(c.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dvec3 t1 = glm::normalize(glm::cross(helper, c)), t2 = glm::cross(c, t1);
  double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const RegionTexel& t : texels) {
    const double cw = glm::dot(t.direction, c);
    if (cw <= 0.1) return std::nullopt;  // not compact about its centroid
    const glm::dvec3 g = t.direction / cw;
    const double x = glm::dot(g, t1), y = glm::dot(g, t2), wt = luminance(t.flux);
    sw += wt, sx += wt * x, sy += wt * y, sxx += wt * x * x, syy += wt * y * y, sxy += wt * x * y;
  }
  if (!(sw > 0.0)) return std::nullopt;
  const double mx = sx / sw, my = sy / sw;
  const double cxx = sxx / sw - mx * mx, cyy = syy / sw - my * my, cxy = sxy / sw - mx * my;
  // Eigenvalues and the first eigenvector of the symmetric 2 x 2 covariance.
  const double half = 0.5 * (cxx + cyy),
               root = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  const double l1 = half + root, l2 = std::max(half - root, 0.0);
  const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
  const glm::dvec3 e1 = std::cos(angle) * t1 + std::sin(angle) * t2, e2 = glm::cross(c, e1);
  const double a = std::max(std::sqrt(3.0 * l1), minHalf),
               b = std::max(std::sqrt(3.0 * l2), minHalf);
  Light rect;
  rect.positioned = false;
  setRectCorners(rect, c, a * e1, b * e2);
  const double omega = polygonSolidAngle(rect.vertices);
  if (!(omega > 0.0)) return std::nullopt;
  rect.color = flux / omega;
  rect.intensity = 1.0;
  return rect;
}

const std::vector<glm::dvec3>& sourceFitNormals() {
  static const std::vector<glm::dvec3> normals = fibonacciSphere(128);
  return normals;
}

constexpr std::size_t kBinnedAbove = 16384;

std::vector<glm::dvec4> fluxSamples(std::span<const RegionTexel> texels) {
  std::vector<glm::dvec4> samples;
  if (texels.size() > kBinnedAbove) {
    constexpr int rows = 180, columns = 360;
    std::vector<glm::dvec4> bins(std::size_t(rows * columns), glm::dvec4(0.0));
    for (const RegionTexel& t : texels) {
      const double theta = std::acos(std::clamp(t.direction.y, -1.0, 1.0));
      const double phi = std::atan2(t.direction.x, -t.direction.z) + std::numbers::pi;
      const int r = std::min(rows - 1, int(theta / std::numbers::pi * rows));
      const int c = std::min(columns - 1, int(phi / (2.0 * std::numbers::pi) * columns));
      const double l = luminance(t.flux);
      bins[std::size_t(r * columns + c)] += glm::dvec4(l * t.direction, l);
    }
    for (const glm::dvec4& b : bins)
      if (b.w > 0.0) samples.push_back(b);
  } else {
    samples.reserve(texels.size());
    for (const RegionTexel& t : texels) {
      const double l = luminance(t.flux);
      samples.emplace_back(l * t.direction, l);
    }
  }
  return samples;
}

std::vector<double> sampleIrradiance(std::span<const glm::dvec4> samples) {
  const std::vector<glm::dvec3>& normals = sourceFitNormals();
  std::vector<double> e(normals.size(), 0.0);
  for (std::size_t k = 0; k < normals.size(); ++k)
    for (const glm::dvec4& b : samples) e[k] += std::max(0.0, glm::dot(normals[k], glm::dvec3(b)));
  return e;
}

double sourceError(std::span<const Light> lights, const std::vector<double>& region) {
  const std::vector<glm::dvec3>& normals = sourceFitNormals();
  double worst = 0.0;
  for (std::size_t k = 0; k < normals.size(); ++k) {
    glm::dvec3 e(0.0);
    for (const Light& light : lights) e += exactIrradiance(light, glm::dvec3(0.0), normals[k]);
    worst = std::max(worst, std::abs(luminance(e) - region[k]));
  }
  return worst;
}

double sourceError(const Light& light, const std::vector<double>& region) {
  return sourceError(std::span<const Light>(&light, 1), region);
}

double joinError(const Light& joined, const Light& a, const Light& b,
                 const std::vector<double>& region) {
  const Light apart[2] = {a, b};
  return sourceError(joined, region) - sourceError(apart, region);
}

glm::dvec3 sourceFlux(const Light& l) {
  if (l.type == LightType::Polygon) return l.color * l.intensity * polygonSolidAngle(l.vertices);
  return l.color * l.intensity * (2.0 / (1.0 + std::cos(l.angularRadius)));
}

}  // namespace envlight::sh::detail
