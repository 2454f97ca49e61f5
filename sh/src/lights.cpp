#include "envlight/sh/lights.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/sh/basis.h"
#include "envlight/sh/polygon_light.h"

namespace envlight::sh {

using std::numbers::pi;

namespace {

// Legendre polynomials P_0..P_n at x by the three-term recurrence.
std::vector<double> legendre(int n, double x) {
  std::vector<double> p(std::size_t(n) + 1, 1.0);
  if (n >= 1) p[1] = x;
  for (int l = 2; l <= n; ++l) p[l] = ((2.0 * l - 1.0) * x * p[l - 1] - (l - 1.0) * p[l - 2]) / l;
  return p;
}

// Adds radiance `L` uniform over a cap (or `E` times a delta when radius = 0) about `axis`.
void addCap(ShRgb& sh, const glm::dvec3& axis, double radius,
            const glm::dvec3& radianceOrIrradiance) {
  std::array<double, coefficientCount(kMaxOrder)> y{};
  evalBasis(sh.order, axis, y);
  if (radius <= 0.0) {  // a delta of integral E: coefficients E Y_lm(axis)
    for (int k = 0; k < coefficientCount(sh.order); ++k)
      sh.coeffs[k] += radianceOrIrradiance * y[k];
    return;
  }
  // Funk-Hecke: a zonal function with coefficients z_l about `axis` has
  // c_lm = sqrt(4 pi / (2l + 1)) z_l Y_lm(axis).
  const std::vector<double> z = capZonalCoefficients(radius, sh.order);
  for (int l = 0; l <= sh.order; ++l) {
    const double scale = std::sqrt(4.0 * pi / (2.0 * l + 1.0)) * z[l];
    for (int m = -l; m <= l; ++m)
      sh.coeffs[index(l, m)] += radianceOrIrradiance * (scale * y[index(l, m)]);
  }
}

// Irradiance from a unit-radiance cap of angular radius sigma whose axis makes angle
// theta with the normal, horizon included (Lagarde & de Rousiers 2014, eq. 88, after
// Snyder 1996). For a cap entirely above the horizon it is pi sin^2(sigma) cos(theta).
double unitCapIrradiance(double cosTheta, double sigma) {
  const double sinSigmaSqr = std::sin(sigma) * std::sin(sigma);
  if (cosTheta * cosTheta > sinSigmaSqr) return pi * sinSigmaSqr * std::max(cosTheta, 0.0);
  const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
  const double x = std::sqrt(1.0 / sinSigmaSqr - 1.0);
  const double y = sinTheta > 0.0 ? std::clamp(-x * cosTheta / sinTheta, -1.0, 1.0) : 0.0;
  const double sinThetaSqrtY = sinTheta * std::sqrt(1.0 - y * y);
  const double e =
      (cosTheta * std::acos(y) - x * sinThetaSqrtY) * sinSigmaSqr + std::atan(sinThetaSqrtY / x);
  return std::max(e, 0.0);
}

// The radiance of a cap whose facing irradiance is E: E = L pi sin^2(radius).
glm::dvec3 capRadiance(const CapView& cap) {
  return cap.irradiance / (pi * std::sin(cap.radius) * std::sin(cap.radius));
}

}  // namespace

std::vector<double> capZonalCoefficients(double radius, int order) {
  // z_l = 2 pi K_l int_{cos r}^1 P_l(t) dt, with int_x^1 P_l = (P_{l-1}(x) - P_{l+1}(x)) / (2l +
  // 1).
  const double x = std::cos(radius);
  const std::vector<double> p = legendre(order + 1, x);
  std::vector<double> z(std::size_t(order) + 1);
  for (int l = 0; l <= order; ++l) {
    const double integral = l == 0 ? 1.0 - x : (p[l - 1] - p[l + 1]) / (2.0 * l + 1.0);
    z[l] = 2.0 * pi * std::sqrt((2.0 * l + 1.0) / (4.0 * pi)) * integral;
  }
  return z;
}

double bandLimitedLobe(const std::vector<double>& zonal, double cosGamma) {
  const std::vector<double> p = legendre(int(zonal.size()) - 1, cosGamma);
  double sum = 0.0;
  for (std::size_t l = 0; l < zonal.size(); ++l)
    sum += std::sqrt((2.0 * l + 1.0) / (4.0 * pi)) * zonal[l] * p[l];
  return sum;
}

CapView capAsSeenFrom(const Light& light, const glm::dvec3& probe) {
  CapView view;
  const glm::dvec3 power = light.color * light.intensity;
  if (light.type == LightType::Hemisphere || light.type == LightType::Polygon)
    return view;  // not caps
  if (!light.positioned) {
    view.visible = true;
    view.axis = glm::normalize(light.direction);
    view.radius = light.type == LightType::Sphere ? light.angularRadius : 0.0;
    view.irradiance = power;
    return view;
  }
  const glm::dvec3 toLight = light.position - probe;
  const double d = glm::length(toLight);
  if (!(d > light.radius) || d == 0.0) return view;  // the probe is inside or at the light
  view.axis = toLight / d;
  view.radius = light.type == LightType::Sphere ? std::asin(light.radius / d) : 0.0;
  view.irradiance = power / (d * d);
  view.visible = true;
  if (light.type == LightType::Spot) {
    const double cosToProbe = glm::dot(glm::normalize(light.spotAxis), -view.axis);
    view.visible = cosToProbe >= std::cos(light.coneAngle);
  }
  return view;
}

ShRgb projectLight(const Light& light, const glm::dvec3& probe, int order) {
  ShRgb sh(order);
  if (light.type == LightType::Hemisphere) {
    const glm::dvec3 up = glm::normalize(light.up);
    addCap(sh, up, pi / 2.0, light.color * light.intensity);
    addCap(sh, -up, pi / 2.0, light.ground);
    return sh;
  }
  if (light.type == LightType::Polygon) {
    const std::vector<glm::dvec3> p = polygonAsSeenFrom(light, probe);
    if (!p.empty()) addPolygonProjection(sh, p, light.color * light.intensity);
    return sh;
  }
  const CapView cap = capAsSeenFrom(light, probe);
  if (!cap.visible) return sh;
  addCap(sh, cap.axis, cap.radius, cap.radius > 0.0 ? capRadiance(cap) : cap.irradiance);
  return sh;
}

glm::dvec3 exactIrradiance(const Light& light, const glm::dvec3& probe, const glm::dvec3& n) {
  if (light.type == LightType::Hemisphere) {
    // The upper hemisphere covers (1 + cos theta) / 2 of the cosine lobe at angle theta.
    const double h = glm::dot(n, glm::normalize(light.up));
    return pi *
           (0.5 * (1.0 + h) * (light.color * light.intensity) + 0.5 * (1.0 - h) * light.ground);
  }
  if (light.type == LightType::Polygon) {
    const std::vector<glm::dvec3> p = polygonAsSeenFrom(light, probe);
    return p.empty() ? glm::dvec3(0.0)
                     : light.color * light.intensity * polygonIrradianceFactor(p, n);
  }
  const CapView cap = capAsSeenFrom(light, probe);
  if (!cap.visible) return glm::dvec3(0.0);
  const double cosTheta = glm::dot(n, cap.axis);
  if (cap.radius <= 0.0) return cap.irradiance * std::max(cosTheta, 0.0);
  return capRadiance(cap) * unitCapIrradiance(cosTheta, cap.radius);
}

glm::dvec3 exactRadiance(const Light& light, const glm::dvec3& probe, const glm::dvec3& d) {
  if (light.type == LightType::Hemisphere) {
    return glm::dot(d, light.up) > 0.0 ? light.color * light.intensity : light.ground;
  }
  if (light.type == LightType::Polygon) {
    const std::vector<glm::dvec3> p = orientedPolygon(light, probe);
    return insidePolygon(p, d) ? light.color * light.intensity : glm::dvec3(0.0);
  }
  const CapView cap = capAsSeenFrom(light, probe);
  if (!cap.visible || cap.radius <= 0.0) return glm::dvec3(0.0);
  return glm::dot(d, cap.axis) >= std::cos(cap.radius) ? capRadiance(cap) : glm::dvec3(0.0);
}

std::string lightTypeName(LightType type) {
  switch (type) {
    case LightType::Directional:
      return "directional";
    case LightType::Sphere:
      return "sphere";
    case LightType::Point:
      return "point";
    case LightType::Spot:
      return "spot";
    case LightType::Hemisphere:
      return "hemisphere";
    case LightType::Polygon:
      return "polygon";
  }
  return "?";
}

}  // namespace envlight::sh
