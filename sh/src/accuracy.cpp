#include "envlight/sh/accuracy.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/core/latlong.h"
#include "envlight/core/luminance.h"

namespace envlight::sh {

std::vector<glm::dvec3> fibonacciSphere(int n) {
  std::vector<glm::dvec3> dirs(std::size_t(std::max(n, 0)));
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - y * y));
    dirs[i] = {r * std::cos(golden * i), y, r * std::sin(golden * i)};
  }
  return dirs;
}

std::vector<glm::dvec3> antipodalFibonacciSphere(int n) {
  const int upper = (std::max(n, 0) + 1) / 2;
  std::vector<glm::dvec3> dirs = fibonacciSphere(2 * upper);
  dirs.resize(std::size_t(upper));
  for (int i = 0; i < n / 2; ++i) dirs.push_back(-dirs[std::size_t(i)]);
  return dirs;
}

namespace {

using std::numbers::pi;

// The integral of the direction vector w over the lat-long cell u in [u0, u1], v in
// [v0, v1] (theta = pi v, phi = 2 pi (u - 0.5); x = sin(theta) sin(phi), y = cos(theta),
// z = -sin(theta) cos(phi)), in closed form. For a cell entirely above a receiver's
// horizon the cosine-weighted integral of constant radiance L is exactly L n . V.
glm::dvec3 cellVector(double u0, double u1, double v0, double v1) {
  const double t0 = pi * v0, t1 = pi * v1, p0 = 2.0 * pi * (u0 - 0.5), p1 = 2.0 * pi * (u1 - 0.5);
  const double sin2 =
      0.5 * ((t1 - std::sin(t1) * std::cos(t1)) - (t0 - std::sin(t0) * std::cos(t0)));
  const double cosSin = 0.5 * (std::sin(t1) * std::sin(t1) - std::sin(t0) * std::sin(t0));
  return {sin2 * (std::cos(p0) - std::cos(p1)), cosSin * (p1 - p0),
          -sin2 * (std::sin(p1) - std::sin(p0))};
}

// A texel: its centre direction, the sine of an angle bounding it about the centre
// (half its diagonal), and its direction integral.
struct Texel {
  glm::dvec3 direction;
  double sinRadius;
  glm::dvec3 vector;
  int i, j;
};

// Sub-cells per side where a texel straddles the receiver's horizon: only there is the
// integrand max(0, n . w) not linear, and the sub-cells' exact vectors leave an error
// only on the sub-cells that still straddle it.
constexpr int kSplit = 16;

}  // namespace

std::vector<glm::dvec3> bruteForceIrradiance(const ImageRGB& map,
                                             const std::vector<glm::dvec3>& normals) {
  const int w = map.width, h = map.height;
  std::vector<Texel> texels;
  texels.reserve(map.pixels.size());
  const double halfDiagonal = std::min(0.5 * std::hypot(pi / h, 2.0 * pi / w), pi / 2);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      texels.push_back(
          {latlong::pixelCentreDirection(i, j, w, h), std::sin(halfDiagonal),
           cellVector(double(i) / w, double(i + 1) / w, double(j) / h, double(j + 1) / h), i, j});
    }
  }
  std::vector<glm::dvec3> result(normals.size());
  tbb::parallel_for(std::size_t(0), normals.size(), [&](std::size_t k) {
    const glm::dvec3 n = normals[k];
    glm::dvec3 sum(0.0);
    for (const Texel& t : texels) {
      const double c = glm::dot(n, t.direction);
      if (c <= -t.sinRadius) continue;  // entirely below the horizon
      const glm::dvec3 radiance(map.at(t.i, t.j));
      if (c >= t.sinRadius) {
        sum += radiance * glm::dot(n, t.vector);
        continue;
      }
      for (int sj = 0; sj < kSplit; ++sj) {  // straddles the horizon: split it
        const double v0 = (t.j + double(sj) / kSplit) / h, v1 = (t.j + double(sj + 1) / kSplit) / h;
        for (int si = 0; si < kSplit; ++si) {
          const double u0 = (t.i + double(si) / kSplit) / w,
                       u1 = (t.i + double(si + 1) / kSplit) / w;
          sum += radiance * std::max(0.0, glm::dot(n, cellVector(u0, u1, v0, v1)));
        }
      }
    }
    result[k] = sum;
  });
  return result;
}

ShRgb LightingModel::windowedResidual() const {
  ShRgb w = residual;
  if (window.empty()) return w;
  for (int l = 0; l <= w.order; ++l)
    for (int m = -l; m <= l; ++m) w.coeffs[l * (l + 1) + m] *= window[l];
  return w;
}

glm::dvec3 LightingModel::irradiance(const glm::dvec3& n) const {
  glm::dvec3 e = irradianceFromRadiance(windowedResidual()).eval(n);
  for (const Light& light : lights) e += exactIrradiance(light, probe, n);
  return e;
}

glm::dvec3 LightingModel::radiance(const glm::dvec3& d) const {
  glm::dvec3 l = windowedResidual().eval(d);
  for (const Light& light : lights) l += exactRadiance(light, probe, d);
  return l;
}

IrradianceError irradianceError(const LightingModel& model, const std::vector<glm::dvec3>& normals,
                                const std::vector<glm::dvec3>& reference) {
  const ShRgb e = irradianceFromRadiance(model.windowedResidual());
  IrradianceError err;
  double sumRel = 0.0, maxAbs = 0.0, sumRef = 0.0;
  for (std::size_t k = 0; k < normals.size(); ++k) {
    glm::dvec3 value = e.eval(normals[k]);
    for (const Light& light : model.lights)
      value += exactIrradiance(light, model.probe, normals[k]);
    const double ref = luminance(reference[k]);
    const double diff = std::abs(luminance(value) - ref);
    sumRel += diff / std::max(ref, 1e-12);
    maxAbs = std::max(maxAbs, diff);
    sumRef += ref;
  }
  const double n = double(std::max<std::size_t>(normals.size(), 1));
  err.meanIrradiance = sumRef / n;
  err.meanRelative = sumRel / n;
  err.maxOfMean = maxAbs / std::max(err.meanIrradiance, 1e-12);
  return err;
}

}  // namespace envlight::sh
