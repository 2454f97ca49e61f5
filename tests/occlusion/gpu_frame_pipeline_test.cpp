// The per-frame GPU pipeline (disks, refit, occlusion on resident buffers, culling)
// against the CPU reference, on llvmpipe (never skipped).
#include "envlight/occlusion/gpu_frame_pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "envlight/gl/context.h"
#include "envlight/occlusion/frame_topology.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/lights.h"
#include "tests/occlusion/frame_reference.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

constexpr float kDiskTolerance = 1e-5f;       // relative: float on the GPU, double sums on the CPU
constexpr float kOcclusionTolerance = 1e-3f;  // the GPU occlusion pass's bound (gpu_occlusion_test)

float relative(float a, float b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-30f});
}

// Keyframed poses are bit-identical (`precise` blends); skinned ones are matrix products,
// equal to float rounding: `positionTolerance` is absolute.
void expectDisksEqual(const DiskSet& gpu, const DiskSet& cpu, const std::string& what,
                      float positionTolerance = 0.0f) {
  ASSERT_EQ(gpu.size(), cpu.size()) << what;
  float worstArea = 0.0f, worstNormal = 0.0f;
  for (std::size_t d = 0; d < cpu.size(); ++d) {
    if (positionTolerance == 0.0f) {
      ASSERT_EQ(gpu.position[d], cpu.position[d]) << what << " disk " << d;  // copied, not computed
    } else {
      ASSERT_LE(glm::length(gpu.position[d] - cpu.position[d]), positionTolerance)
          << what << " disk " << d;
    }
    worstArea = std::max(worstArea, relative(gpu.area[d], cpu.area[d]));
    worstNormal = std::max(worstNormal, glm::length(gpu.normal[d] - cpu.normal[d]));
  }
  EXPECT_LE(worstArea, kDiskTolerance) << what;
  EXPECT_LE(worstNormal, kDiskTolerance) << what;
}

// Node fields to `tolerance` relative to the mesh's scale (positions, radii), its largest
// area (areas) or absolutely (unit normals, coherence).
void expectTreesEqual(const DiskTree& gpu, const DiskTree& cpu, float tolerance,
                      const std::string& what) {
  ASSERT_EQ(gpu.nodeCount(), cpu.nodeCount()) << what;
  const float scale = cpu.radius[0], area = cpu.area[0];
  for (std::size_t i = 0; i < cpu.nodeCount(); ++i) {
    ASSERT_EQ(gpu.skip[i], cpu.skip[i]);
    ASSERT_EQ(gpu.disk[i], cpu.disk[i]);
    ASSERT_LE(glm::length(gpu.position[i] - cpu.position[i]), tolerance * scale)
        << what << " node " << i;
    ASSERT_LE(std::abs(gpu.radius[i] - cpu.radius[i]), tolerance * scale) << what << " node " << i;
    ASSERT_LE(std::abs(gpu.area[i] - cpu.area[i]), tolerance * std::max(area, 1e-30f))
        << what << " node " << i;
    ASSERT_LE(std::abs(gpu.coherence[i] - cpu.coherence[i]), tolerance) << what << " node " << i;
    // A node whose normals nearly cancel has an ill-conditioned mean normal.
    if (cpu.coherence[i] > 1e-2f) {
      ASSERT_LE(glm::length(gpu.normal[i] - cpu.normal[i]), tolerance / cpu.coherence[i])
          << what << " node " << i;
    }
  }
}

TEST(FrameTopology, AdjacencyListsEachDisksTrianglesInOrder) {
  const Mesh torus = makeTorus(6, 5);
  std::size_t count = 0;
  const auto weld = weldByPosition(torus.positions, &count);
  const DiskAdjacency adj = buildDiskAdjacency(torus.triangles, weld, count);
  ASSERT_EQ(adj.offset.size(), count + 1);
  EXPECT_EQ(adj.triangle.size(), 3 * torus.triangleCount());  // closed, no welded corners
  for (std::size_t d = 0; d < count; ++d) {
    EXPECT_EQ(adj.offset[d + 1] - adj.offset[d], 6u);  // a regular torus grid
    EXPECT_TRUE(std::is_sorted(adj.triangle.begin() + adj.offset[d],
                               adj.triangle.begin() + adj.offset[d + 1]));
  }
}

TEST(FrameTopology, LevelsPutChildrenOneLevelBelowTheirParent) {
  const Mesh shapes = makeShapes();
  const DiskSet disks = buildDisks(shapes.positions, shapes.triangles);
  const DiskTree tree = buildDiskTree(disks, TreeKind::Spatial);
  const TreeLevels levels = treeLevels(tree);
  std::vector<std::size_t> level(tree.nodeCount());
  for (std::size_t l = 0; l < levels.levels(); ++l)
    for (std::uint32_t j = levels.offset[l]; j < levels.offset[l + 1]; ++j)
      level[levels.node[j]] = l;
  EXPECT_EQ(levels.node.size(), tree.nodeCount());
  EXPECT_EQ(levels.levels(), std::size_t(tree.depth + 1));
  for (std::size_t i = 0; i < tree.nodeCount(); ++i) {
    if (tree.isLeaf(i)) continue;
    EXPECT_EQ(level[i + 1], level[i] + 1);
    EXPECT_EQ(level[tree.secondChild[i]], level[i] + 1);
  }
}

// Disks, refit and occlusion of one frame against the CPU.
void expectFrameEqualsCpu(GpuFramePipeline& pipeline, const Mesh& mesh, double t,
                          const GpuFrameOptions& options, bool checkOcclusion) {
  const std::string what = mesh.name + " t=" + std::to_string(t);
  pipeline.runFrame(t, test::frontCamera(), 1, 1, false);
  const test::CpuFrame cpu = test::cpuFrame(mesh, t, options.tree);
  const DiskSet gpuDisks = pipeline.readDisks();
  const float positionTolerance =
      mesh.skin ? kDiskTolerance * computeBounds(cpu.positions).radius() : 0.0f;
  expectDisksEqual(gpuDisks, cpu.disks, what, positionTolerance);
  const DiskTree gpuTree = pipeline.readTree();
  // The refit pass is disk_tree.cpp's refit: on the GPU's own disks to float rounding,
  // and on the CPU's disks to what the disks differ by.
  DiskTree own = gpuTree;
  refit(own, gpuDisks);
  expectTreesEqual(gpuTree, own, 1e-5f, what + " (refit of the GPU disks)");
  expectTreesEqual(gpuTree, cpu.tree, 1e-4f, what + " (CPU disks)");
  if (!checkOcclusion) return;
  const HemisphereDirections dirs = makeHemisphereDirections(options.directions);
  // The exact near field's pieces (ignored unless options.occlusion.exactNearField).
  const DiskRegions regions =
      buildDiskRegions(mesh.triangles, cpu.disks.diskOfVertex, cpu.disks.size());
  const OcclusionResult ref =
      computeOcclusion(cpu.disks, cpu.tree, dirs, options.occlusion, &regions);
  const std::vector<float> vis = pipeline.readVisibility(), ao = pipeline.readAo();
  ASSERT_EQ(vis.size(), ref.visibility.size());
  float worst = 0.0f;
  std::size_t at = 0;
  for (std::size_t i = 0; i < vis.size(); ++i) {
    if (const float d = std::abs(vis[i] - ref.visibility[i]); d > worst) worst = d, at = i;
  }
  EXPECT_LE(worst, kOcclusionTolerance) << what << " receiver " << at / std::size_t(dirs.count);
  for (std::size_t r = 0; r < ao.size(); ++r)
    ASSERT_NEAR(ao[r], ref.ao[r], kOcclusionTolerance) << what << " " << r;
  // Occluders evaluated: the same traversal, up to LOD decisions on float ties.
  EXPECT_NEAR(double(pipeline.nodesVisited()), double(ref.nodesVisited),
              1e-3 * double(ref.nodesVisited))
      << what;
}

TEST(GpuFramePipeline, DisksRefitAndOcclusionEqualTheCpuOnTheAnimatedMeshes) {
  auto context = gl::createHeadlessContext();
  const Mesh twisting = makeTwistingTorus();
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  const Mesh tube = makeBendingTube();  // skinned: the deform pass is linear blend skinning
  for (const Mesh* mesh : {&twisting, &sydney, &tube}) {
    GpuFrameOptions options;
    options.directions = 9;  // fewer cells than the default 16: llvmpipe is slow
    GpuFramePipeline pipeline(*mesh, options);
    // Frames apart, between keyframes.
    for (double t : {0.0, 0.55, 2.71}) expectFrameEqualsCpu(pipeline, *mesh, t, options, true);
    // The disks and tree at more frames, without occlusion.
    options.geometryOnly = true;
    GpuFramePipeline geometry(*mesh, options);
    for (double t : {0.1, 1.3, 4.05}) expectFrameEqualsCpu(geometry, *mesh, t, options, false);
  }
}

TEST(GpuFramePipeline, OcclusionEqualsTheCpuOnTheStaticScenes) {
  auto context = gl::createHeadlessContext();
  const Mesh torus = makeTorus(), shapes = makeShapes();
  const Mesh bunny = loadMesh(test::sourcePath("meshes/bunny.obj"));
  for (const Mesh* mesh : {&torus, &shapes, &bunny}) {
    GpuFrameOptions options;
    options.directions = 4;
    options.tree = mesh == &torus ? "uv" : "spatial";
    options.occlusion.combine = mesh == &shapes  ? CombineMode::SumClamp
                                : mesh == &bunny ? CombineMode::Sides
                                                 : CombineMode::Multiplicative;
    options.occlusion.kernel = test::kernelFor(options.occlusion.combine);
    GpuFramePipeline pipeline(*mesh, options);
    expectFrameEqualsCpu(pipeline, *mesh, 0.0, options,
                         true);  // a static pose is the same at every time
  }
}

// A receiver whose traversal takes more loop iterations than llvmpipe allows one
// invocation (65535) finishes in further dispatches: shapes with its uv tree (its charts
// overlap, ~1800 occluders per receiver) at 16 directions, every value equal to the CPU.
TEST(GpuFramePipeline, TraversalsPastTheDriversLoopLimitResumeAndFinish) {
  auto context = gl::createHeadlessContext();
  const Mesh shapes = makeShapes();
  GpuFrameOptions options;  // the defaults, 16 directions, but the uv tree (auto takes spatial)
  options.tree = "uv";
  GpuFramePipeline pipeline(shapes, options);
  EXPECT_EQ(pipeline.treeKind(), TreeKind::Uv);
  expectFrameEqualsCpu(pipeline, shapes, 0.0, options, true);
}

// Resuming is exact: a budget of a few dozen iterations (every receiver stops and goes
// on hundreds of times) gives bit for bit what one dispatch gives, lights included.
TEST(GpuFramePipeline, ResumingTheTraversalChangesNothing) {
  auto context = gl::createHeadlessContext();
  const Mesh scene = test::sphereOnPlane();
  sh::LightingModel lighting;
  lighting.residual = sh::ShRgb(2);
  lighting.residual.coeffs[0] = {1.0, 1.0, 1.0};
  sh::Light sun;
  sun.direction = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
  sun.intensity = 3.0;
  lighting.lights = {sun};
  // With the exact near field a piece of mesh (five or six triangles, seven iterations each)
  // does not fit in 40: receivers stop inside pieces and go on with their partial sums.
  for (auto [combine, nearField] :
       {std::pair{CombineMode::Multiplicative, false}, std::pair{CombineMode::Bunnell, false},
        std::pair{CombineMode::Multiplicative, true}, std::pair{CombineMode::Sides, true}}) {
    const std::string what = combineModeName(combine) + (nearField ? " near field" : "");
    GpuFrameOptions options;
    options.directions = 9;
    options.lighting = &lighting;
    options.occlusion.combine = combine;
    options.occlusion.kernel = test::kernelFor(combine);
    options.occlusion.exactNearField = nearField;
    GpuFramePipeline whole(scene, options);
    options.occlusionWorkBudget = 40;
    GpuFramePipeline resumed(scene, options);
    whole.runFrame(0.0, test::frontCamera(), 1, 1, false);
    resumed.runFrame(0.0, test::frontCamera(), 1, 1, false);
    EXPECT_EQ(resumed.readVisibility(), whole.readVisibility()) << what;
    EXPECT_EQ(resumed.readAo(), whole.readAo()) << what;
    EXPECT_EQ(resumed.readLightVisibility(), whole.readLightVisibility()) << what;
    EXPECT_EQ(resumed.readVertexRadiance(), whole.readVertexRadiance()) << what;
    EXPECT_EQ(resumed.nodesVisited(), whole.nodesVisited()) << what;
  }
}

// The exact near field through the whole frame (disks, refit, occlusion with the light
// queries in the same traversal): the pieces' corners are the disks pass's output for
// the pose. shapes, and the character between keyframes; cells and a sun's cone query
// against computeOcclusion and coneVisibility on the CPU frame, 4 cells.
TEST(GpuFramePipeline, ExactNearFieldWithLightsEqualsTheCpu) {
  auto context = gl::createHeadlessContext();
  sh::LightingModel lighting;
  lighting.residual = sh::ShRgb(0);
  lighting.residual.coeffs[0] = {1.0, 1.0, 1.0};
  sh::Light sun;
  sun.type = sh::LightType::Sphere;
  sun.direction = glm::normalize(glm::dvec3(0.4, 0.5, 0.3));
  sun.angularRadius = 0.27 * std::numbers::pi / 180.0;
  sun.intensity = 20.0;
  lighting.lights = {sun};
  const Mesh shapes = makeShapes();
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  for (auto [mesh, combine] :
       {std::pair{&shapes, CombineMode::Multiplicative}, std::pair{&shapes, CombineMode::Sides},
        std::pair{&sydney, CombineMode::Sides}}) {
    const double t = mesh == &sydney ? 0.55 : 0.0;
    GpuFrameOptions options;
    options.directions = 4;
    options.tree = "spatial";
    options.lighting = &lighting;
    options.occlusion.exactNearField = true;
    options.occlusion.combine = combine;
    options.occlusion.kernel = test::kernelFor(combine);
    GpuFramePipeline pipeline(*mesh, options);
    expectFrameEqualsCpu(pipeline, *mesh, t, options, true);
    const test::CpuFrame cpu = test::cpuFrame(*mesh, t, options.tree);
    const DiskRegions regions =
        buildDiskRegions(mesh->triangles, cpu.disks.diskOfVertex, cpu.disks.size());
    std::vector<glm::vec3> axes(cpu.disks.size(), glm::vec3(glm::normalize(sun.direction)));
    const float radius = float(sun.angularRadius);
    const std::vector<float> ref =
        coneVisibility(cpu.disks, cpu.tree, axes, radius, options.occlusion, &regions);
    OcclusionOptions off = options.occlusion;
    off.exactNearField = false;
    const std::vector<float> disksOnly = coneVisibility(cpu.disks, cpu.tree, axes, radius, off);
    const std::vector<std::vector<float>> gpu = pipeline.readLightVisibility();
    ASSERT_EQ(gpu.size(), 1u);
    ASSERT_EQ(gpu[0].size(), ref.size());
    float worst = 0.0f, changed = 0.0f;
    std::size_t shadowed = 0;
    for (std::size_t r = 0; r < ref.size(); ++r) {
      worst = std::max(worst, std::abs(gpu[0][r] - ref[r]));
      changed = std::max(changed, std::abs(ref[r] - disksOnly[r]));
      shadowed += ref[r] < 0.5f;
    }
    EXPECT_LE(worst, kOcclusionTolerance) << mesh->name;
    EXPECT_GT(shadowed, ref.size() / 50)
        << mesh->name;                       // the sun is behind something for some receivers
    EXPECT_GT(changed, 0.1f) << mesh->name;  // where the near field decides the shadow
  }
}

// The cheap kernels and Bunnell's two passes (two dispatches and the node-AO levels)
// through the whole frame: torus, bunny and the character at a posed frame, 4 cells.
TEST(GpuFramePipeline, CheapKernelsAndBunnellEqualTheCpu) {
  auto context = gl::createHeadlessContext();
  const Mesh torus = makeTorus();
  const Mesh bunny = loadMesh(test::sourcePath("meshes/bunny.obj"));
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  for (const Mesh* mesh : {&torus, &bunny, &sydney}) {
    for (auto [kernel, combine] : {std::pair{CoverageKernel::Adaptive, CombineMode::Multiplicative},
                                   std::pair{CoverageKernel::Cap, CombineMode::Bunnell},
                                   std::pair{CoverageKernel::Adaptive, CombineMode::Bunnell}}) {
      GpuFrameOptions options;
      options.directions = 4;
      options.occlusion.kernel = kernel;
      options.occlusion.combine = combine;
      GpuFramePipeline pipeline(*mesh, options);
      expectFrameEqualsCpu(pipeline, *mesh, mesh == &sydney ? 0.55 : 0.0, options, true);
    }
  }
}

TEST(GpuFramePipeline, StaticMeshesArePosedOnce) {
  auto context = gl::createHeadlessContext();
  GpuFrameOptions options;
  options.directions = 4;
  options.profile = true;
  GpuFramePipeline pipeline(makeTorus(12, 8), options);
  for (int frame = 0; frame < 3; ++frame) {
    pipeline.runFrame(frame / 30.0, test::frontCamera(), 1, 1, false);
    const GpuPassTimes& wall = pipeline.timings().wall;
    EXPECT_EQ(wall.deform, 0.0);  // static: nothing to interpolate
    if (frame == 0) {
      EXPECT_GT(wall.disks, 0.0);
      EXPECT_GT(wall.refit, 0.0);
    } else {
      EXPECT_EQ(wall.disks + wall.refit, 0.0);
    }
    EXPECT_GT(wall.occlusion, 0.0);
    EXPECT_GE(pipeline.timings().frameMs, wall.occlusion);
  }
}

// The torus seen from +Z, its left half (x < 0) behind a wall at z = 2.
Mesh torusBehindAWall() {
  Mesh scene = makeTorus(32, 16);
  scene.name = "torus behind a wall";
  Mesh wall = makePlane(8, 1.2f);
  for (glm::vec3& p : wall.positions) p = glm::vec3(p.x, -p.z, p.y);  // face +Z
  for (glm::vec3& n : wall.normals) n = glm::vec3(n.x, -n.z, n.y);
  appendMesh(scene, wall, glm::vec3(-0.6f, 0.0f, 2.0f));  // x in [-1.2, 0], all on screen
  return scene;
}

TEST(GpuFramePipeline, CullingKeepsTheVisibleDisksAndTheirValues) {
  auto context = gl::createHeadlessContext();
  const Mesh scene = torusBehindAWall();
  const std::size_t torusVertices = 32 * 16;
  sh::LightingModel sky;
  sky.residual = sh::ShRgb(1);
  sky.residual.coeffs[0] = {1.0, 1.0, 1.0};
  sky.residual.coeffs[2] = {0.5, 0.5, 0.5};
  GpuFrameOptions options;
  options.directions = 4;
  options.lighting = &sky;  // the shading pass runs on the list too
  GpuFramePipeline culled(scene, options);
  const glm::mat4 camera = test::frontCamera();
  glViewport(1, 2, 3, 4);
  culled.runFrame(0.0, camera, 128, 128, true);
  GLint viewport[4] = {};
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[0] + viewport[1] * 10 + viewport[2] * 100 + viewport[3] * 1000,
            4321);  // the caller's, restored
  const std::vector<std::uint32_t> list = culled.readVisibleDisks();
  ASSERT_EQ(list.size(), culled.receiverCount());
  EXPECT_GT(list.size(), 0u);
  EXPECT_LT(list.size(), culled.diskCount());
  const DiskSet disks = culled.readDisks();
  std::vector<char> listed(disks.size(), 0);
  for (std::uint32_t d : list) listed[d] = 1;
  std::size_t hiddenTorus = 0;
  for (std::size_t d = 0; d < disks.size(); ++d) {
    const glm::vec3 p = disks.position[d], n = disks.normal[d];
    const bool torus = d < torusVertices;  // appendMesh keeps the torus first; it welds nothing
    // Behind the wall (with a margin for the 3 x 3 test): never listed.
    if (torus && p.x < -0.1f) {
      EXPECT_FALSE(listed[d]) << "disk " << d << " at " << p.x << " " << p.y << " " << p.z;
    }
    // Facing the camera in the open, on the torus's near side: always listed.
    if (torus && p.x > 0.1f && p.z > 0.0f && n.z > 0.5f) {
      EXPECT_TRUE(listed[d]) << "disk " << d;
    }
    if (!torus) {
      EXPECT_TRUE(listed[d]) << "wall disk " << d;  // nothing hides the wall
    }
    hiddenTorus += torus && !listed[d];
  }
  EXPECT_GT(hiddenTorus, torusVertices / 2);  // the far side and the hidden half
  const std::vector<float> visCulled = culled.readVisibility(), aoCulled = culled.readAo();
  const std::vector<glm::vec3> radianceCulled = culled.readDiskRadiance();

  // Culling off: the same values on the listed disks, bit for bit (same pass, same data);
  // the culled run left every other receiver untouched.
  GpuFramePipeline all(scene, options);
  all.runFrame(0.0, camera, 128, 128, false);
  EXPECT_EQ(all.receiverCount(), all.diskCount());
  const std::vector<float> vis = all.readVisibility(), ao = all.readAo();
  const std::vector<glm::vec3> radiance = all.readDiskRadiance();
  const std::size_t n = 4;
  for (std::size_t d = 0; d < disks.size(); ++d) {
    if (listed[d]) {
      ASSERT_EQ(aoCulled[d], ao[d]) << d;
      ASSERT_EQ(radianceCulled[d], radiance[d]) << d;
      ASSERT_GT(radiance[d].g, 0.0f) << d;
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(visCulled[d * n + k], vis[d * n + k]) << d;
    } else {
      ASSERT_EQ(aoCulled[d], 1.0f) << d;
      ASSERT_EQ(radianceCulled[d], glm::vec3(0.0f)) << d;  // never shaded
    }
  }
  // The camera moves: the list follows (everything visible from behind the torus, +Y up).
  const glm::mat4 above =
      glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f) *
      glm::lookAt(glm::vec3(0.0f, 6.0f, 0.01f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  culled.runFrame(0.0, above, 64, 64, true);
  std::size_t topSide = 0, listedTop = 0;
  const std::vector<std::uint32_t> fromAbove = culled.readVisibleDisks();
  std::fill(listed.begin(), listed.end(), 0);
  for (std::uint32_t d : fromAbove) listed[d] = 1;
  for (std::size_t d = 0; d < torusVertices; ++d) {
    if (disks.normal[d].y > 0.7f && disks.position[d].y > 0.2f) ++topSide, listedTop += listed[d];
  }
  EXPECT_EQ(listedTop, topSide);
}

}  // namespace
}  // namespace envlight
