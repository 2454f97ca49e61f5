// How occluders combine (occlusion.h, CombineMode) against closed forms: a closed sphere
// above a receiver, whose front and back both cover the same cap, and a ceiling tiled by
// many small pieces of one surface, seen from in front and from behind.
#include <gtest/gtest.h>

#include <cmath>

#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/occlusion/scenes.h"

namespace envlight {
namespace {

// A receiver at the origin facing +Y (a tiny disk) below `occluder`, translated by `offset`.
struct Scene {
  DiskSet disks;
  DiskTree tree;
};

Scene receiverUnder(const Mesh& occluder, const glm::vec3& offset) {
  Scene s;
  s.disks = buildDisks(occluder.positions, occluder.triangles);
  for (glm::vec3& p : s.disks.position) p += offset;
  s.disks.position.insert(s.disks.position.begin(), glm::vec3(0.0f));
  s.disks.normal.insert(s.disks.normal.begin(), glm::vec3(0, 1, 0));
  s.disks.area.insert(s.disks.area.begin(), 1e-6f);
  s.tree = buildDiskTree(s.disks, TreeKind::Spatial);
  return s;
}

float receiverAo(const Scene& s, CombineMode mode, int n,
                 CoverageKernel kernel = CoverageKernel::Adaptive) {
  OcclusionOptions options;
  options.combine = mode;
  options.kernel = kernel;
  options.lod = 0.0f;  // every disk: the combination alone, no hierarchy error
  return computeOcclusion(s.disks, s.tree, makeHemisphereDirections(n), options).ao[0];
}

TEST(CombineSides, ClosedSphereIsCountedOnce) {
  // A sphere of radius R centred d above the receiver subtends a cap of half-angle a,
  // sin a = R / d, whose cosine-weighted share of the hemisphere is sin^2 a: AO = 1 - (R/d)^2.
  // The sub-cell kernel isolates the combination (one cap per cell adds the cell's shape
  // error, up to 0.04 here).
  const float radius = 1.0f;
  for (float d : {1.5f, 2.5f}) {
    const Scene s = receiverUnder(makeIcosphere(3, radius), {0.0f, d, 0.0f});
    const float expected = 1.0f - (radius / d) * (radius / d);
    for (int n : {16, 64}) {
      const float sides = receiverAo(s, CombineMode::Sides, n, CoverageKernel::SubCells);
      EXPECT_NEAR(sides, expected, 0.015f) << "d " << d << " n " << n;
      // Summing both halves counts the cap twice.
      EXPECT_LT(receiverAo(s, CombineMode::SumClamp, n, CoverageKernel::SubCells), expected - 0.05f)
          << "d " << d;
    }
    // With 16 cells each is tiled by many small pieces, of which the product leaves a
    // share open: 0.08 and 0.02 AO too dark at d = 1.5, 2.5.
    const float sides = receiverAo(s, CombineMode::Sides, 16, CoverageKernel::SubCells);
    const float multiply = receiverAo(s, CombineMode::Multiplicative, 16, CoverageKernel::SubCells);
    EXPECT_GT(std::abs(multiply - expected), 3.0f * std::abs(sides - expected)) << "d " << d;
  }
}

TEST(CombineSides, OneSheetFromEitherSideIsTheSum) {
  // An open sheet is seen from one side only, so Sides is the plain sum, whichever way it
  // faces; both beat the product, which leaves ~1/e of every cell the small pieces tile.
  for (bool facingDown : {true, false}) {
    Mesh sheet = makePlane(24, 4.0f);
    if (facingDown) {
      for (glm::uvec3& t : sheet.triangles) std::swap(t.y, t.z);
    }
    const Scene s = receiverUnder(sheet, {0.0f, 1.0f, 0.0f});
    const float sides = receiverAo(s, CombineMode::Sides, 16);
    EXPECT_EQ(sides, receiverAo(s, CombineMode::SumClamp, 16)) << facingDown;
    // A 4 x 4 square 1 above: the form factor of a parallel square (near_field_test.cpp).
    const double x = 2.0, q = std::sqrt(1.0 + x * x);
    const double expected = 1.0 - (4.0 / 3.14159265358979) * (x / q) * std::atan(x / q);
    const float multiply = receiverAo(s, CombineMode::Multiplicative, 16);
    EXPECT_LT(std::abs(sides - expected), std::abs(multiply - expected)) << facingDown;
  }
}

TEST(CombineSides, OneOccluderIsExactWhicheverWayItFaces) {
  // A disk of radius r at height h: AO = h^2 / (h^2 + r^2), from below and from above.
  for (float facing : {-1.0f, 1.0f}) {
    DiskSet disks;
    disks.position = {{0, 0, 0}, {0, 1, 0}};
    disks.normal = {{0, 1, 0}, {0, facing, 0}};
    disks.area = {1e-6f, 3.14159265f};
    const Scene s{disks, buildDiskTree(disks, TreeKind::Spatial)};
    EXPECT_NEAR(receiverAo(s, CombineMode::Sides, 64), 0.5f, 0.02f) << facing;
  }
}

TEST(CombineSides, NameRoundTrips) {
  EXPECT_EQ(parseCombineMode("sides"), CombineMode::Sides);
  EXPECT_EQ(combineModeName(CombineMode::Sides), "sides");
}

}  // namespace
}  // namespace envlight
