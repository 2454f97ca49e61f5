#include "envlight/sh/polygon_light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/irradiance_reference.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/project.h"
#include "envlight/sh/sh_json.h"

namespace envlight::sh {
namespace {

using std::numbers::pi;

Light rectLight(const glm::dvec3& centre, const glm::dvec3& u, const glm::dvec3& v,
                double radiance) {
  Light l;
  l.positioned = true;
  l.color = glm::dvec3(radiance);
  setRectCorners(l, centre, u, v);
  return l;
}

// E(n) at the origin by integrating over the rect's surface: L cos(receiver) cos(emitter)
// / r^2 dA, midpoint rule on an m x m grid (the receiver's cosine clamped at its horizon).
double numericRectIrradiance(const Light& l, const glm::dvec3& n, int m) {
  const glm::dvec3 u = l.rectAxes[0], v = l.rectAxes[1], normal = glm::normalize(glm::cross(u, v));
  const double dA = 4.0 * glm::length(u) * glm::length(v) / (double(m) * m);
  double e = 0.0;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const glm::dvec3 x =
          l.position + (2.0 * (i + 0.5) / m - 1.0) * u + (2.0 * (j + 0.5) / m - 1.0) * v;
      const double r2 = glm::dot(x, x);
      const glm::dvec3 w = x / std::sqrt(r2);
      const double emit = glm::dot(normal, -w);
      if (emit > 0.0) e += std::max(0.0, glm::dot(n, w)) * emit / r2 * dA;
    }
  return l.color.g * e;
}

TEST(PolygonLight, RectIrradianceMatchesNumericIntegrationAcrossTheHorizon) {
  // A 2 x 1 rect 1.5 above the receiver, facing down (u x v = -y); normals facing it, tilted
  // so the horizon cuts through it, edge-on, and facing away.
  const Light l = rectLight({0.3, 1.5, -0.2}, {1.0, 0.0, 0.0}, {0.0, 0.0, 0.5}, 3.0);
  ASSERT_GT(exactIrradiance(l, glm::dvec3(0.0), glm::dvec3(0, 1, 0)).g, 0.1);
  for (const glm::dvec3& n0 :
       {glm::dvec3(0, 1, 0), glm::dvec3(0.5, 1, 0.2), glm::dvec3(1, 0.35, 0),
        glm::dvec3(-1, 0.1, 0.3), glm::dvec3(0, 0, 1), glm::dvec3(0, -1, 0)}) {
    const glm::dvec3 n = glm::normalize(n0);
    const double exact = exactIrradiance(l, glm::dvec3(0.0), n).g;
    const double numeric = numericRectIrradiance(l, n, 1500);
    EXPECT_NEAR(exact, numeric, 2e-5 * 3.0 * pi + 1e-4 * numeric)
        << n.x << " " << n.y << " " << n.z;
  }
  EXPECT_EQ(exactIrradiance(l, glm::dvec3(0.0), glm::dvec3(0, -1, 0)).g, 0.0);  // below the horizon
  // One-sided: from above its back, nothing.
  EXPECT_EQ(exactIrradiance(l, glm::dvec3(0.0, 3.0, 0.0), glm::dvec3(0, -1, 0)).g, 0.0);
  // A rect filling the sky: pi L.
  const Light sky = rectLight({0, 1, 0}, {1e5, 0, 0}, {0, 0, 1e5}, 2.0);
  EXPECT_NEAR(exactIrradiance(sky, glm::dvec3(0.0), glm::dvec3(0, 1, 0)).g, 2.0 * pi, 1e-4);
}

// A distant triangle with corners at the pole and on the equator at phi = 0 and pi / 4:
// its edges are two meridians and the equator, texel boundaries of a lat-long map, so a map
// of radiance L inside it and 0 outside is exactly the same light.
Light poleTriangle(double radiance) {
  Light l;
  l.type = LightType::Polygon;
  l.positioned = false;
  l.color = glm::dvec3(radiance);
  l.vertices = {{0, 1, 0}, {0, 0, -1}, {std::sin(pi / 4), 0, -std::cos(pi / 4)}};
  return l;
}

ImageRGB poleTriangleMap(double radiance) {
  ImageRGB map(256, 128, glm::vec3(0.0f));
  for (int j = 0; j < 64; ++j)
    for (int i = 128; i < 160; ++i) map.at(i, j) = glm::vec3(float(radiance));
  return map;
}

TEST(PolygonLight, EqualsAConstantRadianceEnvironmentPatch) {
  const Light l = poleTriangle(5.0);
  const ImageRGB map = poleTriangleMap(5.0);
  EXPECT_NEAR(polygonSolidAngle(l.vertices), pi / 4.0,
              1e-12);  // half the lune of width pi / 4: pi / 4
  const std::vector<glm::dvec3> normals = fibonacciSphere(300);
  const std::vector<glm::dvec3> reference = hierarchicalIrradiance(map, normals);
  const double facing = 5.0 * pi / 4.0;  // at most L times the solid angle
  for (std::size_t k = 0; k < normals.size(); ++k)
    EXPECT_NEAR(exactIrradiance(l, glm::dvec3(0.0), normals[k]).g, reference[k].g, 2e-4 * facing)
        << k;
  // Its SH projection is the map's (projectLatLong is exact for the piecewise-constant map).
  ShRgb poly = projectLight(l, glm::dvec3(0.0), 8);
  const ShRgb patch = projectLatLong(map, 8);
  for (std::size_t k = 0; k < patch.coeffs.size(); ++k)
    EXPECT_NEAR(poly.coeffs[k].g, patch.coeffs[k].g, 1e-4 * patch.coeffs[0].g) << k;
  // Radiance: L inside, 0 outside.
  EXPECT_EQ(exactRadiance(l, glm::dvec3(0.0), glm::normalize(glm::dvec3(0.2, 0.5, -1.0))).g, 5.0);
  EXPECT_EQ(exactRadiance(l, glm::dvec3(0.0), glm::normalize(glm::dvec3(-0.2, 0.5, -1.0))).g, 0.0);
  EXPECT_EQ(exactRadiance(l, glm::dvec3(0.0), glm::normalize(glm::dvec3(0.2, -0.5, -1.0))).g, 0.0);
}

TEST(PolygonLight, LightsJsonReadsRectsAndPolygonsAndSaysWhatIsWrong) {
  const std::string text = R"({"lights": [
    {"type": "rect", "center": [0, 2, 0], "axes": [[0.5, 0, 0], [0, 0, -0.25]],
     "color": [1, 0.9, 0.8], "intensity": 4},
    {"type": "polygon", "distant": true,
     "vertices": [[0, 1, 0], [0, 0, -1], [0.7071067811865476, 0, -0.7071067811865476]]}
  ]})";
  glm::dvec3 probe;
  const std::vector<Light> lights = parseLightsJson(text, "l.json", probe);
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[0].type, LightType::Polygon);
  EXPECT_TRUE(lights[0].rect);
  EXPECT_EQ(lights[0].vertices.size(), 4u);
  EXPECT_FALSE(lights[1].positioned);
  // The rect faces up ((0.5, 0, 0) x (0, 0, -0.25) = (0, 0.125, 0)): lit above, dark below.
  EXPECT_GT(exactIrradiance(lights[0], glm::dvec3(0, 3, 0), glm::dvec3(0, -1, 0)).g, 0.0);
  EXPECT_EQ(exactIrradiance(lights[0], glm::dvec3(0.0), glm::dvec3(0, 1, 0)).g, 0.0);
  // Round trip through sh.json.
  ShFile file;
  file.model.residual = ShRgb(1);
  file.model.lights = lights;
  const ShFile back = readShJson(toShJson(file), "sh.json");
  ASSERT_EQ(back.model.lights.size(), 2u);
  for (const glm::dvec3& n : fibonacciSphere(20))
    for (std::size_t i = 0; i < 2; ++i)
      EXPECT_NEAR(exactIrradiance(back.model.lights[i], glm::dvec3(0, 3, 0), n).g,
                  exactIrradiance(lights[i], glm::dvec3(0, 3, 0), n).g, 1e-12);

  const auto fails = [&](const std::string& light, const std::string& message) {
    try {
      parseLightsJson("[" + light + "]", "bad.json", probe);
      ADD_FAILURE() << "accepted " << light;
    } catch (const Error& e) {
      EXPECT_EQ(e.subject(), "bad.json");
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  fails(R"({"type": "rect", "center": [0, 1, 0]})", "lights[0].axes");
  fails(R"({"type": "rect", "center": [0, 1, 0], "axes": [[1, 0, 0], [1, 0, 1]]})",
        "perpendicular");
  fails(R"({"type": "polygon", "vertices": [[0, 0, 0], [1, 0, 0]]})", "3 to 64");
  fails(R"({"type": "polygon", "vertices": [[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 1, 1]]})", "flat");
  fails(R"({"type": "polygon", "vertices": [[0, 0, 0], [2, 0, 0], [1, 0, 0.2], [1, 0, 2]]})",
        "convex");
  fails(R"({"type": "polygon", "distant": "yes", "vertices": [[0, 1, 0], [1, 0, 0], [0, 0, 1]]})",
        "true or false");
}

}  // namespace
}  // namespace envlight::sh
