#include "envlight/sh/lights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"

namespace envlight::sh {
namespace {

using std::numbers::pi;

Light directional(glm::dvec3 from, double e) {
  Light l;
  l.type = LightType::Directional;
  l.direction = glm::normalize(from);
  l.intensity = e;
  return l;
}

TEST(Lights, DirectionalBandLimitedIrradianceIsTheClampedCosineSeries) {
  // E_L(n) = E sum_l A_l (2l + 1) / (4 pi) P_l(n . w) (Funk-Hecke on a delta).
  const Light sun = directional({0.3, 0.8, -0.5}, 2.5);
  for (int order : {1, 2, 4, 8}) {
    const ShRgb e = irradianceFromRadiance(projectLight(sun, glm::dvec3(0.0), order));
    for (const glm::dvec3& n : fibonacciSphere(50)) {
      const double x = glm::dot(n, sun.direction);
      double p0 = 1.0, p1 = x, series = clampedCosineBand(0) / (4.0 * pi);
      if (order >= 1) series += clampedCosineBand(1) * 3.0 / (4.0 * pi) * x;
      for (int l = 2; l <= order; ++l) {
        const double p2 = ((2.0 * l - 1.0) * x * p1 - (l - 1.0) * p0) / l;
        series += clampedCosineBand(l) * (2.0 * l + 1.0) / (4.0 * pi) * p2;
        p0 = p1;
        p1 = p2;
      }
      EXPECT_NEAR(e.eval(n).g, 2.5 * series, 1e-12) << order;
    }
  }
}

TEST(Lights, FacingIrradianceOfEveryLightIsItsStatedValue) {
  const glm::dvec3 probe(1.0, 0.0, 0.0);
  Light sphere;
  sphere.type = LightType::Sphere;
  sphere.direction = glm::normalize(glm::dvec3(0, 1, 1));
  sphere.angularRadius = 0.2;
  sphere.intensity = 3.0;
  EXPECT_NEAR(exactIrradiance(sphere, probe, sphere.direction).r, 3.0, 1e-12);
  Light point;
  point.type = LightType::Point;
  point.positioned = true;
  point.position = probe + glm::dvec3(0, 2, 0);
  point.intensity = 8.0;  // I / d^2 = 2
  EXPECT_NEAR(exactIrradiance(point, probe, {0, 1, 0}).b, 2.0, 1e-12);
  EXPECT_NEAR(exactIrradiance(point, probe, {0, -1, 0}).b, 0.0, 1e-12);
  Light spot = point;
  spot.type = LightType::Spot;
  spot.coneAngle = 0.3;
  spot.spotAxis = {0, -1, 0};  // shines down at the probe
  EXPECT_NEAR(exactIrradiance(spot, probe, {0, 1, 0}).b, 2.0, 1e-12);
  spot.spotAxis = glm::normalize(glm::dvec3(1, -1, 0));  // 45 degrees off: outside the cone
  EXPECT_EQ(exactIrradiance(spot, probe, {0, 1, 0}), glm::dvec3(0.0));
}

// Irradiance of a unit-radiance cap by direct quadrature over the cap.
double capIrradianceByQuadrature(const glm::dvec3& axis, double radius, const glm::dvec3& n) {
  const glm::dvec3 t = glm::normalize(
      glm::cross(axis, std::abs(axis.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
  const glm::dvec3 b = glm::cross(axis, t);
  const int nu = 800, nv = 800;
  double sum = 0.0;
  const double c0 = std::cos(radius);
  for (int i = 0; i < nu; ++i) {
    const double cosA = 1.0 - (1.0 - c0) * (i + 0.5) / nu;  // uniform in cos: equal solid angle
    const double sinA = std::sqrt(1.0 - cosA * cosA);
    for (int j = 0; j < nv; ++j) {
      const double phi = 2.0 * pi * (j + 0.5) / nv;
      const glm::dvec3 d = cosA * axis + sinA * (std::cos(phi) * t + std::sin(phi) * b);
      sum += std::max(0.0, glm::dot(n, d));
    }
  }
  return sum * 2.0 * pi * (1.0 - c0) / (nu * nv);
}

TEST(Lights, SphereCapIrradianceMatchesQuadratureAcrossTheHorizon) {
  Light sphere;
  sphere.type = LightType::Sphere;
  sphere.direction = {0, 0, 1};
  sphere.angularRadius = 0.5;
  const double unitRadianceE = pi * std::sin(0.5) * std::sin(0.5);
  sphere.intensity = unitRadianceE;  // radiance 1
  for (double theta : {0.0, 0.6, 1.0, 1.3, 1.5708, 1.8, 2.0, 2.2}) {
    const glm::dvec3 n(std::sin(theta), 0.0, std::cos(theta));
    EXPECT_NEAR(exactIrradiance(sphere, glm::dvec3(0.0), n).r,
                capIrradianceByQuadrature({0, 0, 1}, 0.5, n), 2e-5)
        << theta;
  }
}

TEST(Lights, CapZonalCoefficientsMatchQuadrature) {
  // z_l = integral of the unit cap against Y_l0 about the pole (+Y in our basis).
  const double radius = 0.7;
  const std::vector<double> z = capZonalCoefficients(radius, 6);
  const int n = 4000;
  std::vector<double> y(coefficientCount(6)), sum(7, 0.0);
  for (int i = 0; i < n; ++i) {
    const double c = 1.0 - (1.0 - std::cos(radius)) * (i + 0.5) / n;
    evalBasis(6, {std::sqrt(1.0 - c * c), c, 0.0}, y);
    for (int l = 0; l <= 6; ++l) sum[l] += y[index(l, 0)] * 2.0 * pi * (1.0 - std::cos(radius)) / n;
  }
  for (int l = 0; l <= 6; ++l) EXPECT_NEAR(z[l], sum[l], 1e-7) << l;
}

TEST(Lights, HemisphereIrradianceIsExactAndItsSHConverges) {
  Light sky;
  sky.type = LightType::Hemisphere;
  sky.color = {1.0, 1.0, 1.0};
  sky.intensity = 2.0;
  sky.ground = {0.5, 0.5, 0.5};
  EXPECT_NEAR(exactIrradiance(sky, {}, {0, 1, 0}).r, 2.0 * pi, 1e-12);
  EXPECT_NEAR(exactIrradiance(sky, {}, {1, 0, 0}).r, pi * 1.25, 1e-12);
  EXPECT_NEAR(exactIrradiance(sky, {}, {0, -1, 0}).r, 0.5 * pi, 1e-12);
  // A step in radiance has only odd bands beyond l = 0; its irradiance is linear in
  // cos theta, so order 1 already reproduces it exactly (A_l vanishes for odd l > 1).
  const ShRgb e = irradianceFromRadiance(projectLight(sky, {}, 1));
  for (const glm::dvec3& n : fibonacciSphere(30))
    EXPECT_NEAR(e.eval(n).r, exactIrradiance(sky, {}, n).r, 1e-12);
}

TEST(Lights, BandLimitedLobeEqualsTheSHReconstruction) {
  Light cap;
  cap.type = LightType::Sphere;
  cap.direction = glm::normalize(glm::dvec3(1, 1, 0));
  cap.angularRadius = 0.4;
  cap.intensity = pi * std::sin(0.4) * std::sin(0.4);  // radiance 1
  const ShRgb sh = projectLight(cap, {}, 5);
  const std::vector<double> z = capZonalCoefficients(0.4, 5);
  for (const glm::dvec3& d : fibonacciSphere(40)) {
    EXPECT_NEAR(sh.eval(d).r, bandLimitedLobe(z, glm::dot(d, cap.direction)), 1e-12);
  }
}

std::string lightsError(const std::string& text) {
  glm::dvec3 probe;
  try {
    parseLightsJson(text, "lights.json", probe);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.subject(), "lights.json");
    return e.what();
  }
  ADD_FAILURE() << "parsed: " << text;
  return "";
}

TEST(LightsJson, ParsesEveryTypeWithDefaults) {
  glm::dvec3 probe;
  const auto lights = parseLightsJson(R"({"probe_position": [0, 1, 0], "lights": [
      {"type": "directional", "direction": [0, 2, 0], "color": [1, 0.5, 0.25], "intensity": 4},
      {"type": "sphere", "direction": [1, 0, 0], "angular_radius_deg": 2},
      {"type": "sphere", "position": [0, 5, 0], "radius": 1, "intensity": 10},
      {"type": "point", "position": [3, 1, 0]},
      {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cone_angle_deg": 30},
      {"type": "hemisphere", "ground": [0.1, 0.1, 0.1], "name": "sky"}]})",
                                      "lights.json", probe);
  ASSERT_EQ(lights.size(), 6u);
  EXPECT_EQ(probe, glm::dvec3(0, 1, 0));
  EXPECT_EQ(lights[0].direction, glm::dvec3(0, 1, 0));  // normalised
  EXPECT_EQ(lights[0].color * lights[0].intensity, glm::dvec3(4, 2, 1));
  EXPECT_NEAR(lights[1].angularRadius, 2.0 * pi / 180.0, 1e-15);
  EXPECT_TRUE(lights[2].positioned);
  EXPECT_EQ(lights[5].name, "sky");
}

TEST(LightsJson, BadFilesNameTheFieldOrLine) {
  EXPECT_NE(lightsError("{\"lights\": [\n{\"type\": \"directional\",,}]}").find("line 2"),
            std::string::npos);
  EXPECT_NE(lightsError(R"([{"type": "laser"}])").find("unknown light type 'laser'"),
            std::string::npos);
  EXPECT_NE(lightsError(R"([{"type": "sphere", "position": [0,0,5], "radius": -1}])")
                .find("lights[0].radius"),
            std::string::npos);
  EXPECT_NE(
      lightsError(R"([{"type": "directional", "direction": [0,0,0]}])").find("non-zero direction"),
      std::string::npos);
  EXPECT_NE(
      lightsError(R"([{"type": "directional", "direction": "up"}])").find("array of 3 numbers"),
      std::string::npos);
  EXPECT_NE(lightsError(R"([{"type": "point", "position": [1,2,3], "colour": [1,1,1]}])")
                .find("lights[0].colour"),
            std::string::npos);
  EXPECT_NE(
      lightsError(R"([{"type": "point", "position": [1,2,3], "intensity": -2}])").find("intensity"),
      std::string::npos);
  EXPECT_NE(lightsError(R"({"light": []})").find("light"), std::string::npos);
  EXPECT_NE(
      lightsError(R"([{"type": "sphere", "position": [0,0,0.5], "radius": 1}])").find("inside"),
      std::string::npos);
}

}  // namespace
}  // namespace envlight::sh
