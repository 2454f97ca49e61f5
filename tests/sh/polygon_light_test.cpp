#include "envlight/sh/polygon_light.h"

#include <gtest/gtest.h>

#include <algorithm>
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

// Solid angle of the rect [0, a] x [0, b] seen from height h above its corner (0, 0):
// atan(a b / (h sqrt(h^2 + a^2 + b^2))), signed with a and b. A rect seen from any foot
// point is four of them added and subtracted.
double cornerRectSolidAngle(double a, double b, double h) {
  return std::atan(a * b / (h * std::sqrt(h * h + a * a + b * b)));
}

// A 2 x 2 rect 1e-3 above the probe, the probe 0.1 inside one edge: it fills nearly the
// whole upper hemisphere, its corners nearly on the horizon and their mean
// direction nearly horizontal (-x), away from much of what it covers. Whether a direction
// passes through it is where its ray meets the rect's plane.
TEST(PolygonLight, InsideANearHemisphereRectIsWhereTheRayMeetsIt) {
  const double h = 1e-3, fx = 0.9, fz = 0.3;  // the probe's foot on the rect: (fx, fz)
  const Light l = rectLight({0.0, h, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 1.0);  // facing -y
  const glm::dvec3 probe(fx, 0.0, fz);
  const std::vector<glm::dvec3> p = polygonAsSeenFrom(l, probe);
  ASSERT_EQ(p.size(), 4u);
  const auto hits = [&](const glm::dvec3& w, double margin) {  // 1: in, 0: out, -1: too close
    if (!(w.y > 0.0)) return 0;
    const double x = fx + h * w.x / w.y, z = fz + h * w.z / w.y;
    const double edge = std::min(1.0 - std::abs(x), 1.0 - std::abs(z));
    return edge > margin ? 1 : edge < -margin ? 0 : -1;
  };
  // Towards +x, past the near edge's corners' mean: in; just under the horizon: out.
  EXPECT_TRUE(insidePolygon(p, glm::normalize(glm::dvec3(0.5, 1.0, 0.0))));
  EXPECT_TRUE(insidePolygon(p, glm::normalize(glm::dvec3(0.05, 1e-3, 0.0))));
  EXPECT_FALSE(insidePolygon(p, glm::normalize(glm::dvec3(0.2, 1e-3, 0.0))));
  EXPECT_FALSE(insidePolygon(p, glm::normalize(glm::dvec3(-1.0, -1e-4, 0.0))));
  const std::vector<glm::dvec3> dirs = fibonacciSphere(200000);
  int in = 0, checked = 0;
  for (const glm::dvec3& w : dirs) {
    const bool inside = insidePolygon(p, w);
    in += inside;
    const int expected = hits(w, 1e-9);
    if (expected < 0) continue;
    ++checked;
    ASSERT_EQ(inside, expected == 1) << w.x << " " << w.y << " " << w.z;
  }
  EXPECT_GT(checked, 199000);
  // The indicator's mean over the sphere is the rect's solid angle.
  const double exact =
      cornerRectSolidAngle(1.0 - fx, 1.0 - fz, h) + cornerRectSolidAngle(1.0 + fx, 1.0 - fz, h) +
      cornerRectSolidAngle(1.0 - fx, 1.0 + fz, h) + cornerRectSolidAngle(1.0 + fx, 1.0 + fz, h);
  EXPECT_GT(exact, 0.99 * 2.0 * pi);
  EXPECT_NEAR(polygonSolidAngle(p), exact, 1e-9);
  EXPECT_NEAR(4.0 * pi * in / double(dirs.size()), exact, 2e-3 * exact);
}

// An octagon about the pole +y with its corners 20 degrees below the equator, counter-
// clockwise as seen from the centre looking up at the pole (clockwise seen from above): it holds
// the whole upper hemisphere and more, 8 times the triangle (pole, c_0, c_1) (Van Oosterom &
// Strackee), 1.34 x 2 pi. Listed the other way round it is the rest of the sphere, about -y.
TEST(PolygonLight, APolygonOfMoreThanAHemisphereHoldsWhatItsCornersEncircle) {
  const int n = 8;
  const double theta = 110.0 * pi / 180.0;
  std::vector<glm::dvec3> big;
  for (int i = 0; i < n; ++i) {
    const double phi = 2.0 * pi * i / n;  // counter-clockwise looking up from the centre
    big.push_back(
        {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)});
  }
  const glm::dvec3 pole(0.0, 1.0, 0.0);
  const glm::dvec3 &a = big[0], &b = big[1];
  const double triangle =
      2.0 * std::atan2(std::abs(glm::dot(pole, glm::cross(a, b))),
                       1.0 + glm::dot(pole, a) + glm::dot(a, b) + glm::dot(b, pole));
  const double exact = n * triangle;
  ASSERT_GT(exact, 1.3 * 2.0 * pi);
  std::vector<glm::dvec3> small(big.rbegin(), big.rend());
  EXPECT_TRUE(insidePolygon(big, pole));
  EXPECT_TRUE(insidePolygon(big, glm::normalize(glm::dvec3(1.0, -0.1, 0.0))));
  EXPECT_FALSE(insidePolygon(big, -pole));
  EXPECT_FALSE(insidePolygon(small, pole));
  EXPECT_TRUE(insidePolygon(small, -pole));
  // Monte Carlo of the indicator (a Fibonacci lattice): the solid angle, and each direction
  // is in exactly one of the two.
  const std::vector<glm::dvec3> dirs = fibonacciSphere(200000);
  int in = 0;
  for (const glm::dvec3& w : dirs) {
    const bool inside = insidePolygon(big, w);
    in += inside;
    ASSERT_NE(inside, insidePolygon(small, w)) << w.x << " " << w.y << " " << w.z;
  }
  EXPECT_NEAR(4.0 * pi * in / double(dirs.size()), exact, 1e-3 * exact);
  // A distant polygon is the smaller region whichever way its corners are listed.
  Light reversed = poleTriangle(5.0);
  std::reverse(reversed.vertices.begin(), reversed.vertices.end());
  EXPECT_EQ(exactRadiance(reversed, glm::dvec3(0.0), glm::normalize(glm::dvec3(0.2, 0.5, -1))).g,
            5.0);
  EXPECT_EQ(exactRadiance(reversed, glm::dvec3(0.0), glm::normalize(glm::dvec3(0.2, -0.5, -1))).g,
            0.0);
}

}  // namespace
}  // namespace envlight::sh
