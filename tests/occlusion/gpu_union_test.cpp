// The union kernel on the GPU (occlusion_union.comp.glsl) against the CPU's
// (union_occlusion.cpp), on llvmpipe in CI (never skipped): cells, AO and the per-light
// cone queries of the frame pipeline, with and without the near field's mesh pieces, and
// across the resumable traversal's dispatches.
#include <gtest/gtest.h>

#include <cmath>

#include "envlight/gl/context.h"
#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/occlusion/gpu_occlusion.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/scenes.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

constexpr float kGpuCpuTolerance = 1e-3f;  // the bound for GPU against CPU

float worstDifference(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return 1e9f;
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

void expectUnionGpuEqualsCpu(const Mesh& mesh, const std::vector<glm::vec3>& pose, int n,
                             bool nearField, CombineMode combine = CombineMode::Sides) {
  std::size_t count = 0;
  const auto weld =
      weldByPosition(mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0], &count);
  const DiskSet disks = buildDisks(pose, mesh.triangles, weld, count);
  const DiskTree tree = buildDiskTree(disks, TreeKind::Spatial);
  const DiskRegions regions = buildDiskRegions(mesh.triangles, weld, count);
  const HemisphereDirections dirs = makeHemisphereDirections(n);
  OcclusionOptions o = MeshShadingOptions{}.occlusion;
  ASSERT_EQ(o.kernel, CoverageKernel::Union);
  o.exactNearField = nearField;
  o.combine = combine;
  const OcclusionResult cpu = computeOcclusion(disks, tree, dirs, o, &regions);
  GpuOcclusion gpu;
  const OcclusionResult g = gpu.compute(disks, tree, dirs, o, &regions);
  EXPECT_LE(worstDifference(g.visibility, cpu.visibility), kGpuCpuTolerance)
      << mesh.name << " n " << n;
  EXPECT_LE(worstDifference(g.ao, cpu.ao), kGpuCpuTolerance) << mesh.name << " n " << n;
  EXPECT_EQ(g.nodesVisited, cpu.nodesVisited) << mesh.name;
}

TEST(GpuUnion, EqualsTheCpuOnThePapersScenes) {
  auto context = gl::createHeadlessContext();
  const Mesh shapes = makeShapes(), torus = makeTorus();
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  expectUnionGpuEqualsCpu(shapes, shapes.positions, 16, true);
  expectUnionGpuEqualsCpu(torus, torus.positions, 9, false, CombineMode::SumClamp);
  for (int frame : {0, 120})
    expectUnionGpuEqualsCpu(sydney, sydney.keyframes[std::size_t(frame)], 16, true);
  expectUnionGpuEqualsCpu(sydney, sydney.keyframes[40], 36, true);
  // 64 cells blend in 2 x 2 blocks (union_coverage.glsl's blockCellOccluded); 49 in 2 x 2
  // blocks with narrower ones along the grid's last row and column.
  expectUnionGpuEqualsCpu(torus, torus.positions, 64, true);
  expectUnionGpuEqualsCpu(torus, torus.positions, 49, true);
}

TEST(GpuUnion, FramePipelineCellsAndLightsEqualTheCpu) {
  // The pipeline's own disks and tree, its light queries in the same traversal, resumed
  // many times over (a small work budget): against computeOcclusion and coneVisibility.
  auto context = gl::createHeadlessContext();
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  sh::LightingModel lighting;
  lighting.residual = sh::ShRgb(1);
  sh::Light sun;
  sun.type = sh::LightType::Sphere;  // distant: a sun of 0.05 rad
  sun.direction = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
  sun.angularRadius = 0.05;
  lighting.lights.push_back(sun);
  GpuFrameOptions options;
  options.occlusion = MeshShadingOptions{}.occlusion;
  options.tree = "spatial";
  options.lighting = &lighting;
  options.occlusionWorkBudget = 300;
  GpuFramePipeline pipeline(sydney, options);
  pipeline.runFrame(0.0, glm::mat4(1.0f), 1, 1, false);
  const DiskSet disks = pipeline.readDisks();
  const DiskTree tree = pipeline.readTree();
  std::size_t count = 0;
  const auto weld = weldByPosition(sydney.keyframes[0], &count);
  const DiskRegions regions = buildDiskRegions(sydney.triangles, weld, count);
  const HemisphereDirections dirs = makeHemisphereDirections(options.directions);
  const OcclusionResult cpu = computeOcclusion(disks, tree, dirs, options.occlusion, &regions);
  EXPECT_LE(worstDifference(pipeline.readVisibility(), cpu.visibility), kGpuCpuTolerance);
  std::vector<glm::vec3> axes(disks.size());
  std::vector<float> radii(disks.size());
  for (std::size_t i = 0; i < disks.size(); ++i) {  // as shadeMesh asks
    const sh::CapView cap = sh::capAsSeenFrom(sun, glm::dvec3(disks.position[i]));
    axes[i] = glm::vec3(cap.axis);
    radii[i] = float(cap.radius);
  }
  const std::vector<float> cone =
      coneVisibility(disks, tree, axes, radii, options.occlusion, &regions);
  const auto lights = pipeline.readLightVisibility();
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_LE(worstDifference(lights[0], cone), kGpuCpuTolerance);
  // Not trivially open: the character shadows itself.
  float least = 1.0f;
  for (float v : cone) least = std::min(least, v);
  EXPECT_LT(least, 0.5f);
}

}  // namespace
}  // namespace envlight
