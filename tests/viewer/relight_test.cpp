// The viewer's relighting: geometry in the background (visibility_worker.h) and the
// shading from kept visibility (relighter.h), against shadeMesh from scratch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "envlight/occlusion/scenes.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/rotation.h"
#include "relighter.h"
#include "visibility_worker.h"

namespace envlight::view {
namespace {

sh::LightingModel lighting() {
  sh::LightingModel model;
  model.residual = sh::ShRgb(2);
  model.residual.coeffs[0] = {1.5, 1.4, 1.2};
  model.residual.coeffs[sh::index(1, 0)] = {0.8, 0.8, 1.0};
  model.residual.coeffs[sh::index(1, 1)] = {-0.3, -0.1, 0.0};
  model.residual.coeffs[sh::index(2, -1)] = {0.2, 0.1, 0.1};
  sh::Light sun;
  sun.type = sh::LightType::Sphere;
  sun.direction = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
  sun.angularRadius = 0.05;
  sun.intensity = 4.0;
  model.lights = {sun};
  return model;
}

double worstRelative(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      worst = std::max(
          worst, std::abs(double(a[i][c]) - b[i][c]) / std::max(std::abs(double(b[i][c])), 1e-4));
    }
  }
  return worst;
}

VisibilityRequest requestFor(std::uint64_t key, std::shared_ptr<const Mesh> mesh, float lod,
                             int directions) {
  VisibilityRequest r;
  r.key = key;
  r.mesh = mesh;
  r.pose = mesh->positions;
  r.options.occlusion.lod = lod;
  r.options.directions = directions;
  r.lights = lighting().lights;
  r.coarseLod = coarseLodFor(lod);
  return r;
}

TEST(VisibilityWorker, AStageIsCoarseFirstThenTheCutAskedFor) {
  EXPECT_EQ(coarseLodFor(0.25f), 0.75f);
  EXPECT_EQ(coarseLodFor(0.5f), 1.0f);
  EXPECT_EQ(coarseLodFor(0.8f), 0.0f);  // already coarse: one stage
  auto torus = std::make_shared<const Mesh>(makeTorus(24, 16));
  VisibilityWorker worker;
  worker.request(requestFor(7, torus, 0.25f, 16));
  worker.wait();
  EXPECT_EQ(worker.occlusionRuns(), 2u);  // coarse, then final
  EXPECT_EQ(worker.lightQueries(), 2u);
  const auto kept = worker.latest();
  ASSERT_TRUE(kept);
  EXPECT_TRUE(kept->final);
  EXPECT_EQ(kept->options.occlusion.lod, 0.25f);
  // The same key again is no new job.
  worker.request(requestFor(7, torus, 0.25f, 16));
  worker.wait();
  EXPECT_EQ(worker.occlusionRuns(), 2u);
}

// Requests in quick succession (a mesh swap, then option drags): the stale ones are
// superseded, and what is left equals a from-scratch shade of the last request.
TEST(VisibilityWorker, ASupersededJobNeverLeavesAWrongPicture) {
  auto shapes = std::make_shared<const Mesh>(makeShapes());
  auto torus = std::make_shared<const Mesh>(makeTorus());
  VisibilityWorker worker;
  worker.request(requestFor(1, shapes, 0.1f, 16));
  worker.request(requestFor(2, torus, 0.25f, 16));
  worker.request(requestFor(3, shapes, 0.25f, 25));
  worker.request(requestFor(4, shapes, 0.4f, 9));
  worker.wait();
  // Four requests of two stages each; the superseded ones stopped early.
  EXPECT_LT(worker.occlusionRuns(), 8u);
  const auto kept = worker.latest();
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->key, 4u);
  EXPECT_TRUE(kept->final);
  EXPECT_EQ(kept->mesh, shapes);

  Relighter relighter;
  relighter.take(kept);
  const sh::LightingModel lit = lighting();
  const std::vector<glm::vec3> shown = relighter.shade(lit, ShadingMode::Aniso, 0.8f);
  MeshShadingOptions options;
  options.occlusion.lod = 0.4f;
  options.directions = 9;
  const MeshShadingResult scratch = shadeMesh(*shapes, shapes->positions, &lit, options);
  ASSERT_EQ(shown.size(), scratch.vertexRadiance.size());
  EXPECT_LE(worstRelative(shown, scratch.vertexRadiance), 1e-5);
}

TEST(Relighter, ColourChangesKeepTheLightsVisibilityAndMovesQueryItAlone) {
  auto shapes = std::make_shared<const Mesh>(makeTorus(32, 24));
  VisibilityWorker worker;
  worker.request(requestFor(1, shapes, 0.25f, 16));
  worker.wait();
  Relighter relighter;
  relighter.take(worker.latest());
  const std::uint64_t runs = worker.occlusionRuns();

  sh::LightingModel lit = lighting();
  lit.residual = sh::rotateAboutY(lit.residual, 0.7);
  lit.lights[0].color = {1.0, 0.5, 0.2};
  sh::Light lamp;
  lamp.type = sh::LightType::Point;
  lamp.positioned = true;
  lamp.position = {0.5, 2.0, 1.0};
  lit.lights.push_back(lamp);  // a new light: one query
  RelightStats stats;
  relighter.shade(lit, ShadingMode::Aniso, 0.8f, &stats);
  EXPECT_EQ(stats.lightsMoved, 1u);  // interpolated now, its exact query in the background
  EXPECT_FALSE(relighter.exact());
  relighter.waitExact();
  EXPECT_TRUE(relighter.exact());
  EXPECT_EQ(relighter.lightQueries(), 1u);
  lit.lights[1].position = {-1.0, 1.5, 0.0};  // moved: that light alone
  lit.lights[1].intensity = 3.0;
  relighter.shade(lit, ShadingMode::Ao, 0.6f, &stats);
  EXPECT_EQ(stats.lightsMoved, 1u);
  relighter.waitExact();
  EXPECT_EQ(relighter.lightQueries(), 2u);
  const std::vector<glm::vec3> shown = relighter.shade(lit, ShadingMode::Ao, 0.6f, &stats);
  EXPECT_EQ(stats.lightsMoved, 0u);
  lit.lights[0].intensity = 9.0;  // intensity only: no query
  relighter.shade(lit, ShadingMode::Aniso, 0.6f, &stats);
  EXPECT_EQ(stats.lightsMoved, 0u);
  EXPECT_EQ(relighter.lightQueries(), 2u);
  EXPECT_EQ(worker.occlusionRuns(), runs);

  MeshShadingOptions options;
  options.mode = ShadingMode::Ao;
  options.albedo = 0.6f;
  lit.lights[0].intensity = lighting().lights[0].intensity;
  const MeshShadingResult scratch = shadeMesh(*shapes, shapes->positions, &lit, options);
  EXPECT_LE(worstRelative(shown, scratch.vertexRadiance), 1e-5);
}

TEST(Relighter, UnshadowedEqualsModeNone) {
  const Mesh torus = makeTorus(20, 12);
  const sh::LightingModel lit = lighting();
  MeshShadingOptions options;
  options.mode = ShadingMode::None;
  options.albedo = 0.7f;
  const MeshShadingResult scratch = shadeMesh(torus, torus.positions, &lit, options);
  EXPECT_LE(
      worstRelative(shadeUnshadowed(torus, torus.positions, lit, 0.7f), scratch.vertexRadiance),
      1e-5);
}

}  // namespace
}  // namespace envlight::view
