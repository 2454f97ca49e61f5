// Occlusion of receivers by disks (occlusion.h) with every coverage kernel: a large
// occluder's closed form, planes and convex meshes open, the tree at lod 0 equal to brute
// force, scale invariance, Bunnell's second pass, the kernel names.
#include "envlight/occlusion/occlusion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "envlight/core/error.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/disks.h"
#include "envlight/occlusion/kernel.h"
#include "envlight/occlusion/scenes.h"

namespace envlight {
namespace {

// The known answers hold for every coverage kernel (occlusion.h's CoverageKernel).
class OcclusionKernel : public testing::TestWithParam<CoverageKernel> {};

INSTANTIATE_TEST_SUITE_P(Kernels, OcclusionKernel,
                         testing::Values(CoverageKernel::SubCells, CoverageKernel::Cap,
                                         CoverageKernel::Adaptive),
                         [](const testing::TestParamInfo<CoverageKernel>& p) {
                           return coverageKernelName(p.param);
                         });

// A receiver at the origin facing +Y, and a horizontal occluder of radius r at height h.
// The closed form is a single large occluder: the kernels that measure large occluders
// on sub-cells. The cap kernel (one cap per cell) misses it by 0.043 AO at h = r, the
// error the sub-cells were introduced for (sub_cells.h): it is not offered as default.
class OcclusionKernelLargeOccluder : public testing::TestWithParam<CoverageKernel> {};

INSTANTIATE_TEST_SUITE_P(Kernels, OcclusionKernelLargeOccluder,
                         testing::Values(CoverageKernel::SubCells, CoverageKernel::Adaptive),
                         [](const testing::TestParamInfo<CoverageKernel>& p) {
                           return coverageKernelName(p.param);
                         });

TEST_P(OcclusionKernelLargeOccluder, ReceiverUnderALargeDiskSeesTheClosedForm) {
  for (auto [h, r] : {std::pair{1.0f, 1.0f}, std::pair{1.0f, 2.0f}, std::pair{2.0f, 1.0f}}) {
    DiskSet disks;
    disks.position = {{0, 0, 0}, {0, h, 0}};
    disks.normal = {{0, 1, 0}, {0, -1, 0}};
    disks.area = {1e-6f, kernel::kPi * r * r};
    const DiskTree tree = buildDiskTree(disks, TreeKind::Spatial);
    for (int n : {16, 64}) {
      for (CombineMode mode :
           {CombineMode::Multiplicative, CombineMode::SumClamp, CombineMode::Bunnell,
            CombineMode::Sides}) {  // one occluder: all exact
        OcclusionOptions options;
        options.combine = mode;
        options.kernel = GetParam();
        const OcclusionResult result =
            computeOcclusion(disks, tree, makeHemisphereDirections(n), options);
        EXPECT_NEAR(result.ao[0], h * h / (h * h + r * r), 0.02)
            << "h " << h << " r " << r << " n " << n;
      }
    }
  }
}

TEST_P(OcclusionKernel, PlanesAndConvexMeshesOccludeNothing) {
  OcclusionOptions options;
  options.kernel = GetParam();
  for (const Mesh& m : {makePlane(20, 4.0f), makeIcosphere(3), makeIcosphere(1)}) {
    const DiskSet disks = buildDisks(m.positions, m.triangles);
    const DiskTree tree = buildDiskTree(disks, TreeKind::Spatial);
    const OcclusionResult result =
        computeOcclusion(disks, tree, makeHemisphereDirections(16), options);
    for (std::size_t i = 0; i < disks.size(); ++i)
      EXPECT_GE(result.ao[i], 0.999f) << m.name << " " << i;
  }
}

TEST_P(OcclusionKernel, TreeAtLodZeroEqualsBruteForce) {
  const Mesh torus = makeTorus();
  const DiskSet disks = buildDisks(torus.positions, torus.triangles);
  const HemisphereDirections dirs = makeHemisphereDirections(16);
  for (TreeKind kind : {TreeKind::Spatial, TreeKind::Uv}) {
    const DiskTree tree = buildDiskTree(disks, kind, diskUvs(disks, torus.uvs));
    OcclusionOptions options;
    options.kernel = GetParam();
    OcclusionOptions exact = options;
    exact.lod = 0.0f;
    OcclusionOptions brute = exact;
    brute.bruteForce = true;
    const OcclusionResult a = computeOcclusion(disks, tree, dirs, exact),
                          b = computeOcclusion(disks, tree, dirs, brute);
    for (std::size_t i = 0; i < a.visibility.size(); ++i)
      EXPECT_NEAR(a.visibility[i], b.visibility[i], 1e-5f);
    // And the default LOD visits far fewer occluders for a small change.
    const OcclusionResult lod = computeOcclusion(disks, tree, dirs, options);
    EXPECT_LT(lod.nodesVisited, a.nodesVisited / 2);
    double diff = 0.0;
    for (std::size_t i = 0; i < a.ao.size(); ++i) diff += std::abs(a.ao[i] - lod.ao[i]);
    EXPECT_LT(diff / a.ao.size(), 0.01);
  }
}

TEST_P(OcclusionKernel, UniformScalingChangesNothing) {
  OcclusionOptions options;
  options.kernel = GetParam();
  const Mesh shapes = makeShapes();
  const HemisphereDirections dirs = makeHemisphereDirections(16);
  const DiskSet base = buildDisks(shapes.positions, shapes.triangles);
  const OcclusionResult ref =
      computeOcclusion(base, buildDiskTree(base, TreeKind::Spatial), dirs, options);
  for (float s : {1e-3f, 1e3f}) {
    std::vector<glm::vec3> p = shapes.positions;
    for (glm::vec3& q : p) q *= s;
    const DiskSet disks = buildDisks(p, shapes.triangles);
    const OcclusionResult r =
        computeOcclusion(disks, buildDiskTree(disks, TreeKind::Spatial), dirs, options);
    for (std::size_t i = 0; i < ref.ao.size(); ++i)
      ASSERT_NEAR(r.ao[i], ref.ao[i], 1e-4f) << s << " " << i;
  }
}

TEST(Occlusion, BunnellWeightsEachOccluderByItsOwnAo) {
  // The node mean is area weighted: two leaves of areas 1 and 3 under one root.
  DiskSet two;
  two.position = {{0, 0, 0}, {1, 0, 0}};
  two.normal = {{0, 1, 0}, {0, 1, 0}};
  two.area = {1.0f, 3.0f};
  const DiskTree pair = buildDiskTree(two, TreeKind::Spatial);
  const std::vector<float> mean = nodeMeanOfDisks(pair, {0.2f, 0.6f});
  EXPECT_NEAR(mean[0], 0.25f * 0.2f + 0.75f * 0.6f, 1e-6f);
  // Bunnell's second pass is the sum pass with every occluder's coverage scaled by its
  // first-pass AO (<= 1): never darker than sum, and open where sum is open.
  const Mesh shapes = makeShapes();
  const DiskSet disks = buildDisks(shapes.positions, shapes.triangles);
  const DiskTree tree = buildDiskTree(disks, TreeKind::Spatial);
  // The sub-cell kernel's: the union kernel takes no Bunnell pass.
  OcclusionOptions sum;
  sum.kernel = CoverageKernel::SubCells;
  sum.combine = CombineMode::SumClamp;
  OcclusionOptions bunnell;
  bunnell.kernel = CoverageKernel::SubCells;
  bunnell.combine = CombineMode::Bunnell;
  const HemisphereDirections dirs = makeHemisphereDirections(9);
  const OcclusionResult a = computeOcclusion(disks, tree, dirs, sum),
                        b = computeOcclusion(disks, tree, dirs, bunnell);
  double gain = 0.0;
  for (std::size_t i = 0; i < a.visibility.size(); ++i) {
    ASSERT_GE(b.visibility[i], a.visibility[i] - 1e-6f) << i;
    gain += b.visibility[i] - a.visibility[i];
  }
  EXPECT_GT(gain / double(a.visibility.size()),
            1e-3);                                // it does reweight: shapes have deep contacts
  EXPECT_EQ(b.nodesVisited, 2 * a.nodesVisited);  // two traversals
  EXPECT_EQ(parseCombineMode("bunnell"), CombineMode::Bunnell);
  EXPECT_EQ(combineModeName(CombineMode::Bunnell), "bunnell");
}

TEST(Occlusion, CoverageKernelNamesRoundTrip) {
  for (CoverageKernel k :
       {CoverageKernel::SubCells, CoverageKernel::Cap, CoverageKernel::Adaptive}) {
    EXPECT_EQ(parseCoverageKernel(coverageKernelName(k)), k);
  }
  EXPECT_THROW(parseCoverageKernel("rays"), Error);
}

}  // namespace
}  // namespace envlight
