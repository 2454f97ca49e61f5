// The frame pipeline's GPU shading against shading.cpp (shadeReceivers, shadeMesh) in
// all three modes, on llvmpipe (never skipped).
#include <gtest/gtest.h>

#include <cmath>

#include "envlight/core/error.h"
#include "envlight/gl/context.h"
#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/occlusion/light_cone.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/polygon_light.h"
#include "tests/occlusion/frame_reference.h"
#include "tests/occlusion/gpu_lighting_models.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

using test::sky;
using test::skyWithLights;

float worstRelative(const std::vector<glm::vec3>& gpu, const std::vector<glm::vec3>& cpu,
                    float floor) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < cpu.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      worst =
          std::max(worst, std::abs(gpu[i][c] - cpu[i][c]) / std::max(std::abs(cpu[i][c]), floor));
    }
  }
  return worst;
}

float meanOf(const std::vector<glm::vec3>& v) {
  double sum = 0.0;
  for (const glm::vec3& x : v) sum += double(x.r + x.g + x.b) / 3.0;
  return float(sum / double(std::max<std::size_t>(v.size(), 1)));
}

TEST(GpuShading, EqualsShadeReceiversOnTheGpusOwnOcclusion) {
  auto context = gl::createHeadlessContext();
  const sh::LightingModel model = sky();
  const Mesh scene = test::sphereOnPlane(), twisting = test::smallTwistingTorus();
  for (ShadingMode mode : {ShadingMode::None, ShadingMode::Ao, ShadingMode::Aniso}) {
    for (const Mesh* mesh : {&scene, &twisting}) {
      GpuFrameOptions options;
      options.directions = 9;
      options.lighting = &model;
      options.mode = mode;
      options.albedo = 0.7f;
      GpuFramePipeline pipeline(*mesh, options);
      pipeline.runFrame(0.4, test::frontCamera(), 1, 1, false);
      const DiskSet disks = pipeline.readDisks();
      const HemisphereDirections dirs = makeHemisphereDirections(options.directions);
      const ShadingInput input{&model, options.albedo, mode};
      const std::vector<glm::vec3> cpu =
          shadeReceivers(input, disks.position, disks.normal, dirs, pipeline.readVisibility(),
                         pipeline.readAo(), {});
      const std::vector<glm::vec3> gpu = pipeline.readDiskRadiance();
      // Float on the GPU, double on the CPU: rounding, far below the 1e-3 bound.
      EXPECT_LE(worstRelative(gpu, cpu, 1e-3f * meanOf(cpu)), 1e-4f)
          << mesh->name << " mode " << int(mode);
      const std::vector<glm::vec3> perVertex = pipeline.readVertexRadiance();
      for (std::size_t v = 0; v < perVertex.size(); ++v)
        ASSERT_EQ(perVertex[v], gpu[disks.diskOfVertex[v]]);
    }
  }
}

TEST(GpuShading, EqualsShadeMeshEndToEnd) {
  auto context = gl::createHeadlessContext();
  const sh::LightingModel model = sky();
  const Mesh torus = makeTorus(24, 12), scene = test::sphereOnPlane(),
             twisting = test::smallTwistingTorus();
  for (ShadingMode mode : {ShadingMode::None, ShadingMode::Ao, ShadingMode::Aniso}) {
    for (const Mesh* mesh : {&torus, &scene, &twisting}) {
      GpuFrameOptions options;
      options.directions = 9;
      options.lighting = &model;
      options.mode = mode;
      GpuFramePipeline pipeline(*mesh, options);
      // Keyframe 2 exactly (30 fps): shadeMesh poses by keyframe and builds its own tree,
      // which for these UV / static meshes has the pipeline's topology.
      pipeline.runFrame(2.0 / 30.0, test::frontCamera(), 1, 1, false);
      MeshShadingOptions cpuOptions;
      cpuOptions.mode = mode;
      cpuOptions.directions = 9;
      const std::vector<glm::vec3>& pose = mesh->animated() ? mesh->keyframes[2] : mesh->positions;
      const MeshShadingResult cpu = shadeMesh(*mesh, pose, &model, cpuOptions);
      const std::vector<glm::vec3> gpu = pipeline.readVertexRadiance();
      ASSERT_EQ(gpu.size(), cpu.vertexRadiance.size());
      EXPECT_LE(worstRelative(gpu, cpu.vertexRadiance, 0.05f * meanOf(cpu.vertexRadiance)), 1e-3f)
          << mesh->name << " mode " << int(mode);
    }
  }
}

TEST(GpuShading, LightsConeQueriesAndShadingEqualTheCpu) {
  auto context = gl::createHeadlessContext();
  const sh::LightingModel model = skyWithLights();
  const Mesh scene = test::sphereOnPlane(), twisting = test::smallTwistingTorus();
  for (const Mesh* mesh : {&scene, &twisting}) {
    GpuFrameOptions options;
    options.directions = 9;
    options.lighting = &model;
    GpuFramePipeline pipeline(*mesh, options);
    const double t = 2.0 / 30.0;  // keyframe 2 of the torus
    pipeline.runFrame(t, test::frontCamera(), 1, 1, false);
    // The cone queries against occlusion.cpp's coneVisibility on the CPU frame.
    const test::CpuFrame cpu = test::cpuFrame(*mesh, t);
    const DiskRegions regions =
        buildDiskRegions(mesh->triangles, cpu.disks.diskOfVertex, cpu.disks.size());
    const std::vector<std::vector<float>> lightVis = pipeline.readLightVisibility();
    ASSERT_EQ(lightVis.size(), model.lights.size());
    float lowest = 1.0f;
    for (std::size_t l = 0; l < model.lights.size(); ++l) {
      std::vector<glm::vec3> axes(cpu.disks.size());
      std::vector<float> radii(cpu.disks.size());
      for (std::size_t i = 0; i < axes.size(); ++i) {
        const LightCone cone =
            lightConeAsSeenFrom(model.lights[l], glm::dvec3(cpu.disks.position[i]));
        axes[i] = glm::vec3(cone.axis);
        radii[i] = float(cone.radius);
      }
      const std::vector<float> ref =
          coneVisibility(cpu.disks, cpu.tree, axes, radii, options.occlusion, &regions);
      for (std::size_t r = 0; r < ref.size(); ++r) {
        ASSERT_NEAR(lightVis[l][r], ref[r], 1e-3f) << mesh->name << " light " << l << " disk " << r;
        lowest = std::min(lowest, ref[r]);
      }
    }
    EXPECT_LT(lowest, 0.5f) << mesh->name;  // some receiver is shadowed from some light
    // Shading with the lights on the GPU's own inputs, then end to end against shadeMesh.
    const DiskSet disks = pipeline.readDisks();
    const ShadingInput input{&model, options.albedo, ShadingMode::Aniso};
    const std::vector<glm::vec3> own =
        shadeReceivers(input, disks.position, disks.normal, makeHemisphereDirections(9),
                       pipeline.readVisibility(), pipeline.readAo(), lightVis);
    const std::vector<glm::vec3> gpu = pipeline.readDiskRadiance();
    EXPECT_LE(worstRelative(gpu, own, 1e-3f * meanOf(own)), 1e-4f) << mesh->name;
    MeshShadingOptions cpuOptions;
    cpuOptions.directions = 9;
    const MeshShadingResult whole = shadeMesh(
        *mesh, mesh->animated() ? mesh->keyframes[2] : mesh->positions, &model, cpuOptions);
    EXPECT_LE(worstRelative(pipeline.readVertexRadiance(), whole.vertexRadiance,
                            0.05f * meanOf(whole.vertexRadiance)),
              1e-3f)
        << mesh->name;
  }
}

// The pipeline refuses `model`'s lights with Error(Usage), saying `what`.
void expectRefused(const sh::LightingModel& model, const std::string& what) {
  GpuFrameOptions options;
  options.lighting = &model;
  try {
    GpuFramePipeline pipeline(makeTorus(8, 6), options);
    FAIL() << "expected Error(Usage)";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(GpuShading, HemisphereLightsAreRefusedAsOnTheCpu) {
  auto context = gl::createHeadlessContext();
  sh::LightingModel model = sky();
  model.lights.emplace_back();
  model.lights.back().type = sh::LightType::Hemisphere;
  expectRefused(model, "");
}

// A rect that fills the sky, one unit above the torus: its corners are nearly opposite as
// each receiver sees them, where the cone's axis (the solid-angle centroid, light_cone.h)
// must not swing with rounding. The GPU's float cone query and shading against the CPU.
TEST(GpuShading, AHugeRectsConeAndShadingEqualTheCpu) {
  auto context = gl::createHeadlessContext();
  sh::LightingModel model;
  model.residual = sh::ShRgb(0);
  sh::Light rect;
  rect.positioned = true;
  rect.intensity = 2.0;
  sh::setRectCorners(rect, {0.0, 1.0, 0.0}, {1000.0, 0.0, 0.0}, {0.0, 0.0, 1000.0});
  model.lights = {rect};
  const Mesh torus = makeTorus(24, 12);
  GpuFrameOptions options;
  options.lighting = &model;
  GpuFramePipeline pipeline(torus, options);
  pipeline.runFrame(0.0, test::frontCamera(), 1, 1, false);
  const test::CpuFrame cpu = test::cpuFrame(torus, 0.0);
  const DiskRegions regions =
      buildDiskRegions(torus.triangles, cpu.disks.diskOfVertex, cpu.disks.size());
  std::vector<glm::vec3> axes(cpu.disks.size());
  std::vector<float> radii(cpu.disks.size());
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const LightCone cone = lightConeAsSeenFrom(rect, glm::dvec3(cpu.disks.position[i]));
    axes[i] = glm::vec3(cone.axis);
    radii[i] = float(cone.radius);
  }
  const std::vector<float> ref =
      coneVisibility(cpu.disks, cpu.tree, axes, radii, options.occlusion, &regions);
  const std::vector<float> gpu = pipeline.readLightVisibility()[0];
  float lowest = 1.0f;
  for (std::size_t r = 0; r < ref.size(); ++r) {
    ASSERT_NEAR(gpu[r], ref[r], 1e-3f) << "disk " << r;
    lowest = std::min(lowest, ref[r]);
  }
  EXPECT_LT(lowest, 0.9f);  // the torus shadows itself from it
  MeshShadingOptions cpuOptions;
  const MeshShadingResult whole = shadeMesh(torus, torus.positions, &model, cpuOptions);
  EXPECT_LE(worstRelative(pipeline.readVertexRadiance(), whole.vertexRadiance,
                          0.05f * meanOf(whole.vertexRadiance)),
            1e-3f);
}

TEST(GpuShading, PolygonsOfMoreCornersThanTheGpuPacksAreRefused) {
  auto context = gl::createHeadlessContext();
  sh::LightingModel model = sky();
  sh::Light polygon;  // nine directions around the zenith: lights.json allows up to 64
  polygon.type = sh::LightType::Polygon;
  for (int i = 0; i < kGpuPolygonCorners + 1; ++i) {
    const double a = 2.0 * 3.14159265358979 * i / (kGpuPolygonCorners + 1);
    polygon.vertices.push_back({0.2 * std::cos(a), 1.0, -0.2 * std::sin(a)});
  }
  model.lights = {polygon};
  expectRefused(model, "a polygon light of 9 corners");
  model.lights.back().vertices.pop_back();  // eight corners: shaded
  GpuFrameOptions options;
  options.lighting = &model;
  GpuFramePipeline pipeline(makeTorus(8, 6), options);
  pipeline.runFrame(0.0, test::frontCamera(), 1, 1, false);
  float brightest = 0.0f;
  for (const glm::vec3& c : pipeline.readVertexRadiance()) brightest = std::max(brightest, c.g);
  EXPECT_GT(brightest, 0.0f);
}

}  // namespace
}  // namespace envlight
