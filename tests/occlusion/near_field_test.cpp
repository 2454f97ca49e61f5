// The exact near field (near_field.h, disk_regions.h) against closed forms: a triangle's
// solid angle, and a receiver under a square ceiling made of triangles, whose solid angle,
// projected solid angle (pi times the form factor) and cosine-weighted occlusion are known.
#include "envlight/occlusion/near_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "envlight/core/error.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/occlusion/scenes.h"

namespace envlight {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Solid angle of a 2a x 2a square seen on its axis from distance h: 4 asin(a^2 / (a^2 + h^2)).
double squareSolidAngle(double a, double h) {
  return 4.0 * std::asin(a * a / (a * a + h * h));
}

// Form factor from a point to a parallel 2a x 2a square centred above it at distance h: four
// corner rectangles of the differential-area-to-parallel-rectangle factor (Howell's catalogue,
// C-11): F = (1 / 2 pi) [X / sqrt(1 + X^2) atan(Y / sqrt(1 + X^2)) + (X <-> Y)], X = Y = a / h.
double squareFormFactor(double a, double h) {
  const double x = a / h, s = std::sqrt(1.0 + x * x);
  return 4.0 * (1.0 / (2.0 * kPi)) * 2.0 * (x / s) * std::atan(x / s);
}

// A ceiling: makePlane's `cells` x `cells` grid of half-side a, flipped to face down, at
// height h, above a receiver disk at the origin facing up (a tiny triangle of its own).
struct Ceiling {
  DiskSet disks;
  DiskRegions regions;
  std::size_t receiver = 0;
};

Ceiling makeCeiling(int cells, float a, float h) {
  Mesh ceiling = makePlane(cells, 2.0f * a);
  for (glm::uvec3& t : ceiling.triangles) std::swap(t.y, t.z);  // face -Y, towards the receiver
  Mesh scene;
  appendMesh(scene, ceiling, glm::vec3(0.0f, h, 0.0f));
  const auto base = std::uint32_t(scene.positions.size());
  const float e = 1e-3f;  // the receiver's own triangle: seen edge-on, it occludes nothing
  scene.positions.insert(scene.positions.end(), {{0, 0, 0}, {e, 0, 0}, {0, 0, -e}});
  scene.triangles.emplace_back(base, base + 1, base + 2);
  Ceiling c;
  std::size_t count = 0;
  const std::vector<std::uint32_t> weld = weldByPosition(scene.positions, &count);
  c.disks = buildDisks(scene.positions, scene.triangles, weld, count);
  c.regions = buildDiskRegions(scene.triangles, weld, count);
  c.receiver = weld[base];
  return c;
}

TEST(NearField, TriangleSolidAngleHasKnownValues) {
  // One octant of the sphere: 4 pi / 8, in either winding.
  EXPECT_NEAR(near_field::triangleSolidAngle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), kPi / 2.0, 1e-6);
  EXPECT_NEAR(near_field::triangleSolidAngle({0, 1, 0}, {1, 0, 0}, {0, 0, 1}), kPi / 2.0, 1e-6);
  // Half of a square on its axis (the diagonal splits it): half of 4 asin(a^2 / (a^2 + h^2)).
  EXPECT_NEAR(near_field::triangleSolidAngle({-1, 0.5f, -1}, {1, 0.5f, -1}, {1, 0.5f, 1}),
              squareSolidAngle(1, 0.5) / 2, 1e-5);
  // A triangle in a plane through the receiver is seen edge-on, even around the receiver.
  EXPECT_EQ(near_field::triangleSolidAngle({-1, 0, -1}, {1, 0, -1}, {0, 0, 2}), 0.0f);
  // The mean vector's component along an axis is the projected solid angle: an octant seen
  // from its corner projects onto the plane z = 0 as a quarter disk, pi / 4.
  EXPECT_NEAR(near_field::triangleMeanVector({1, 0, 0}, {0, 1, 0}, {0, 0, 1}).z, kPi / 4.0, 1e-6);
}

TEST(NearField, RegionsTileTheCeilingExactly) {
  // The barycentric dual regions of all disks add up to the whole square: its solid angle
  // and pi times its form factor, exactly (the round disks leave gaps: no closed form).
  const float a = 1.0f;
  for (float h : {0.05f, 0.2f, 1.0f}) {
    const Ceiling c = makeCeiling(8, a, h);
    double omega = 0.0;
    glm::dvec3 mean(0.0);
    for (std::size_t d = 0; d < c.disks.size(); ++d) {
      if (d == c.receiver) continue;
      const near_field::Subtended s =
          near_field::subtendedRegion(glm::vec3(0.0f), glm::vec3(0, 1, 0), c.disks, c.regions, d);
      omega += s.omega;
      mean += glm::dvec3(s.mean);
    }
    EXPECT_NEAR(omega, squareSolidAngle(a, h), 2e-5 * squareSolidAngle(a, h)) << "h = " << h;
    EXPECT_NEAR(mean.y, kPi * squareFormFactor(a, h), 2e-5) << "h = " << h;
    EXPECT_NEAR(mean.x, 0.0, 1e-5);
    EXPECT_NEAR(mean.z, 0.0, 1e-5);
    // Clipped at a vertical tangent plane through the axis, exactly half remains.
    double half = 0.0;
    for (std::size_t d = 0; d < c.disks.size(); ++d) {
      if (d == c.receiver) continue;
      half +=
          near_field::subtendedRegion(glm::vec3(0.0f), glm::vec3(1, 0, 0), c.disks, c.regions, d)
              .omega;
    }
    EXPECT_NEAR(half, squareSolidAngle(a, h) / 2, 2e-5 * squareSolidAngle(a, h)) << "h = " << h;
  }
}

TEST(NearField, ReceiverUnderALowCeilingApproachesTheFormFactor) {
  // Cosine-weighted visibility (AO: the cells have equal projected solid angle) = 1 - F.
  // A ceiling 0.1 above the receiver with vertices 0.25 apart (disk radius 0.14). SumClamp,
  // the right combination for one layer, isolates the kernel: the disks alone leave 0.150
  // of the hemisphere open where 0.008 is, the exact near field 0.085 (measured with the
  // sub-cell kernel). What remains is each piece taken as one round cap: the pieces near
  // the horizon are thin slivers. kAoTolerance is that measured error, 0.077, plus a
  // small margin: a kernel that closes the gap lowers it. (Multiplicative adds its own
  // under-occlusion of a cell tiled by many pieces, (1 - 1/m)^m -> 1/e.)
  constexpr float kAoTolerance = 0.08f;
  // The union kernel's measured error here, 0.0081 (it finds the ceiling closed: AO 0),
  // plus a small margin.
  constexpr float kUnionAoTolerance = 0.01f;
  const float a = 1.0f, h = 0.1f;
  const Ceiling c = makeCeiling(8, a, h);
  const DiskTree tree = buildDiskTree(c.disks, TreeKind::Spatial, {});
  const HemisphereDirections dirs = makeHemisphereDirections(16);
  OcclusionOptions exact;
  exact.kernel = CoverageKernel::SubCells;  // near_field.h's view; the union kernel's below
  exact.nearFieldRadii = 4.0f;
  exact.bruteForce = true;
  exact.combine = CombineMode::SumClamp;
  exact.exactNearField = true;
  OcclusionOptions disksOnly = exact;
  disksOnly.exactNearField = false;
  const float expected = float(1.0 - squareFormFactor(a, h));
  const float near = computeOcclusion(c.disks, tree, dirs, exact, &c.regions).ao[c.receiver];
  const float plain = computeOcclusion(c.disks, tree, dirs, disksOnly).ao[c.receiver];
  // The union kernel rasterises the same pieces instead of taking each as one cap: the
  // slivers near the horizon cover the sub-directions they cross.
  OcclusionOptions unionExact = exact;
  unionExact.kernel = CoverageKernel::Union;
  unionExact.nearFieldRadii = OcclusionOptions{}.nearFieldRadii;
  const float rasterised =
      computeOcclusion(c.disks, tree, dirs, unionExact, &c.regions).ao[c.receiver];
  std::printf("ceiling: AO exact %.5f, near field %.5f, disks only %.5f, union kernel %.5f\n",
              expected, near, plain, rasterised);
  EXPECT_NEAR(near, expected, kAoTolerance);
  EXPECT_LT(std::abs(near - expected), 0.6f * std::abs(plain - expected));
  EXPECT_NEAR(rasterised, expected, kUnionAoTolerance);
  // Far from the ceiling (every occluder beyond the near-field reach) nothing changes.
  const Ceiling far = makeCeiling(8, a, 1.0f);
  const DiskTree farTree = buildDiskTree(far.disks, TreeKind::Spatial, {});
  EXPECT_EQ(computeOcclusion(far.disks, farTree, dirs, exact, &far.regions).ao[far.receiver],
            computeOcclusion(far.disks, farTree, dirs, disksOnly).ao[far.receiver]);
}

TEST(NearField, NeedsRegionsOfTheSameDisks) {
  const Ceiling c = makeCeiling(2, 1.0f, 0.5f);
  const DiskTree tree = buildDiskTree(c.disks, TreeKind::Spatial, {});
  OcclusionOptions o;
  o.exactNearField = true;
  const HemisphereDirections dirs = makeHemisphereDirections(4);
  EXPECT_THROW(computeOcclusion(c.disks, tree, dirs, o), Error);
  const DiskRegions wrong = buildDiskRegions({}, {}, 1);
  EXPECT_THROW(computeOcclusion(c.disks, tree, dirs, o, &wrong), Error);
  EXPECT_NO_THROW(computeOcclusion(c.disks, tree, dirs, o, &c.regions));
}

}  // namespace
}  // namespace envlight
