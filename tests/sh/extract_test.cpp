#include "envlight/sh/extract.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>

#include "envlight/core/latlong.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/polygon_light.h"
#include "envlight/sh/project.h"
#include "tests/sh/interior_maps.h"

namespace envlight::sh {
namespace {

using std::numbers::pi;

// A uniform background of radiance 0.5 with a sun: a cap of radiance 2000 and angular
// radius 2 degrees around `axis`, rasterised into a 512x256 map.
ImageRGB sunMap(const glm::dvec3& axis, double radius = 2.0 * pi / 180.0) {
  ImageRGB map(512, 256, glm::vec3(0.5f));
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 512; ++i)
      if (glm::dot(latlong::pixelCentreDirection(i, j, 512, 256), axis) >= std::cos(radius))
        map.at(i, j) = glm::vec3(2000.0f);
  return map;
}

TEST(Extraction, RecoversASunAndLeavesTheBackground) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 0.7, -0.4));
  ImageRGB map = sunMap(axis);
  const ImageRGB original = map;
  auto sun = extractBrightest(map);
  ASSERT_TRUE(sun.has_value());
  EXPECT_GT(glm::dot(sun->light.direction, axis),
            std::cos(0.2 * pi / 180.0));  // within 0.2 degrees
  EXPECT_NEAR(sun->light.angularRadius, 2.0 * pi / 180.0, 0.2 * pi / 180.0);
  for (const glm::vec3& p : map.pixels)
    EXPECT_NEAR(p.g, 0.5f, 1e-6f);  // the hole is filled with the background
  // Flux is conserved: the light's cap plus the filled map integrate to the original.
  double capFlux = 0.0;  // of the rasterised sun, above the background
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 512; ++i)
      if (original.at(i, j).g > 1.0f)
        capFlux += (2000.0 - 0.5) * latlong::rowTexelSolidAngle(j, 512, 256);
  const double lightFlux = sun->light.color.g * 2.0 /
                           (1.0 + std::cos(sun->light.angularRadius));  // E = F (1 + cos a) / 2
  EXPECT_NEAR(lightFlux, capFlux, 1e-9 * capFlux);
  // Nothing else qualifies.
  EXPECT_FALSE(extractBrightest(map).has_value());
}

TEST(Extraction, MakesNineCoefficientsAccurateUnderASun) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(-0.2, 0.5, 0.6));
  const ImageRGB map = sunMap(axis);
  const std::vector<glm::dvec3> normals = fibonacciSphere(400);
  const std::vector<glm::dvec3> reference = bruteForceIrradiance(map, normals);
  LightingModel plain;
  plain.residual = projectLatLong(map, 2);
  LightingModel extracted;
  ImageRGB residual = map;
  for (const ExtractedLight& l : extractLights(residual, 4)) extracted.lights.push_back(l.light);
  extracted.residual = projectLatLong(residual, 2);
  const IrradianceError before = irradianceError(plain, normals, reference);
  const IrradianceError after = irradianceError(extracted, normals, reference);
  EXPECT_GT(before.meanRelative, 0.05);  // a sun rings badly at order 2
  EXPECT_LT(after.meanRelative, 0.01);
  EXPECT_LT(after.maxOfMean, 0.05);
}

// A softbox in a dark room (0.01): 20 x 20 degrees of radiance 100 (in azimuth and
// elevation about azimuth 40, elevation 20 degrees), its rim falling linearly to the room's
// level over 4 degrees, from 5: below 8x the map's mean, so out of the source's core. The
// cut grows through the rim (its square rings are the texel rings the region grows by) down
// to the room, which is then all that is left, and the light carries the whole softbox's
// flux above it; cut at the core's edge, the rim stays in the residual.
TEST(Extraction, TheCutGrowsThroughASoftboxsRimToTheRoom) {
  const int w = 512, h = 256;
  const double room = 0.01, deg = pi / 180.0;
  ImageRGB map(w, h, glm::vec3(float(room)));
  double excess = 0.0, core = 0.0;  // the softbox's flux above the room; the core's solid angle
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const glm::dvec3 d = latlong::pixelCentreDirection(i, j, w, h);
      const double az = std::atan2(d.x, -d.z), el = std::asin(d.y);
      const double out = std::max(std::abs(az - 40 * deg), std::abs(el - 20 * deg)) - 10 * deg;
      double l = room;
      if (out < 0.0)
        l = 100.0;
      else if (out < 4 * deg)
        l = room + (5.0 - room) * (1.0 - out / (4 * deg));
      map.at(i, j) = glm::vec3(float(l));
      const double omega = latlong::rowTexelSolidAngle(j, w, h);
      excess += (double(map.at(i, j).g) - double(float(room))) * omega;
      if (out < 0.0) core += omega;
    }
  ImageRGB grown = map, atTheEdge = map;
  const auto light = extractBrightest(grown);
  ASSERT_TRUE(light.has_value());
  for (const glm::vec3& p : grown.pixels) ASSERT_NEAR(p.g, room, 1e-6);
  const double flux = light->light.color.g * 2.0 / (1.0 + std::cos(light->light.angularRadius));
  EXPECT_NEAR(flux, excess, 1e-6 * excess);
  // The light keeps the core's shape: a cap of the core's solid angle.
  EXPECT_NEAR(2.0 * pi * (1.0 - std::cos(light->light.angularRadius)), core, 1e-9);
  ExtractionOptions plain;
  plain.growToFalloff = false;
  ASSERT_TRUE(extractBrightest(atTheEdge, plain).has_value());
  float rim = 0.0f;
  for (const glm::vec3& p : atTheEdge.pixels) rim = std::max(rim, p.g);
  EXPECT_GT(rim, 4.0f);
}

// A sun in a sky that falls off from it all the way round (radiance 1 + 10^4 / (1 + (g /
// 1 degree)^2) at angle g from it): each ring is darker than the last to the antisolar
// point, but the cut stops before it passes a hemisphere's solid angle (its rings are
// squares of texels, not circles), leaving the far side as it was.
TEST(Extraction, TheCutStopsShortOfAHemisphere) {
  const int w = 256, h = 128;
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.2, 0.6, -0.5));
  ImageRGB map(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const glm::dvec3 d = latlong::pixelCentreDirection(i, j, w, h);
      const double g = std::acos(std::clamp(glm::dot(d, axis), -1.0, 1.0)) * 180.0 / pi;
      map.at(i, j) = glm::vec3(float(1.0 + 1e4 / (1.0 + g * g)));
    }
  ImageRGB cut = map;
  ASSERT_TRUE(extractBrightest(cut).has_value());
  double changed = 0.0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      if (cut.at(i, j).g == map.at(i, j).g) continue;
      changed += latlong::rowTexelSolidAngle(j, w, h);
      EXPECT_GT(glm::dot(latlong::pixelCentreDirection(i, j, w, h), axis), -0.5) << i << " " << j;
    }
  EXPECT_GT(changed, 0.5 * pi);  // it did grow, far past the core
  EXPECT_LE(changed, 2.0 * pi);
}

// Rects side by side (strips of windows, rows of tubes) have bounding cones that overlap
// though neither holds the other: distinct sources, not merged. A rect and a glow about its
// centre, or the same rect found again, are one source.
TEST(Extraction, RectsSideBySideAreDistinctSources) {
  const auto rect = [](const glm::dvec3& centre) {
    Light l;
    l.type = LightType::Polygon;
    l.positioned = false;
    setRectCorners(l, centre, glm::dvec3(0.0, 0.0, 0.5), glm::dvec3(0.0, 0.04, 0.0));
    return l;
  };
  const Light a = rect(glm::dvec3(1.0, 0.3, 0.0)), b = rect(glm::dvec3(1.0, 0.45, 0.0));
  const double angle = std::acos(glm::dot(a.direction, b.direction));
  ASSERT_LT(angle, a.angularRadius + b.angularRadius);  // the cones overlap
  EXPECT_FALSE(sameSource(a, b));
  EXPECT_FALSE(sameSource(b, a));
  EXPECT_TRUE(sameSource(a, rect(glm::dvec3(1.0, 0.31, 0.02))));
  Light glow;
  glow.type = LightType::Directional;
  glow.direction = glm::normalize(glm::dvec3(1.0, 0.3, 0.1));
  glow.angularRadius = 0.05;
  EXPECT_TRUE(sameSource(a, glow));
  EXPECT_TRUE(sameSource(glow, a));
}

// The second search's options, with rects, as quality.cpp's chooseQuality takes them.
ExtractionOptions windowSearch() {
  ExtractionOptions o;
  o.shapes = true;
  return windowSearch(o);
}

// A bright patch of sky (a glow 17 degrees wide, 6 times the sky at its peak and about 5
// times the map's mean) is no window: its region is under twice as bright as the sky
// around it, and the window search takes nothing, where any region would do without the
// contrast test.
TEST(Extraction, ABrightPatchOfSkyIsNoWindow) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 0.5, -0.8));
  ImageRGB sky(512, 256);
  for (int j = 0; j < sky.height; ++j)
    for (int i = 0; i < sky.width; ++i) {
      const double c = glm::dot(latlong::pixelCentreDirection(i, j, 512, 256), axis);
      sky.at(i, j) = glm::vec3(float(1.0 + 5.0 * std::exp(-(1.0 - c) / 0.045)));
    }
  ImageRGB map = sky;
  EXPECT_FALSE(extractBrightest(map, windowSearch()).has_value());
  ExtractionOptions anyRegion = windowSearch();
  anyRegion.minContrast = 0.0;
  map = sky;
  EXPECT_TRUE(extractBrightest(map, anyRegion).has_value());
}

double brightSolidAngle(const ImageRGB& map, float above) {
  double omega = 0.0;
  for (int j = 0; j < map.height; ++j)
    for (int i = 0; i < map.width; ++i)
      if (map.at(i, j).g > above) omega += latlong::rowTexelSolidAngle(j, map.width, map.height);
  return omega;
}

// A window of four panes parted by mullions 2 degrees wide is one source: one rect over
// the whole window, not a light per pane. Without bridging the cut takes one pane.
TEST(Extraction, MullionsDoNotSplitAWindow) {
  for (const int width : {512, 2048}) {  // bridging samples a sparser grid at 2048
    SCOPED_TRACE(width);
    const ImageRGB room =
        test::interior({{10, 40, -5, 35, {1.2f, 1.5f, 2.0f}, {25}, {15}}}, {}, width);
    const double panes = brightSolidAngle(room, 1.0f);
    ImageRGB map = room;
    const auto window = extractBrightest(map, windowSearch());
    ASSERT_TRUE(window.has_value());
    EXPECT_EQ(window->light.type, LightType::Polygon);
    EXPECT_GE(window->solidAngle, 0.98 * panes);
    // The rect covers the window, mullions and all: 30 degrees of azimuth from -5 to 35 of
    // elevation, (sin 35 - sin -5) pi / 6 sr.
    const double rect = polygonSolidAngle(orientedPolygon(window->light, glm::dvec3(0.0)));
    const double whole = (std::sin(35.0 * pi / 180.0) + std::sin(5.0 * pi / 180.0)) * pi / 6.0;
    EXPECT_NEAR(rect, whole, 0.05 * whole);
    EXPECT_LT(brightSolidAngle(map, 1.0f), 0.02 * panes);

    ExtractionOptions unbridged = windowSearch();
    unbridged.bridgeAngle = 0.0;
    map = room;
    const auto pane = extractBrightest(map, unbridged);
    ASSERT_TRUE(pane.has_value());
    EXPECT_LT(pane->solidAngle, 0.3 * panes);
  }
}

// A sun seen through a window: the window holds the sun's direction (sameSource), but the
// window's flux merged into the sun would shine from the sun, past the merge budget: two
// lights. With no budget they merge, as a glow about its source does.
TEST(Extraction, ASunSeenThroughAWindowIsASourceOfItsOwn) {
  const ImageRGB room =
      test::interior({{10, 40, -5, 35, {1.2f, 1.5f, 2.0f}}}, {{30, 25, 1.0, 3000}});
  ExtractionOptions options = windowSearch();
  options.minPeakOverMean = 50.0;  // the sun is found by the first search, as in a bake
  options.mergeBudget = 0.01;      // irradiance (luminance) the merge may add; the map's ~1
  ImageRGB map = room;
  std::vector<ExtractedLight> lights;
  ASSERT_TRUE(extractNextSource(map, lights, options));
  options.minPeakOverMean = 4.0;
  ASSERT_TRUE(extractNextSource(map, lights, options));
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_LT(lights[0].solidAngle, 0.01);
  EXPECT_GT(lights[1].solidAngle, 0.25);
  EXPECT_TRUE(sameSource(lights[0].light, lights[1].light));  // the window holds the sun

  map = room;
  lights.clear();
  options.minPeakOverMean = 50.0;
  options.mergeBudget = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(extractNextSource(map, lights, options));
  options.minPeakOverMean = 4.0;
  EXPECT_FALSE(extractNextSource(map, lights, options));
  EXPECT_EQ(lights.size(), 1u);  // the window went into the sun's light
}

// Two rows of four windows (10 degrees wide, 10 apart), eight sources, grouped into two
// lights: each row becomes one rect (a join across the rows, 60 degrees apart, would
// misplace far more irradiance than any within a row), the flux is conserved, and the two
// rects' irradiance stays close to the eight windows': each keeps its row's centroid and
// second moments. At its worst (a normal whose horizon cuts a row) it was 5.0 % of the
// mean irradiance, 1.5 % on average.
TEST(Extraction, GroupedSourcesKeepTheirFluxAndTheirRows) {
  const glm::vec3 sky(2.0f, 2.2f, 2.5f);
  std::vector<test::Window> windows;
  for (int k = 0; k < 4; ++k) {
    windows.push_back({-60.0 + 20 * k, -50.0 + 20 * k, 40, 50, sky});
    windows.push_back({100.0 + 20 * k, 110.0 + 20 * k, -10, 0, sky});
  }
  ImageRGB map = test::interior(windows);
  const std::vector<ExtractedLight> sources = extractLights(map, 16, windowSearch());
  ASSERT_EQ(sources.size(), 8u);

  const std::optional<std::vector<ExtractedLight>> rows = groupSources(sources, 2);
  ASSERT_TRUE(rows.has_value());
  ASSERT_EQ(rows->size(), 2u);
  const glm::dvec3 probe(0.0);
  const auto flux = [](const Light& l) {
    return l.color * l.intensity * polygonSolidAngle(l.vertices);
  };
  for (const ExtractedLight& row : *rows) {
    ASSERT_EQ(row.light.type, LightType::Polygon);
    // It holds the centres of its row's windows and none of the other row's.
    const bool upper = row.light.direction.y > 0.3;
    glm::dvec3 members(0.0);
    for (const ExtractedLight& s : sources) {
      ASSERT_EQ(s.light.type, LightType::Polygon);
      const bool sameRow = (s.light.direction.y > 0.3) == upper;
      EXPECT_EQ(insidePolygon(orientedPolygon(row.light, probe), s.light.direction), sameRow);
      if (sameRow) members += flux(s.light);
    }
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(flux(row.light)[c], members[c], 1e-9 * members[c]);
  }
  // Irradiance at 256 normals against the eight lights', relative to its mean.
  double worst = 0.0, meanDifference = 0.0, mean = 0.0;
  const std::vector<glm::dvec3> normals = fibonacciSphere(256);
  for (const glm::dvec3& n : normals) {
    double grouped = 0.0, apart = 0.0;
    for (const ExtractedLight& e : *rows) grouped += exactIrradiance(e.light, probe, n).g;
    for (const ExtractedLight& e : sources) apart += exactIrradiance(e.light, probe, n).g;
    worst = std::max(worst, std::abs(grouped - apart));
    meanDifference += std::abs(grouped - apart) / double(normals.size());
    mean += apart / double(normals.size());
  }
  EXPECT_LT(meanDifference, 0.02 * mean);
  EXPECT_LT(worst, 0.08 * mean);

  // As many lights as sources: unchanged. None, or sources without samples: nothing.
  const std::optional<std::vector<ExtractedLight>> same = groupSources(sources, 8);
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->size(), 8u);
  EXPECT_FALSE(groupSources(sources, 0).has_value());
  std::vector<ExtractedLight> bare = sources;
  bare[3].coreSamples.clear();
  EXPECT_FALSE(groupSources(bare, 2).has_value());
}

TEST(Extraction, LeavesMapsWithoutCompactSourcesAlone) {
  ImageRGB flat(64, 32, glm::vec3(1.0f));
  EXPECT_FALSE(extractBrightest(flat).has_value());
  // A bright hemisphere is not compact.
  ImageRGB sky(64, 32, glm::vec3(0.01f));
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 64; ++i) sky.at(i, j) = glm::vec3(100.0f);
  EXPECT_FALSE(extractBrightest(sky).has_value());
}

}  // namespace
}  // namespace envlight::sh
