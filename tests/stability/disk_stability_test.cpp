// Stability of the disk tree where disk approximations fail: coincident and overlapping
// disks, zero-area triangles, flipped normals, thin two-sided sheets, convex meshes and
// planes, extreme scales, unusable UVs, self-intersection, a 1M-vertex mesh.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstdio>

#include "envlight/core/stopwatch.h"
#include "tests/stability/stability_helpers.h"

namespace envlight {
namespace {

using test::finiteIn01;
using test::minOf;
using test::treeAo;

// Two exact copies of a plane (duplicate faces and vertices): the copies weld into one
// disk per position, so the plane stays planar and unoccluded.
TEST(StabilityDisks, CoincidentDisksStayUnoccluded) {
  Mesh plane = makePlane(16, 2.0f);
  appendMesh(plane, makePlane(16, 2.0f), glm::vec3(0.0f));
  const MeshShadingResult r = treeAo(plane);
  EXPECT_EQ(r.disks.size(), 17u * 17u);
  ASSERT_TRUE(finiteIn01(r.occlusion.ao));
  EXPECT_GE(minOf(r.occlusion.ao), 0.999f);
}

// Two planes 1e-6 apart (overlapping, not welded): finite visibilities in [0, 1]; the
// upper plane's receivers see the lower one behind their tangent plane (open).
TEST(StabilityDisks, OverlappingDisksAreBounded) {
  Mesh sheets = makePlane(16, 2.0f);
  const std::size_t upper = sheets.vertexCount();
  appendMesh(sheets, makePlane(16, 2.0f), glm::vec3(0.0f, -1e-6f, 0.0f));
  const MeshShadingResult r = treeAo(sheets);
  ASSERT_TRUE(finiteIn01(r.occlusion.visibility));
  for (std::size_t v = 0; v < upper; ++v)
    EXPECT_GE(r.occlusion.ao[r.disks.diskOfVertex[v]], 0.999f) << v;
}

// Zero-area triangles (a repeated index, three collinear points) are counted and add
// nothing: the plane stays open.
TEST(StabilityDisks, ZeroAreaTrianglesAreSkipped) {
  Mesh plane = makePlane(8, 1.0f);
  plane.triangles.push_back({0, 0, 1});
  plane.triangles.push_back({0, 1, 2});  // the first row of the grid: collinear
  const MeshShadingResult r = treeAo(plane);
  EXPECT_EQ(r.disks.degenerateTriangles, 2u);
  ASSERT_TRUE(finiteIn01(r.occlusion.ao));
  EXPECT_GE(minOf(r.occlusion.ao), 0.999f);
}

// A torus turned inside out (reversed winding, normals inward): every receiver looks
// into the tube, which Embree sees as almost closed (AO < 0.05). The disks do not tile a
// concave surface seen from inside, so the tree leaves some light in: measured 0.028 mean
// with the defaults (sides and the near field; 0.33 without them), bounded at that plus a
// small margin so a regression past it fails.
TEST(StabilityDisks, FlippedNormalsLookIntoTheTube) {
  const Mesh inside = test::flipped(makeTorus());
  const MeshShadingResult r = treeAo(inside);
  ASSERT_TRUE(finiteIn01(r.occlusion.visibility));
  double mean = 0.0;
  for (float a : r.occlusion.ao) mean += a;
  mean /= double(r.occlusion.ao.size());
  const std::vector<float> ref = test::embreeAo(inside, inside.positions, r.disks);
  double refMean = 0.0;
  for (float a : ref) refMean += a;
  refMean /= double(ref.size());
  std::printf("flipped torus: tree mean AO %.3f, Embree %.3f\n", mean, refMean);
  EXPECT_LT(refMean, 0.05);
  EXPECT_LT(mean, 0.032);
}

// A thin two-sided sheet: a plane facing up and a copy facing down 1e-4 below it. Each
// side's receivers have the other side behind them: both stay open.
TEST(StabilityDisks, ThinTwoSidedSheetIsOpenOnBothSides) {
  Mesh sheet = makePlane(16, 2.0f);
  appendMesh(sheet, test::flipped(makePlane(16, 2.0f)), glm::vec3(0.0f, -1e-4f, 0.0f));
  const MeshShadingResult r = treeAo(sheet);
  ASSERT_TRUE(finiteIn01(r.occlusion.ao));
  EXPECT_GE(minOf(r.occlusion.ao), 0.99f);
}

// Convex meshes and planes occlude nothing: AO >= 0.999 at every vertex.
TEST(StabilityDisks, ConvexMeshesAndPlanesAreUnoccluded) {
  for (const Mesh& m : {makeIcosphere(3), makePlane(32, 4.0f)}) {
    const MeshShadingResult r = treeAo(m);
    ASSERT_TRUE(finiteIn01(r.occlusion.ao)) << m.name;
    EXPECT_GE(minOf(r.occlusion.ao), 0.999f) << m.name;
  }
}

// The kernel is scale-free: the torus at 1e-3, 1 and 1e3 gives the same AO.
TEST(StabilityDisks, ScaleInvariance1eMinus3To1e3) {
  const Mesh torus = makeTorus();
  const std::vector<float> unit = treeAo(torus).occlusion.ao;
  for (float s : {1e-3f, 1e3f}) {
    const std::vector<float> ao = treeAo(test::scaled(torus, s)).occlusion.ao;
    ASSERT_EQ(ao.size(), unit.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < ao.size(); ++i)
      worst = std::max(worst, double(std::abs(ao[i] - unit[i])));
    EXPECT_LT(worst, 1e-4) << "scale " << s;
  }
}

// All-zero UVs cannot drive a split: the auto tree falls back to the spatial one and
// gives exactly the spatial tree's answer.
TEST(StabilityDisks, AllZeroUvsFallBackToSpatial) {
  Mesh torus = makeTorus();
  for (glm::vec2& uv : torus.uvs) uv = glm::vec2(0.0f);
  const MeshShadingResult r = treeAo(torus);
  EXPECT_EQ(r.treeKind, TreeKind::Spatial);
  EXPECT_EQ(r.occlusion.ao, treeAo(torus, 0.25f, 16, "spatial").occlusion.ao);
}

// Overlapping UVs (the chart repeated twice, so far-apart vertices share a uv): the uv tree
// is still built (usableUvs only checks the range), its nodes are spread out in space, and
// the result stays bounded and close to the spatial tree's.
TEST(StabilityDisks, OverlappingUvsStayBounded) {
  Mesh torus = makeTorus();
  for (glm::vec2& uv : torus.uvs) uv = glm::vec2(std::fmod(2.0f * uv.x, 1.0f), uv.y);
  // The auto tree sees the two charts on one square (its uv nodes twice as loose) and
  // takes the spatial tree; asked for, the uv tree stays bounded and close.
  EXPECT_EQ(treeAo(torus).treeKind, TreeKind::Spatial);
  const MeshShadingResult uv = treeAo(torus, 0.25f, 16, "uv");
  EXPECT_EQ(uv.treeKind, TreeKind::Uv);
  ASSERT_TRUE(finiteIn01(uv.occlusion.visibility));
  EXPECT_LT(test::meanAbsDiff(uv.occlusion.ao, treeAo(torus, 0.25f, 16, "spatial").occlusion.ao),
            0.02);
}

// A torus whose tube is wider than its ring (it passes through itself): bounded.
TEST(StabilityDisks, SelfIntersectingDeformationIsBounded) {
  const Mesh knot = makeTorus(40, 33, 0.3f, 0.5f);
  const MeshShadingResult r = treeAo(knot);
  ASSERT_TRUE(finiteIn01(r.occlusion.visibility));
  const std::vector<float> ref = test::embreeAo(knot, knot.positions, r.disks);
  EXPECT_LT(test::meanAbsDiff(r.occlusion.ao, ref), 0.15);
}

// A 1M-vertex plane (1000 x 1000) in bounded memory, and unoccluded. lod 1 and 4
// directions keep it within the suite's budget. Its time is recorded, not asserted: a
// sanitised build on a loaded machine runs several times slower, and speed is the
// benchmarks' job (`envlight bench`, scaling group, times 1M vertices at the defaults).
TEST(StabilityDisks, MillionVertexPlaneFitsMemory) {
  const Mesh plane = makePlane(999, 10.0f);
  ASSERT_EQ(plane.vertexCount(), 1000000u);
  const Stopwatch sw;
  const MeshShadingResult r = treeAo(plane, 1.0f, 4);
  const double seconds = sw.milliseconds() / 1000.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  RecordProperty("seconds", std::to_string(seconds));
  RecordProperty("max_rss_mib", std::to_string(usage.ru_maxrss / 1024));
  std::printf("1M-vertex plane: %.1f s, max RSS %ld MiB\n", seconds, long(usage.ru_maxrss / 1024));
  ASSERT_TRUE(finiteIn01(r.occlusion.ao));
  EXPECT_GE(minOf(r.occlusion.ao), 0.999f);
  EXPECT_LT(usage.ru_maxrss / 1024, 2048);
}

}  // namespace
}  // namespace envlight
