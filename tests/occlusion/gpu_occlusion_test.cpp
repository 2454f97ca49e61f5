// The GPU pass against the CPU reference, on llvmpipe in CI (never skipped).
#include "envlight/occlusion/gpu_occlusion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "envlight/core/error.h"
#include "envlight/gl/context.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/scenes.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

// The bound for GPU against CPU. The GPU evaluates the kernel in float where the
// CPU uses double for the plane clip and cap intersection; the difference is rounding.
constexpr float kGpuCpuTolerance = 1e-3f;

// Returns the GPU's result (empty on a size mismatch). `exactNearField`: both measure the
// same mesh pieces (near_field.h).
OcclusionResult expectGpuEqualsCpu(const Mesh& mesh, const std::vector<glm::vec3>& positions,
                                   CombineMode combine, int n,
                                   CoverageKernel kernel = CoverageKernel::SubCells,
                                   bool exactNearField = false,
                                   SolidAngleModel solidAngle = SolidAngleModel::Disk) {
  std::size_t count = 0;
  const auto weld =
      weldByPosition(mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0], &count);
  const DiskSet disks = buildDisks(positions, mesh.triangles, weld, count);
  const DiskTree tree = buildDiskTree(disks, TreeKind::Spatial);
  const HemisphereDirections dirs = makeHemisphereDirections(n);
  OcclusionOptions options;
  options.combine = combine;
  options.kernel = kernel;
  options.solidAngle = solidAngle;
  options.exactNearField = exactNearField;
  const DiskRegions regions = buildDiskRegions(mesh.triangles, weld, count);
  const OcclusionResult cpu = computeOcclusion(disks, tree, dirs, options, &regions);
  GpuOcclusion gpu;
  OcclusionResult g = gpu.compute(disks, tree, dirs, options, &regions);
  EXPECT_EQ(g.visibility.size(), cpu.visibility.size());
  if (g.visibility.size() != cpu.visibility.size()) return {};
  float worst = 0.0f;
  std::size_t at = 0;
  for (std::size_t i = 0; i < cpu.visibility.size(); ++i) {
    const float d = std::abs(g.visibility[i] - cpu.visibility[i]);
    if (d > worst) worst = d, at = i;
  }
  EXPECT_LE(worst, kGpuCpuTolerance)
      << mesh.name << " at receiver " << at / dirs.count << " cell " << at % dirs.count;
  for (std::size_t r = 0; r < cpu.ao.size(); ++r) {
    if (std::abs(g.ao[r] - cpu.ao[r]) > kGpuCpuTolerance) {
      ADD_FAILURE() << mesh.name << " receiver " << r << ": ao " << g.ao[r] << " against "
                    << cpu.ao[r];
      break;
    }
  }
  return g;
}

double meanAbsDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(double(a[i]) - double(b[i]));
  return a.empty() ? 0.0 : sum / double(a.size());
}

TEST(GpuOcclusion, EqualsTheCpuOnThePapersScenes) {
  auto context = gl::createHeadlessContext();
  const Mesh torus = makeTorus();
  expectGpuEqualsCpu(torus, torus.positions, CombineMode::Multiplicative, 16);
  const Mesh shapes = makeShapes();
  expectGpuEqualsCpu(shapes, shapes.positions, CombineMode::SumClamp, 16);
  const Mesh bunny = loadMesh(test::sourcePath("meshes/bunny.obj"));
  expectGpuEqualsCpu(bunny, bunny.positions, CombineMode::Exponential, 9);
}

TEST(GpuOcclusion, EqualsTheCpuOnTheAnimatedCharacterAtSeveralFrames) {
  auto context = gl::createHeadlessContext();
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  for (int frame : {0, 40, 120}) {
    expectGpuEqualsCpu(sydney, sydney.keyframes[frame],
                       frame == 120 ? CombineMode::Sides : CombineMode::Multiplicative, 16);
  }
}

// The cheap kernels (one cap per cell; sub-cells only for large occluders) at 9 cells,
// to keep llvmpipe's time low.
TEST(GpuOcclusion, CheapKernelsEqualTheCpu) {
  auto context = gl::createHeadlessContext();
  const Mesh torus = makeTorus();
  const Mesh bunny = loadMesh(test::sourcePath("meshes/bunny.obj"));
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  for (CoverageKernel kernel : {CoverageKernel::Cap, CoverageKernel::Adaptive}) {
    expectGpuEqualsCpu(torus, torus.positions, CombineMode::Multiplicative, 9, kernel);
    expectGpuEqualsCpu(bunny, bunny.positions, CombineMode::Exponential, 9, kernel);
    expectGpuEqualsCpu(sydney, sydney.keyframes[40], CombineMode::SumClamp, 9, kernel);
    expectGpuEqualsCpu(sydney, sydney.keyframes[0], CombineMode::Sides, 9, kernel);
  }
}

// Bunnell's second pass: two dispatches with the node AO between them.
TEST(GpuOcclusion, BunnellEqualsTheCpu) {
  auto context = gl::createHeadlessContext();
  const Mesh torus = makeTorus();
  const Mesh bunny = loadMesh(test::sourcePath("meshes/bunny.obj"));
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  for (CoverageKernel kernel : {CoverageKernel::SubCells, CoverageKernel::Adaptive}) {
    expectGpuEqualsCpu(torus, torus.positions, CombineMode::Bunnell, 9, kernel);
    expectGpuEqualsCpu(bunny, bunny.positions, CombineMode::Bunnell, 4, kernel);
    expectGpuEqualsCpu(sydney, sydney.keyframes[120], CombineMode::Bunnell, 9, kernel);
  }
}

// The exact near field (near_field.h): each close leaf occluder measured as its piece of
// mesh on the GPU too. shapes, where it matters (its ground's disks leave gaps the mesh
// does not have), and the character at a posed frame; 9 cells for llvmpipe's sake.
TEST(GpuOcclusion, ExactNearFieldEqualsTheCpu) {
  auto context = gl::createHeadlessContext();
  const Mesh shapes = makeShapes();
  const OcclusionResult on = expectGpuEqualsCpu(
      shapes, shapes.positions, CombineMode::Multiplicative, 9, CoverageKernel::Adaptive, true);
  const OcclusionResult off = expectGpuEqualsCpu(
      shapes, shapes.positions, CombineMode::Multiplicative, 9, CoverageKernel::Adaptive, false);
  // Not equal because ignored: the GPU's AO moves with it (0.030 on average with the CLI's
  // defaults).
  ASSERT_EQ(on.ao.size(), off.ao.size());
  EXPECT_GT(meanAbsDifference(on.ao, off.ao), 0.01);
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  expectGpuEqualsCpu(sydney, sydney.keyframes[40], CombineMode::SumClamp, 9,
                     CoverageKernel::Adaptive, true);
}

TEST(GpuOcclusion, BunnellsSolidAngleEqualsTheCpu) {
  auto context = gl::createHeadlessContext();
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"));
  const std::vector<glm::vec3>& pose = sydney.keyframes[40];
  // With the near field (which takes the nearest leaves whichever view) and without; off,
  // the two views differ by a few hundredths on this coarse mesh: it is another view.
  expectGpuEqualsCpu(sydney, pose, CombineMode::Sides, 9, CoverageKernel::SubCells, true,
                     SolidAngleModel::Bunnell);
  const OcclusionResult disk = expectGpuEqualsCpu(sydney, pose, CombineMode::Sides, 9);
  const OcclusionResult bunnell =
      expectGpuEqualsCpu(sydney, pose, CombineMode::Sides, 9, CoverageKernel::SubCells, false,
                         SolidAngleModel::Bunnell);
  EXPECT_GT(meanAbsDifference(disk.ao, bunnell.ao), 0.01);
}

TEST(GpuOcclusion, ExactNearFieldNeedsRegionsOfTheSameDisks) {
  auto context = gl::createHeadlessContext();
  const Mesh torus = makeTorus(8, 6);
  const DiskSet disks = buildDisks(torus.positions, torus.triangles);
  const DiskTree tree = buildDiskTree(disks, TreeKind::Spatial);
  OcclusionOptions options;
  options.exactNearField = true;
  GpuOcclusion gpu;
  const DiskRegions wrong = buildDiskRegions({}, {}, 1);
  for (const DiskRegions* regions : {static_cast<const DiskRegions*>(nullptr), &wrong}) {
    try {
      gpu.compute(disks, tree, makeHemisphereDirections(4), options, regions);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Usage);
      EXPECT_EQ(e.subject(), "--near-field") << e.what();
    }
  }
}

TEST(GpuOcclusion, PlanesStayOpenOnTheGpu) {
  auto context = gl::createHeadlessContext();
  const Mesh plane = makePlane(16, 2.0f);
  const DiskSet disks = buildDisks(plane.positions, plane.triangles);
  const DiskTree tree = buildDiskTree(disks, TreeKind::Spatial);
  GpuOcclusion gpu;
  for (CoverageKernel kernel :
       {CoverageKernel::SubCells, CoverageKernel::Cap, CoverageKernel::Adaptive}) {
    OcclusionOptions options;
    options.kernel = kernel;
    const OcclusionResult r = gpu.compute(disks, tree, makeHemisphereDirections(16), options);
    for (float a : r.ao) EXPECT_GE(a, 0.999f) << coverageKernelName(kernel);
  }
}

}  // namespace
}  // namespace envlight
