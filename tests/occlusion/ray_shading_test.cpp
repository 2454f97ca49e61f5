// The ray-traced shading reference against closed forms: the white furnace, the
// brute-force irradiance of a map with suns, and a disk occluder's open fraction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/core/image_io.h"
#include "envlight/occlusion/ray_shading.h"
#include "envlight/sh/hygiene.h"
#include "envlight/sh/project.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

constexpr double kPi = std::numbers::pi;

// A disk of radius r at height h above the origin, facing down, as a 128-gon fan.
RayScene diskAbove(float h, float r) {
  std::vector<glm::vec3> p{{0.0f, h, 0.0f}};
  std::vector<glm::uvec3> t;
  const int n = 128;
  for (int i = 0; i < n; ++i) {
    const float a = 2.0f * float(kPi) * float(i) / float(n);
    p.emplace_back(r * std::cos(a), h, r * std::sin(a));
    t.emplace_back(0u, unsigned(1 + i), unsigned(1 + (i + 1) % n));
  }
  return RayScene(p, t);
}

TEST(RayShading, WhiteFurnaceExitsTheAlbedo) {
  const RayScene empty({}, {});
  const ImageRGB white(64, 32, glm::vec3(1.0f));
  RayShadingOptions o;
  o.samples = 256;
  const std::vector<glm::vec3> normals{{0, 1, 0}, {1, 0, 0}, glm::normalize(glm::vec3(1, -2, 3))};
  const std::vector<glm::vec3> positions(normals.size(), glm::vec3(0.0f));
  for (const glm::vec3& c : traceEnvironmentShading(empty, positions, normals, white, o)) {
    EXPECT_NEAR(c.x, o.albedo, 0.005 * o.albedo);
  }
  sh::LightingModel model;
  model.residual = sh::projectLatLong(white, 2);
  for (const glm::vec3& c : traceModelShading(empty, positions, normals, model, o)) {
    EXPECT_NEAR(c.y, o.albedo, 0.005 * o.albedo);
  }
}

TEST(RayShading, UnoccludedEqualsTheBruteForceIrradianceOfAMapWithSuns) {
  ImageRGB map = loadImage(test::sourcePath("envmaps/sky.exr")).image;
  sh::sanitiseEnvironment(map, "sky.exr");
  const RayScene empty({}, {});
  RayShadingOptions o;
  o.samples = 1024;
  std::vector<glm::vec3> normals;
  std::vector<glm::dvec3> dnormals = sh::fibonacciSphere(12);
  for (const glm::dvec3& n : dnormals) normals.emplace_back(n);
  const std::vector<glm::vec3> positions(normals.size(), glm::vec3(0.0f));
  const std::vector<glm::dvec3> exact = sh::bruteForceIrradiance(map, dnormals);
  const std::vector<glm::vec3> traced = traceEnvironmentShading(empty, positions, normals, map, o);
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const double expected = exact[i].y * o.albedo / kPi;
    EXPECT_NEAR(traced[i].y, expected, 0.02 * expected + 1e-4) << i;
  }
}

TEST(RayShading, DiskOccluderLeavesTheClosedFormOpenFraction) {
  const float h = 1.0f, r = 1.5f;
  const RayScene disk = diskAbove(h, r);
  const double open = h * h / (h * h + r * r);  // cosine-weighted, under a uniform sky
  const ImageRGB white(64, 32, glm::vec3(1.0f));
  RayShadingOptions o;
  o.samples = 1024;
  const std::vector<glm::vec3> p{{0, 0, 0}}, n{{0, 1, 0}};
  EXPECT_NEAR(traceEnvironmentShading(disk, p, n, white, o)[0].x / o.albedo, open, 0.02 * open);
  sh::LightingModel model;
  model.residual = sh::projectLatLong(white, 2);
  EXPECT_NEAR(traceModelShading(disk, p, n, model, o)[0].x / o.albedo, open, 0.02 * open);
  // A directional light straight above is blocked; one from the side is not.
  sh::Light above, side;
  above.type = side.type = sh::LightType::Directional;
  above.direction = {0, 1, 0};
  side.direction = glm::normalize(glm::dvec3(1, 0.2, 0));
  model.residual = sh::ShRgb(2);
  model.lights = {above};
  EXPECT_NEAR(traceModelShading(disk, p, n, model, o)[0].x, 0.0f, 1e-6f);
  model.lights = {side};
  EXPECT_NEAR(traceModelShading(disk, p, n, model, o)[0].x, o.albedo / kPi * 0.2 / std::sqrt(1.04),
              1e-4);
}

TEST(RayShading, BadArgumentsAreUsageErrors) {
  const RayScene empty({}, {});
  RayShadingOptions o;
  o.samples = 0;
  EXPECT_EQ(test::errorKindOf([&] {
              traceEnvironmentShading(empty, {{0, 0, 0}}, {{0, 1, 0}}, ImageRGB(4, 2), o);
            }),
            ErrorKind::Usage);
  o.samples = 4;
  EXPECT_EQ(test::errorKindOf([&] {
              traceEnvironmentShading(empty, {{0, 0, 0}}, {}, ImageRGB(4, 2), o);
            }),
            ErrorKind::Usage);
  EXPECT_EQ(test::errorKindOf([&] { traceEnvironmentShading(empty, {}, {}, ImageRGB(), o); }),
            ErrorKind::Usage);
}

}  // namespace
}  // namespace envlight
