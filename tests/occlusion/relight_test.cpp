// Relighting from kept visibility (mesh_shading.h: queryLightVisibility,
// shadeFromVisibility) against shadeMesh from scratch under the same lighting: the
// n-direction visibility does not depend on the lighting (paper, sec. 3), so a lighting
// change that re-shades must give the same radiance as one that re-traces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "envlight/core/error.h"
#include "envlight/gl/context.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/rotation.h"

namespace envlight {
namespace {

sh::LightingModel baseLighting() {
  sh::LightingModel model;
  model.residual = sh::ShRgb(3);
  model.residual.coeffs[0] = {1.5, 1.4, 1.2};
  model.residual.coeffs[sh::index(1, 0)] = {0.8, 0.8, 1.0};
  model.residual.coeffs[sh::index(1, 1)] = {-0.3, -0.1, 0.0};
  model.residual.coeffs[sh::index(1, -1)] = {0.4, 0.2, 0.1};
  model.residual.coeffs[sh::index(2, 1)] = {0.2, -0.1, 0.1};
  model.residual.coeffs[sh::index(3, -2)] = {0.05, 0.1, -0.05};
  sh::Light sun;
  sun.type = sh::LightType::Sphere;
  sun.direction = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
  sun.angularRadius = 0.05;
  sun.intensity = 4.0;
  sh::Light lamp;
  lamp.type = sh::LightType::Point;
  lamp.positioned = true;
  lamp.position = {0.5, 2.0, 1.0};
  lamp.intensity = 2.0;
  model.lights = {sun, lamp};
  return model;
}

// The largest difference relative to the channel's value (floored at 1e-3 of the mean).
double worstRelative(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  double mean = 0.0;
  for (const glm::vec3& x : b) mean += double(x.r + x.g + x.b) / 3.0;
  mean /= double(std::max<std::size_t>(b.size(), 1));
  double worst = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(double(a[i][c]) - b[i][c]) /
                                  std::max(std::abs(double(b[i][c])), 1e-3 * mean));
    }
  }
  return worst;
}

class Relight : public ::testing::TestWithParam<OcclusionBackend> {};

TEST_P(Relight, EqualsAFromScratchShadeUnderTheSameLighting) {
  std::optional<decltype(gl::createHeadlessContext())> context;
  if (GetParam() == OcclusionBackend::Gpu) context.emplace(gl::createHeadlessContext());
  // The GPU pass on llvmpipe costs seconds on shapes: a torus, which shadows itself.
  const Mesh mesh = GetParam() == OcclusionBackend::Gpu ? makeTorus(28, 18) : makeShapes();
  MeshShadingOptions options;
  options.directions = 16;
  options.backend = GetParam();
  const sh::LightingModel before = baseLighting();
  MeshShadingResult kept = shadeMesh(mesh, mesh.positions, &before, options);
  ASSERT_TRUE(kept.tree);

  // Lighting-only changes: the environment turned and scaled, the sun's colour, the lamp
  // moved (its visibility queried again, the sun's kept), and another albedo.
  sh::LightingModel after = before;
  after.residual = sh::rotateAboutY(before.residual, 1.1);
  for (glm::dvec3& c : after.residual.coeffs) c *= 2.5;
  after.lights[0].color = {1.0, 0.6, 0.3};
  after.lights[1].position = {-2.5, 0.3, 0.2};  // low at the side: the mesh shadows itself
  kept.lightVisibility[1] = queryLightVisibility(kept, after.lights[1], options.occlusion);
  options.albedo = 0.55f;
  for (ShadingMode mode : {ShadingMode::Aniso, ShadingMode::Ao, ShadingMode::None}) {
    options.mode = mode;
    shadeFromVisibility(mesh, after, options, kept);
    const MeshShadingResult scratch = shadeMesh(mesh, mesh.positions, &after, options);
    ASSERT_EQ(kept.vertexRadiance.size(), scratch.vertexRadiance.size());
    EXPECT_LE(worstRelative(kept.vertexRadiance, scratch.vertexRadiance), 1e-5) << int(mode);
    // The moved lamp's re-query is the from-scratch query.
    EXPECT_EQ(kept.lightVisibility[1], scratch.lightVisibility[1]);
  }
  // The move matters: the kept shading under the old lamp would differ.
  MeshShadingResult stale = kept;
  stale.lightVisibility[1] = shadeMesh(mesh, mesh.positions, &before, options).lightVisibility[1];
  options.mode = ShadingMode::Aniso;
  shadeFromVisibility(mesh, after, options, stale);
  shadeFromVisibility(mesh, after, options, kept);
  EXPECT_GT(worstRelative(stale.vertexRadiance, kept.vertexRadiance), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Backends, Relight,
                         ::testing::Values(OcclusionBackend::Cpu, OcclusionBackend::Gpu),
                         [](const auto& p) {
                           return p.param == OcclusionBackend::Gpu ? "Gpu" : "Cpu";
                         });

// The preview of a moved light: at a cell's own direction the interpolation is that
// cell's visibility (a plane's receivers all share the normal, so one light direction is
// the same cell for all of them).
TEST(Relight, InterpolatedLightVisibilityIsTheCellsAtTheirCentres) {
  Mesh scene = makePlane(12, 3.0f);
  appendMesh(scene, makeIcosphere(2, 0.4f), glm::vec3(0.3f, 0.6f, 0.0f));
  MeshShadingOptions options;
  options.directions = 16;
  const MeshShadingResult r = shadeMesh(scene, scene.positions, nullptr, options);
  const std::size_t planeVertices = 13 * 13;
  double spread = 0.0;
  for (int k : {0, 5, 10, 15}) {
    sh::Light l;
    l.type = sh::LightType::Directional;
    l.direction = glm::dvec3(worldDirection(r.dirs, k, glm::vec3(0, 1, 0)));
    const std::vector<float> v = interpolatedLightVisibility(r, l);
    for (std::size_t vtx = 0; vtx < planeVertices; ++vtx) {
      const std::uint32_t d = r.disks.diskOfVertex[vtx];
      if (std::abs(r.disks.normal[d].y - 1.0f) > 1e-5f) continue;
      EXPECT_NEAR(v[d], r.occlusion.visibility[d * 16 + std::size_t(k)], 1e-4) << "cell " << k;
      spread += std::abs(v[d] - 1.0f);
    }
  }
  EXPECT_GT(spread, 0.5);  // some of the plane is in the sphere's shadow
}

TEST(Relight, AMismatchedLightCountIsAnError) {
  const Mesh mesh = makeTorus(12, 8);
  const sh::LightingModel lighting = baseLighting();
  MeshShadingOptions options;
  MeshShadingResult r = shadeMesh(mesh, mesh.positions, &lighting, options);
  sh::LightingModel fewer = lighting;
  fewer.lights.pop_back();
  EXPECT_THROW(shadeFromVisibility(mesh, fewer, options, r), Error);
}

}  // namespace
}  // namespace envlight
