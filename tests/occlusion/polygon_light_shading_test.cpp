// Polygon (rect) lights in the occlusion shading (mesh_shading.h, shading.h), the Embree
// reference (ray_reference.h) and their agreement, on a floor under a square light with and
// without a plate between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "envlight/occlusion/light_cone.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/ray_reference.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/polygon_light.h"
#include "polygon_sampling.h"
#include "stratified_sampling.h"

namespace envlight {
namespace {

constexpr double kRadiance = 3.0;
constexpr double kHalf = 0.25, kHeight = 2.0;  // the light: a square of side 0.5 at y = 2

// A square light of radiance kRadiance centred above the origin, facing down (u x v = -y).
sh::Light squareLight(glm::dvec3 centre = {0.0, kHeight, 0.0}) {
  sh::Light light;
  light.positioned = true;
  light.intensity = kRadiance;
  sh::setRectCorners(light, centre, {kHalf, 0.0, 0.0}, {0.0, 0.0, kHalf});
  return light;
}

sh::LightingModel lit(const sh::Light& light) {
  sh::LightingModel model;
  model.residual = sh::ShRgb(0);  // no environment: the light alone
  model.lights = {light};
  return model;
}

// Irradiance under the centre of a square of half side a at height h, parallel, facing the
// receiver: four times the corner rectangle's form factor (Howell's catalogue, C-11:
// F = 1 / (2 pi) [X / sqrt(1 + X^2) atan(Y / sqrt(1 + X^2)) + (X <-> Y)]), E = pi L F.
double squareIrradiance(double radiance, double a, double h) {
  const double x = a / h, s = std::sqrt(1.0 + x * x);
  return 4.0 * radiance * x / s * std::atan(x / s);
}

// A 2 x 2 floor of 8 x 8 quads, and optionally a 1.2 x 1.2 plate at height 0.5 above
// (plateX, 0.5, 0). The floor's vertices come first.
Mesh floorScene(bool plate, float plateX = 0.0f) {
  Mesh m = makePlane(8, 2.0f);
  if (plate) appendMesh(m, makePlane(6, 1.2f), glm::vec3(plateX, 0.5f, 0.0f));
  return m;
}

constexpr std::size_t kFloorVertices = 81;
constexpr std::size_t kCentre = 40;  // the floor vertex at the origin

// The floor vertices whose view of the light the plate at x = 0 covers entirely: from
// |x|, |z| <= 0.25 the light is within 14 degrees of vertical and the plate's edge beyond
// 35 degrees.
bool underThePlate(const glm::vec3& p) {
  return std::abs(p.x) <= 0.26f && std::abs(p.z) <= 0.26f;
}

TEST(PolygonLightShading, AnOpenReceiverGetsTheExactPolygonIrradiance) {
  const Mesh mesh = floorScene(false);
  const sh::LightingModel model = lit(squareLight());
  MeshShadingOptions options;
  const MeshShadingResult r = shadeMesh(mesh, mesh.positions, &model, options);
  const double expected =
      options.albedo / std::numbers::pi * squareIrradiance(kRadiance, kHalf, kHeight);
  ASSERT_EQ(mesh.positions[kCentre], glm::vec3(0.0f));
  EXPECT_NEAR(r.vertexRadiance[kCentre].g, expected, 1e-6 * expected);
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    ASSERT_EQ(r.lightVisibility[0][r.disks.diskOfVertex[v]], 1.0f) << v;  // nothing occludes
    const double e = sh::exactIrradiance(model.lights[0], glm::dvec3(mesh.positions[v]),
                                         glm::dvec3(0.0, 1.0, 0.0))
                         .g;
    EXPECT_NEAR(r.vertexRadiance[v].g, options.albedo / std::numbers::pi * e, 1e-6 * expected);
  }
}

TEST(PolygonLightShading, APlateBetweenShadowsTheReceiverAndMovedAsideDoesNot) {
  const sh::LightingModel model = lit(squareLight());
  MeshShadingOptions options;
  const double open =
      options.albedo / std::numbers::pi * squareIrradiance(kRadiance, kHalf, kHeight);
  const Mesh between = floorScene(true);
  const MeshShadingResult shadowed = shadeMesh(between, between.positions, &model, options);
  int under = 0;
  for (std::size_t v = 0; v < kFloorVertices; ++v) {
    if (!underThePlate(between.positions[v])) continue;
    ++under;
    EXPECT_LE(shadowed.vertexRadiance[v].g, 0.02 * open) << v;
  }
  EXPECT_EQ(under, 9);
  const Mesh aside = floorScene(true, 3.0f);
  const MeshShadingResult lit = shadeMesh(aside, aside.positions, &model, options);
  EXPECT_NEAR(lit.vertexRadiance[kCentre].g, open, 1e-6 * open);
  for (std::size_t v = 0; v < kFloorVertices; ++v) {
    if (underThePlate(aside.positions[v])) {
      EXPECT_EQ(lit.lightVisibility[0][lit.disks.diskOfVertex[v]], 1.0f) << v;
    }
  }
}

// Rays over a half plane x > 0 at height 1 between the receiver at the origin and a light
// symmetric about x = 0: exactly half of its irradiance is blocked.
TEST(PolygonLightShading, TheReferenceSeesHalfALightBehindAHalfPlane) {
  const std::vector<glm::vec3> halfPlane = {{0, 1, -50}, {50, 1, -50}, {50, 1, 50}, {0, 1, 50}};
  const RayScene scene(halfPlane, {{0, 1, 2}, {0, 2, 3}});
  const std::vector<glm::vec3> at = {glm::vec3(0.0f)}, up = {glm::vec3(0.0f, 1.0f, 0.0f)};
  RayReferenceOptions ro;
  sh::Light distant;  // a distant rect: directions around the zenith, 20 by 10 degrees
  distant.intensity = kRadiance;
  sh::setRectCorners(distant, {0.0, 1.0, 0.0}, {0.36, 0.0, 0.0}, {0.0, 0.0, 0.18});
  for (const sh::Light& light : {squareLight(), distant}) {
    const float v = traceLightVisibility(scene, at, up, light, 1024, ro)[0];
    EXPECT_NEAR(v, 0.5f, 0.02f) << (light.positioned ? "positioned" : "distant");
    const RayScene empty({}, {});  // occludes nothing
    EXPECT_EQ(traceLightVisibility(empty, at, up, light, 64, ro)[0], 1.0f);
    // Seen from behind (a positioned rect is one-sided) no light arrives.
    if (light.positioned) {
      EXPECT_EQ(traceLightVisibility(empty, {glm::vec3(0, 3, 0)}, up, light, 64, ro)[0], 0.0f);
    }
  }
}

// The tree's light visibility against Embree's on the floor's receivers (256 rays each):
// the mean and the largest absolute difference, and how many receivers are in penumbra.
struct VisibilityError {
  double mean = 0.0, worst = 0.0;
  int partial = 0;
};
VisibilityError treeAgainstRays(const Mesh& mesh, const sh::Light& light) {
  const sh::LightingModel model = lit(light);
  MeshShadingOptions options;
  const MeshShadingResult tree = shadeMesh(mesh, mesh.positions, &model, options);
  options.backend = OcclusionBackend::Reference;
  options.rays = 256;
  const MeshShadingResult rays = shadeMesh(mesh, mesh.positions, &model, options);
  VisibilityError e;
  for (std::size_t v = 0; v < kFloorVertices; ++v) {
    const std::size_t d = tree.disks.diskOfVertex[v];
    const double ref = rays.lightVisibility[0][d], got = tree.lightVisibility[0][d];
    if (ref > 0.05 && ref < 0.95) ++e.partial;
    e.mean += std::abs(got - ref) / double(kFloorVertices);
    e.worst = std::max(e.worst, std::abs(got - ref));
  }
  return e;
}

// The tree's query over the bounding cone against Embree's rays to points on the light, on
// a floor whose receivers the plate's edge puts in every state from lit to shadowed; and
// the same for a sphere light of the square's solid angle at its centre, whose cone is its
// own: the disks' error in the penumbra (a plate edge's disks reach past it), which the
// polygon's bounding cone (pi / 2 times the square's solid angle) must not make worse.
// Measured: the rect 0.044 mean, 0.37 worst; the sphere 0.050, 0.47.
TEST(PolygonLightShading, TheTreeAgreesWithTheReferenceInThePenumbra) {
  const Mesh mesh = floorScene(true);
  const glm::dvec3 centre(0.55, kHeight, 0.0);
  const VisibilityError rect = treeAgainstRays(mesh, squareLight(centre));
  sh::Light ball;
  ball.type = sh::LightType::Sphere;
  ball.positioned = true;
  ball.position = centre;
  ball.radius = 2.0 * kHalf / std::sqrt(std::numbers::pi);  // the square's area
  const VisibilityError sphere = treeAgainstRays(mesh, ball);
  EXPECT_GE(rect.partial, 15);  // the test sees a penumbra (19 receivers)
  EXPECT_LE(rect.mean, 0.05);
  EXPECT_LE(rect.worst, 0.4);
  EXPECT_LE(rect.mean, sphere.mean);
  EXPECT_LE(rect.worst, sphere.worst);
  std::printf("square: mean %.3f worst %.3f; sphere: mean %.3f worst %.3f\n", rect.mean, rect.worst,
              sphere.mean, sphere.worst);
}

// Strips of the square's area, across and along the plate's edge: the bounding cone holds
// ever more than the strip (docs/design.md). Measured: 4:1 0.050 / 0.078 mean, 16:1 0.085 /
// 0.110 mean, 0.55 worst.
TEST(PolygonLightShading, StripsErrMoreInThePenumbraAsTheirConeGrows) {
  const Mesh mesh = floorScene(true);
  for (double aspect : {4.0, 16.0}) {
    const double a = kHalf * std::sqrt(aspect), b = kHalf / std::sqrt(aspect);
    for (bool along : {false, true}) {
      sh::Light strip;
      strip.positioned = true;
      sh::setRectCorners(strip, {0.55, kHeight, 0.0}, {along ? a : b, 0.0, 0.0},
                         {0.0, 0.0, along ? b : a});
      const VisibilityError e = treeAgainstRays(mesh, strip);
      std::printf("%g:1 %s: mean %.3f worst %.3f\n", aspect, along ? "along x" : "along z", e.mean,
                  e.worst);
      EXPECT_GE(e.partial, 15);
      EXPECT_LE(e.mean, 0.12) << aspect;
      EXPECT_LE(e.worst, 0.6) << aspect;
    }
  }
}

// Whether unit w passes through the convex polygon with corners `p`: on the same side of
// every edge's great circle. The test's own reference, independent of sh::insidePolygon
// (which must also hold polygons that are not convex).
bool inside(const std::vector<glm::dvec3>& p, const glm::dvec3& w) {
  int positive = 0, negative = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double side = glm::dot(w, glm::normalize(glm::cross(p[i], p[(i + 1) % p.size()])));
    positive += side > -1e-12;
    negative += side < 1e-12;
  }
  return positive == int(p.size()) || negative == int(p.size());
}

// The reference's directions are uniform in solid angle: the solid angle times the mean
// cosine of 4096 stratified ones is Lambert's exact E / L, for a small square, a square
// of 2000 x 2000 one unit away (area sampling would put almost every ray past 80 degrees)
// and a distant pentagon low on the sky, its horizon crossing it.
TEST(PolygonLightShading, TheReferencesDirectionsAreUniformOverThePolygon) {
  sh::Light huge, pentagon;
  huge.positioned = true;
  sh::setRectCorners(huge, {0.3, 1.0, -0.2}, {1000.0, 0.0, 0.0}, {0.0, 0.0, 1000.0});
  pentagon.type = sh::LightType::Polygon;
  for (int i = 0; i < 5; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 5.0;
    pentagon.vertices.push_back({std::cos(a) * 0.4, 0.1 + 0.4 * std::sin(a), 1.0});
  }
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.2, 1.0, 0.1));
  for (const sh::Light& light : {squareLight(), huge, pentagon}) {
    const std::vector<glm::dvec3> corners = sh::polygonAsSeenFrom(light, glm::dvec3(0.0));
    const sampling::PolygonSampler sampler(corners);
    ASSERT_TRUE(sampler.valid());
    EXPECT_NEAR(sampler.solidAngle(), sh::polygonSolidAngle(corners), 1e-12);
    sampling::Rng rng(1, 0, 0);
    const sampling::Strata strata(4096);
    double sum = 0.0;
    for (int i = 0; i < strata.count; ++i) {
      const glm::dvec3 w = sampler.direction(strata.sample(i, rng));
      ASSERT_TRUE(inside(corners, w)) << i;
      sum += std::max(0.0, glm::dot(n, w));
    }
    const double exact = sh::polygonIrradianceFactor(corners, n);
    EXPECT_NEAR(sampler.solidAngle() * sum / strata.count, exact, 2e-3 * exact)
        << light.vertices[0].x;
  }
}

TEST(PolygonLightShading, TheConeBoundsTheCornersAndIsTheCapForOtherLights) {
  const sh::Light light = squareLight();
  const LightCone cone = lightConeAsSeenFrom(light, glm::dvec3(0.0));
  ASSERT_TRUE(cone.visible);
  EXPECT_NEAR(cone.axis.y, 1.0, 1e-12);
  EXPECT_NEAR(cone.radius, std::atan(kHalf * std::sqrt(2.0) / kHeight), 1e-12);
  EXPECT_FALSE(lightConeAsSeenFrom(light, {0.0, 3.0, 0.0}).visible);  // its back
  sh::Light sun;
  sun.type = sh::LightType::Sphere;
  sun.angularRadius = 0.01;
  const LightCone cap = lightConeAsSeenFrom(sun, glm::dvec3(0.0));
  EXPECT_TRUE(cap.visible);
  EXPECT_EQ(cap.radius, 0.01);
}

}  // namespace
}  // namespace envlight
