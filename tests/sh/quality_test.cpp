#include "envlight/sh/quality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "envlight/core/latlong.h"
#include "envlight/core/luminance.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/hygiene.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/polygon_light.h"
#include "envlight/sh/project.h"
#include "envlight/sh/sphere_minimum.h"
#include "tests/sh/interior_maps.h"
#include "tests/test_paths.h"

namespace envlight::sh {
namespace {

using std::numbers::pi;

ImageRGB bundledMap(const std::string& name) {
  const std::string path = test::sourcePath("envmaps/" + name + ".exr");
  ImageRGB map = loadImage(path).image;
  sanitiseEnvironment(map, path);
  return map;
}

// Radiance `value` over the cap of angular radius `radius` about `axis` (texel centres).
void paintCap(ImageRGB& map, const glm::dvec3& axis, double radius, float value,
              double inner = -1.0) {
  for (int j = 0; j < map.height; ++j)
    for (int i = 0; i < map.width; ++i) {
      const double c = glm::dot(latlong::pixelCentreDirection(i, j, map.width, map.height), axis);
      if (c >= std::cos(radius) && (inner < 0.0 || c < std::cos(inner)))
        map.at(i, j) = glm::vec3(value);
    }
}

ImageRGB sunMap() {
  ImageRGB map(512, 256, glm::vec3(0.5f));
  paintCap(map, glm::normalize(glm::dvec3(0.3, 0.7, -0.4)), 2.0 * pi / 180.0, 2000.0f);
  return map;
}

TEST(Quality, OrderAndLightsFollowTheMap) {
  const ImageRGB constant(64, 32, glm::vec3(0.5f));
  const QualityChoice flat = chooseQuality(constant, {});
  EXPECT_TRUE(flat.met);
  EXPECT_EQ(flat.order, 0);
  EXPECT_EQ(flat.extractedLights, 0);
  EXPECT_LT(flat.error.meanRelative, 1e-4);  // float pixels: 2.6e-6 measured

  ImageRGB sun(128, 64, glm::vec3(1.0f));
  sun.at(30, 12) = glm::vec3(2e5f);
  const QualityChoice lit = chooseQuality(sun, {});
  EXPECT_TRUE(lit.met);
  EXPECT_GE(lit.extractedLights, 1);
  EXPECT_LE(lit.error.meanRelative, 0.01);
  EXPECT_LE(lit.error.maxOfMean, 0.05);
  EXPECT_TRUE(meetsTolerance(lit.error, 0.01));
}

// The default choice's windowed residual (what radiance.exr holds) is >= -1 % of the
// model's mean radiance (residual and lights, per channel) everywhere, and its error was
// measured on that windowed model.
QualityChoice expectNoRinging(const ImageRGB& map, const std::string& name, int normals = 256) {
  SCOPED_TRACE(name);
  QualityRequest request;
  request.normals = normals;
  const QualityChoice c = chooseQuality(map, request);
  const ShRgb windowed = c.model.windowedResidual();
  glm::dvec3 mean = windowed.coeffs[0] / std::sqrt(4.0 * pi);
  for (const Light& l : c.model.lights)
    mean += projectLight(l, glm::dvec3(0.0), 0).coeffs[0] / std::sqrt(4.0 * pi);
  const glm::dvec3 minimum = minimumPerChannel(windowed);
  for (int ch = 0; ch < 3; ++ch) EXPECT_GE(minimum[ch], -0.01 * mean[ch]) << "channel " << ch;
  EXPECT_NEAR(c.minimumRadiance, std::min({minimum.r, minimum.g, minimum.b}), 1e-9 * mean.g);
  const IrradianceError again =
      irradianceError(c.model, antipodalFibonacciSphere(normals),
                      hierarchicalIrradiance(map, antipodalFibonacciSphere(normals)));
  EXPECT_DOUBLE_EQ(again.meanRelative, c.error.meanRelative);
  return c;
}

TEST(Quality, DefaultChoiceDoesNotRing) {
  // The bundled maps: DefaultBakesMeetTheFloorAndTheTargetWithin25Coefficients.
  expectNoRinging(sunMap(), "sun");
}

// The bake's target: mean <= 1 %, max <= 5 % of the mean irradiance, <= 25 coefficients
// and minLights..4 lights.
void expectTheBakeTarget(const QualityChoice& c, int minLights = 0) {
  EXPECT_TRUE(c.met);
  EXPECT_LE(c.error.meanRelative, 0.01);
  EXPECT_LE(c.error.maxOfMean, 0.05);
  EXPECT_LE(coefficientCount(c.order), 25);
  EXPECT_GE(c.extractedLights, minLights);
  EXPECT_LE(c.extractedLights, 4);
}

TEST(Quality, DefaultBakesMeetTheFloorAndTheTargetWithin25Coefficients) {
  // The target (mean <= 1 %, max <= 5 %, <= 25 coefficients, <= 4 lights) with the
  // default window, at the bake's 1024 normals. The Gaussian window alone misses it on city
  // (1.99 % mean) and park (1.50 %): deringing (dering.h) keeps the irradiance (by the
  // least irradiance change: 0.73 % and 0.44 %).
  // studio met it once its softboxes were cut down to the dark room around them
  // (ExtractionOptions::growToFalloff: 1.92 % at 81 coefficients before, docs/results.md).
  for (const char* name : {"city", "park", "sky", "studio"}) {
    SCOPED_TRACE(name);
    expectTheBakeTarget(expectNoRinging(bundledMap(name), name, 1024));
  }
}

// A covered walkway lit through strips of windows: four strips 3.5 degrees tall on each of
// two facing walls, 100 times a dim interior, the ground outside below them: no compact
// source, its peak under 20 times the map's mean. It meets the target with <= 25
// coefficients and <= 4 lights. Before the lights were chosen by the measured error, no
// region qualified as a source and it took 36 coefficients; deringed with bands 0..2 kept
// it took order 4 and a light (0.84 %); by the least irradiance change, order 4 and no
// light (0.60 %).
TEST(Quality, StripsOfWindowsMeetTheTarget) {
  ImageRGB map(512, 256, glm::vec3(0.03f, 0.025f, 0.02f));
  for (int j = 0; j < map.height; ++j)
    for (int i = 0; i < map.width; ++i) {
      const glm::dvec3 d = latlong::pixelCentreDirection(i, j, map.width, map.height);
      const double elevation = std::asin(std::clamp(d.y, -1.0, 1.0)) * 180.0 / pi;
      const bool wall = std::abs(d.x) >= std::cos(40.0 * pi / 180.0) * std::hypot(d.x, d.z);
      if (!wall) continue;
      if (elevation < -5.0) map.at(i, j) = glm::vec3(0.3f, 0.28f, 0.25f);
      for (int k = 0; k < 4; ++k)
        if (elevation >= 5.0 + 9.0 * k && elevation <= 8.5 + 9.0 * k)
          map.at(i, j) = glm::vec3(2.4f, 2.8f, 3.6f);
    }
  QualityRequest request;
  request.normals = 1024;
  expectTheBakeTarget(chooseQuality(map, request));
}

// Rooms lit through windows: their windows carry most of the light, at a few times the
// map's mean. An office with two windows of four panes and the sun through one; a bay of
// three windows 35 to 60 degrees wide. Before the second search took every texel above
// twice the mean, bridged mullions and kept a sun apart from its window, the office took
// 49 coefficients and one light, and the bay missed 1 % at 81 coefficients.
TEST(Quality, RoomsLitThroughWindowsTakeTheirWindowsAsLights) {
  const glm::vec3 sky(1.2f, 1.5f, 2.0f);
  const ImageRGB office =
      test::interior({{10, 40, -5, 35, sky, {25}, {15}}, {50, 80, -5, 35, sky, {65}, {15}}},
                     {{30, 25, 1.0, 3000}});
  const ImageRGB bay = test::interior(
      {{-70, -35, -10, 30, sky}, {-30, 30, -10, 30, sky, {-10, 10}}, {35, 70, -10, 30, sky}});
  for (const auto& [name, map] : {std::pair{"office", &office}, std::pair{"bay", &bay}}) {
    SCOPED_TRACE(name);
    expectTheBakeTarget(expectNoRinging(*map, name, 1024), 2);
  }
}

// A hall: six clerestory windows in a row and a door, seven sources for four lights. With
// four of them lights and the rest left to the residual it met 1 % only at order 6 (deringed
// by the least irradiance change, one light, 0.85 %): at order 4 the best, four lights,
// read 1.10 %. All seven found and grouped into rects (groupSources), it meets the target
// at the lowest orders (order 2, three lights: two rows of three windows and the door,
// docs/results.md, "Irradiance accuracy per map").
TEST(Quality, AHallOfSevenWindowsMeetsTheTargetWithItsWindowsGrouped) {
  const glm::vec3 sky(2.0f, 2.2f, 2.5f);
  std::vector<test::Window> windows;
  for (int i = 0; i < 6; ++i) windows.push_back({-150.0 + 25 * i, -135.0 + 25 * i, 45, 60, sky});
  windows.push_back({100, 120, -30, 10, glm::vec3(0.8f, 0.9f, 1.0f)});
  const QualityChoice c = expectNoRinging(test::interior(windows), "hall", 1024);
  expectTheBakeTarget(c, 2);
  // Grouped: some light holds more than one window's centre.
  int most = 0;
  for (const ExtractedLight& e : c.extracted) {
    ASSERT_EQ(e.light.type, LightType::Polygon);
    int held = 0;
    for (const test::Window& w : windows) {
      const double az = 0.5 * (w.azimuth0 + w.azimuth1) * pi / 180.0,
                   el = 0.5 * (w.elevation0 + w.elevation1) * pi / 180.0;
      const glm::dvec3 d(std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az));
      held += insidePolygon(orientedPolygon(e.light, glm::dvec3(0.0)), d);
    }
    most = std::max(most, held);
  }
  EXPECT_GE(most, 2);
}

// Above order 8 (given, never chosen) the least-change programme's cost, growing as the
// coefficients cubed, is not paid: park at order 12 is windowed as before (with the
// programme it took the least change, in 2.3 s of bake against 0.5 s).
TEST(Quality, AGivenOrderAbove8IsNotDeringedByTheLeastChange) {
  QualityRequest request;
  request.order = 12;
  const QualityChoice c = chooseQuality(bundledMap("park"), request);
  EXPECT_EQ(c.order, 12);
  EXPECT_FALSE(c.deringedByLeastChange);
}

TEST(Quality, WindowNoneIsTheRawProjection) {
  const ImageRGB map = bundledMap("studio");
  QualityRequest request;
  request.order = 4;
  request.lights = 0;
  request.window = WindowKind::None;
  request.normals = 64;
  const QualityChoice c = chooseQuality(map, request);
  EXPECT_EQ(c.order, 4);
  EXPECT_EQ(c.windowStrength, 0.0);
  const ShRgb raw = projectLatLong(map, 4), windowed = c.model.windowedResidual();
  for (std::size_t k = 0; k < raw.coeffs.size(); ++k)  // to the rounding of the parallel sums
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(windowed.coeffs[k][ch], raw.coeffs[k][ch], 1e-12 * std::abs(raw.coeffs[0][ch]));
  // Studio rings at order 4 unwindowed; the minimum is reported as it is.
  EXPECT_LT(c.minimumRadiance, 0.0);
  EXPECT_NEAR(c.minimumRadiance, minimumOverSphere(raw), 1e-9 * std::abs(raw.coeffs[0].g));
}

TEST(Quality, RefusesAbsurdRequests) {
  const ImageRGB map(16, 8, glm::vec3(1.0f));
  QualityRequest r;
  r.tolerance = 1.5;
  EXPECT_THROW(chooseQuality(map, r), Error);
  r = {};
  r.order = 9;  // a 16 x 8 map supports order 7
  EXPECT_THROW(chooseQuality(map, r), Error);
  r = {};
  r.normals = 3;
  EXPECT_THROW(chooseQuality(map, r), Error);
}

TEST(Extraction, OneSourceIsOneLight) {
  // A softbox: a 1-degree core of radiance 5000 in a glow of 90 out to 3 degrees. The glow
  // is under 2 % of the peak, so the first extraction cuts the core only; once the core is
  // gone the glow qualifies by itself, a second light in the same place. It is merged: one
  // light, carrying the whole source's flux above the background.
  const glm::dvec3 axis = glm::normalize(glm::dvec3(-0.6, 0.5, 0.3));
  ImageRGB map(512, 256, glm::vec3(0.5f));
  paintCap(map, axis, 3.0 * pi / 180.0, 90.0f);
  paintCap(map, axis, 1.0 * pi / 180.0, 5000.0f);
  double excess = 0.0;
  for (int j = 0; j < map.height; ++j)
    for (int i = 0; i < map.width; ++i)
      excess += (map.at(i, j).g - 0.5) * latlong::rowTexelSolidAngle(j, 512, 256);
  ImageRGB probe = map;
  ASSERT_TRUE(extractBrightest(probe).has_value());
  auto second = extractBrightest(probe);
  ASSERT_TRUE(second.has_value());  // the glow, found again
  ImageRGB residual = map;
  const std::vector<ExtractedLight> lights = extractLights(residual, 4);
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_GT(glm::dot(lights[0].light.direction, axis), std::cos(0.1 * pi / 180.0));
  const Light& l = lights[0].light;
  const double flux = l.color.g * l.intensity * 2.0 / (1.0 + std::cos(l.angularRadius));
  EXPECT_NEAR(flux, excess, 0.01 * excess);

  // Two suns 30 degrees apart stay two lights.
  ImageRGB two(512, 256, glm::vec3(0.5f));
  const glm::dvec3 other = glm::normalize(axis + glm::dvec3(0.0, 0.9, 0.0));
  ASSERT_LT(glm::dot(axis, other), std::cos(20.0 * pi / 180.0));
  paintCap(two, axis, 1.0 * pi / 180.0, 5000.0f);
  paintCap(two, other, 1.0 * pi / 180.0, 4000.0f);
  EXPECT_EQ(extractLights(two, 4).size(), 2u);
}

TEST(Extraction, StudioSoftboxesAreExtractedOnce) {
  ImageRGB map = bundledMap("studio");
  const std::vector<ExtractedLight> lights = extractLights(map, 4);
  ASSERT_GE(lights.size(), 2u);
  for (std::size_t a = 0; a < lights.size(); ++a)
    for (std::size_t b = a + 1; b < lights.size(); ++b)
      EXPECT_FALSE(sameSource(lights[a].light, lights[b].light));
}

}  // namespace
}  // namespace envlight::sh
