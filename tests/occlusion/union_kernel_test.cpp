// The union kernel (occlusion.h's CoverageKernel::Union; sub_directions.h, union_kernel.h)
// against closed forms: the conserving cap profile of union_coverage.glsl, one occluder,
// a closed sphere, and the cases it exists for -- occluders of different surfaces inside
// one cell (a sphere hidden behind a nearer sphere, a sphere in front of a ceiling), which
// a per-cell sum counts twice.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/occlusion/disk_regions.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/kernel.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/occlusion/ray_reference.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/occlusion/sub_directions.h"
#include "union_kernel.h"

namespace envlight {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(UnionKernel, SubDirectionsTileTheHemisphere) {
  for (int n : {4, 9, 16, 36, 64}) {
    const SubDirections s = makeSubDirections(makeHemisphereDirections(n));
    ASSERT_EQ(s.x.size(), std::size_t(n * s.perCell));
    // Each has the projected solid angle pi / count: their cosines times solid angles sum to pi.
    double projected = 0.0;
    for (std::size_t j = 0; j < s.x.size(); ++j) projected += 2.0 * kPi * s.yb[j] * s.z[j];
    EXPECT_NEAR(projected, kPi, 1e-4) << n;
    EXPECT_GE(int(s.x.size()), 196) << n;  // about 256 for any cell count
  }
}

// Sum over a fine sphere sampling of capSubCoverage times the sample's solid angle: the
// profile integrates to the occluder's solid angle exactly (2 pi dx per unit of x).
double integratedCoverage(double ya, double yb) {
  const float sa = union_kernel::capSine(float(2.0 * kPi * ya)),
              sb = std::sqrt(float(yb * (2.0 - yb)));
  const int steps = 200000;
  double sum = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double x = -1.0 + 2.0 * (i + 0.5) / steps;  // cos of the angle to the cap's centre
    sum += union_kernel::capSubCoverage(float(x), float(ya), sa, float(yb), sb) *
           (2.0 * kPi * 2.0 / steps);
  }
  return sum;
}

TEST(UnionKernel, CapProfileConservesTheSolidAngle) {
  // Occluders far smaller, comparable and far larger than a sub-direction; up to a hemisphere.
  for (double yb : {1e-3, 1e-2}) {
    for (double ya : {1e-5, 3e-4, 1e-3, 5e-3, 2e-2, 0.1, 0.5, 1.0}) {
      EXPECT_NEAR(integratedCoverage(ya, yb) / (2.0 * kPi * ya), 1.0, 2e-3)
          << "ya " << ya << " yb " << yb;
    }
  }
}

TEST(UnionKernel, CapProfileFollowsTheExactLens) {
  // Against the exact intersection of two caps (kernel.h's capIntersection, the reference
  // the profile replaces): zero where the caps part, the same integral over the sphere,
  // and pointwise a trapezoid for the lens's curve -- off by up to half the plateau where
  // the caps are of equal size (the lens's plateau is a point there), less elsewhere.
  const float b = 0.08f, yb = 1.0f - std::cos(b), sb = std::sin(b);
  const float omegaB = float(2.0 * kPi) * yb;
  for (float a : {0.02f, 0.08f, 0.3f}) {
    const float ya = 1.0f - std::cos(a), sa = std::sin(a);
    double exactIntegral = 0.0, fastIntegral = 0.0, worst = 0.0;
    const float step = 1e-4f;
    for (float g = 0.5f * step; g < a + b + 0.05f; g += step) {
      const float exact = kernel::capIntersection(a, b, g) / omegaB;
      const float fast = union_kernel::capSubCoverage(std::cos(g), ya, sa, yb, sb);
      if (g >= a + b) {
        EXPECT_EQ(fast, 0.0f) << a << " " << g;
      }
      exactIntegral += exact * 2.0 * kPi * std::sin(g) * step;
      fastIntegral += fast * 2.0 * kPi * std::sin(g) * step;
      worst = std::max(worst, double(std::abs(fast - exact)));
    }
    EXPECT_NEAR(fastIntegral / exactIntegral, 1.0, 0.01) << "a " << a;
    EXPECT_LT(worst, a == b ? 0.51 : 0.3) << "a " << a;
  }
}

// A receiver at the origin facing +Y (a tiny disk) below `occluders`.
struct Scene {
  DiskSet disks;
  DiskTree tree;
  DiskRegions regions;
};

// A mesh's disks, their regions and a spatial tree.
Scene sceneOf(const Mesh& m) {
  Scene s;
  std::size_t count = 0;
  const auto weld = weldByPosition(m.positions, &count);
  s.disks = buildDisks(m.positions, m.triangles, weld, count);
  s.regions = buildDiskRegions(m.triangles, weld, count);
  s.tree = buildDiskTree(s.disks, TreeKind::Spatial);
  return s;
}

// The defaults' AO of every receiver, with the exact near field.
std::vector<float> defaultAo(const Scene& s) {
  OcclusionOptions o;
  o.exactNearField = true;
  return computeOcclusion(s.disks, s.tree, makeHemisphereDirections(16), o, &s.regions).ao;
}

Scene receiverUnder(const Mesh& occluders) {
  Mesh m = occluders;
  // The receiver: a tiny triangle at the origin, facing +Y, its own disks' region.
  const std::uint32_t base = std::uint32_t(m.positions.size());
  m.positions.insert(m.positions.end(), {{0, 0, 0}, {1e-4f, 0, 0}, {0, 0, -1e-4f}});
  m.triangles.push_back({base, base + 1, base + 2});
  return sceneOf(m);
}

std::size_t receiverIndex(const Scene& s) {
  for (std::size_t i = 0; i < s.disks.size(); ++i)
    if (glm::length(s.disks.position[i]) == 0.0f) return i;
  ADD_FAILURE() << "no receiver";
  return 0;
}

float ao(const Scene& s, CoverageKernel kernel, CombineMode combine = CombineMode::Sides,
         bool nearField = true) {
  OcclusionOptions o;
  o.kernel = kernel;
  o.combine = combine;
  o.lod = 0.0f;  // every disk: the kernel alone
  o.exactNearField = nearField;
  return computeOcclusion(s.disks, s.tree, makeHemisphereDirections(16), o, &s.regions)
      .ao[receiverIndex(s)];
}

Mesh sphereAt(float radius, glm::vec3 centre, int levels = 3) {
  Mesh m = makeIcosphere(levels, radius);
  for (glm::vec3& p : m.positions) p += centre;
  return m;
}

// AO of a sphere of radius R centred d above the receiver: 1 - (R / d)^2.
float sphereAo(float radius, float d) {
  return 1.0f - (radius / d) * (radius / d);
}

TEST(UnionKernel, ClosedSphereIsCountedOnce) {
  for (float d : {1.5f, 2.5f, 6.0f}) {
    const Scene s = receiverUnder(sphereAt(1.0f, {0, d, 0}));
    EXPECT_NEAR(ao(s, CoverageKernel::Union), sphereAo(1.0f, d), 0.015f) << d;
    EXPECT_NEAR(ao(s, CoverageKernel::Union, CombineMode::Sides, false), sphereAo(1.0f, d), 0.015f)
        << d;
  }
}

TEST(UnionKernel, SphereHiddenBehindANearerSphereAddsNothing) {
  // A sphere of radius 0.5 at height 2 (a cap of 14.5 degrees) hides a sphere of radius
  // 0.6 at height 5 (6.9 degrees) entirely, both inside the zenith cell: the AO is the
  // near sphere's alone, 1 - (0.5 / 2)^2. A per-cell sum (the sub-cell kernel) adds the
  // hidden one's cap, (0.6 / 5)^2 = 0.0144, again.
  Mesh both = sphereAt(0.5f, {0, 2, 0});
  appendMesh(both, sphereAt(0.6f, {0, 0, 0}), {0, 5, 0});
  const Scene s = receiverUnder(both);
  const float expected = sphereAo(0.5f, 2.0f);
  const float unionAo = ao(s, CoverageKernel::Union), subCells = ao(s, CoverageKernel::SubCells);
  EXPECT_NEAR(unionAo, expected, 0.004f);
  EXPECT_NEAR(subCells, expected - 0.0144f, 0.004f);
}

TEST(UnionKernel, SphereInFrontOfACeilingAddsNothing) {
  // A square ceiling of half-side 2 at height 1.5 (facing down), and a sphere inside its
  // silhouette between it and the receiver: the AO is the ceiling's form factor alone,
  // 1 - 4 F_corner with F_corner the point-to-rectangle form factor of a 2 x 2 corner.
  Mesh scene = makePlane(24, 4.0f);
  for (glm::uvec3& t : scene.triangles) std::swap(t.y, t.z);  // face the receiver
  for (glm::vec3& p : scene.positions) p.y += 1.5f;
  appendMesh(scene, sphereAt(0.4f, {0, 0, 0}), {0.3f, 0.8f, 0.2f});
  const Scene s = receiverUnder(scene);
  const double a = 2.0, h = 1.5, q = std::sqrt(a * a + h * h);
  const double corner = (1.0 / (2.0 * kPi)) * 2.0 * (a / q) * std::atan(a / q);
  const float expected = float(1.0 - 4.0 * corner);
  // Measured 0.0196 too dark (without cellOccluded's blend of the summed coverage into
  // nearly covered cells, 0.005): the cells the ceiling covers count the sphere once more
  // where the union alone finds them mostly covered. The sub-cell kernel's sum is darker.
  const float unionAo = ao(s, CoverageKernel::Union), subCells = ao(s, CoverageKernel::SubCells);
  EXPECT_NEAR(unionAo, expected, 0.021f);
  EXPECT_LT(subCells, expected - 0.02f);
  EXPECT_LT(std::abs(unionAo - expected), std::abs(subCells - expected));
}

TEST(UnionKernel, OneDiskIsExactWhicheverWayItFaces) {
  // A disk of radius r at height h: AO = h^2 / (h^2 + r^2) (here 0.5), from below and above.
  for (float facing : {-1.0f, 1.0f}) {
    Scene s;
    s.disks.position = {{0, 0, 0}, {0, 1, 0}};
    s.disks.normal = {{0, 1, 0}, {0, facing, 0}};
    s.disks.area = {1e-6f, float(kPi)};
    s.tree = buildDiskTree(s.disks, TreeKind::Spatial);
    OcclusionOptions o;
    o.lod = 0.0f;
    EXPECT_NEAR(computeOcclusion(s.disks, s.tree, makeHemisphereDirections(16), o).ao[0], 0.5f,
                0.02f)
        << facing;
  }
}

TEST(UnionKernel, FlatPlaneAndConvexMeshOccludeNothing) {
  const Mesh plane = makePlane(20, 2.0f), sphere = makeIcosphere(3, 1.0f);
  for (const Mesh* m : {&plane, &sphere}) {
    float worst = 1.0f;
    for (float v : defaultAo(sceneOf(*m))) worst = std::min(worst, v);
    EXPECT_GT(worst, 0.995f) << (m == &plane ? "plane" : "sphere");
  }
}

// At 64 cells a cell has 4 sub-directions (the 16 x 16 grid of the default 16 cells of 16),
// too few for cellOccluded's blend: a closed room leaked sky, its mean AO 0.019 above the
// default's. Blended in 2 x 2 blocks (union_coverage.glsl's blockCellOccluded), a block is
// one of the 16 cells, so the AO is the default's and each block's mean visibility its
// cell's, to rounding: more directions resolve where the sky is, not how much. With the
// near field too, since its quads cover nothing outside their bounding cones
// (union_coverage.glsl's quadConeCoverage): before, an edge-on quad's soft edges covered a
// band along a great circle as far as each grid's cell cull let it, and the two grids
// read up to 2e-4 of AO apart on 3 of the room's 1459 receivers.
TEST(UnionKernel, SixtyFourCellsSeeTheAoOfSixteen) {
  const Scene s = sceneOf(makeRoom());
  ASSERT_EQ(makeSubDirections(makeHemisphereDirections(64)).blendSide, 2);
  for (bool nearField : {false, true}) {
    OcclusionOptions o;
    o.exactNearField = nearField;
    const OcclusionResult fine =
        computeOcclusion(s.disks, s.tree, makeHemisphereDirections(64), o, &s.regions);
    const OcclusionResult coarse =
        computeOcclusion(s.disks, s.tree, makeHemisphereDirections(16), o, &s.regions);
    double meanDifference = 0.0;
    float worstAo = 0.0f, worstCell = 0.0f, spread = 0.0f;
    for (std::size_t r = 0; r < s.disks.size(); ++r) {
      meanDifference += double(fine.ao[r] - coarse.ao[r]) / double(s.disks.size());
      worstAo = std::max(worstAo, std::abs(fine.ao[r] - coarse.ao[r]));
      for (int k = 0; k < 16; ++k) {
        const int i = 2 * (k % 4), j = 2 * (k / 4);
        float mean = 0.0f;
        for (int c : {j * 8 + i, j * 8 + i + 1, (j + 1) * 8 + i, (j + 1) * 8 + i + 1})
          mean += 0.25f * fine.visibility[r * 64 + std::size_t(c)];
        worstCell =
            std::max(worstCell, std::abs(mean - coarse.visibility[r * 16 + std::size_t(k)]));
      }
      // The cells inside a block still differ: the sky's direction is resolved.
      spread = std::max(spread, std::abs(fine.visibility[r * 64] - fine.visibility[r * 64 + 1]));
    }
    EXPECT_LT(std::abs(meanDifference), 1e-6) << nearField;
    EXPECT_LT(worstAo, 1e-5f) << nearField;
    EXPECT_LT(worstCell, 1e-5f) << nearField;
    EXPECT_GT(spread, 0.1f) << nearField;
  }
}

// Two layers a hair apart, as scans and kit-bashed models have them (a part resting on
// another, a decal over a wall): a patch 1e-6 under a plane, both facing up. The rays'
// origins start off the surface and see the open sky above both (AO 1, the closed form
// for a plane); at the patch's vertices themselves the plane's pieces, 1e-6 above, covered
// the whole hemisphere (AO 0). union_coverage.glsl's receiverLift is what keeps them open.
TEST(UnionKernel, LayersAHairApartSeeTheSkyAsTheRaysDo) {
  Mesh m = makePlane(20, 2.0f);
  const Mesh patch = makePlane(4, 0.4f);
  const std::uint32_t base = std::uint32_t(m.positions.size());
  for (const glm::vec3& p : patch.positions)
    m.positions.push_back(p + glm::vec3(0.05f, -1e-6f, 0.05f));
  for (const glm::uvec3& t : patch.triangles) m.triangles.push_back(t + glm::uvec3(base));
  const Scene s = sceneOf(m);
  ASSERT_EQ(s.disks.size(), m.positions.size());  // nothing welded across the layers
  float worst = 1.0f;
  for (float v : defaultAo(s)) worst = std::min(worst, v);
  EXPECT_GT(worst, 0.995f);
}

// A vertex on the edge where a floor meets a wall (y = 0 facing +y, z = -1 facing +z):
// its normal n leans between them, at angle phiN from +z towards +y, and the part of its
// hemisphere that dives into either face is occluded. Everything lies in lunes about the
// edge, so the cosine-weighted open fraction is that of the lune [a, b] of the open
// quarter [0, 90 deg] within the hemisphere [phiN - 90, phiN + 90]:
//   AO = (sin(b - phiN) - sin(a - phiN)) / 2, 1 / sqrt(2) for phiN = 45 deg.
// Turned outward (a convex edge), nothing is occluded. The bound is the resolution of the
// sub-directions: their 256 centres, point-sampled, put a lune's edges within half a row,
// and read 0.719-0.734 for this lune as the edge turns in the tangent frame. Before the
// receiver saw its own piece it read about 1.
TEST(UnionKernel, CreaseVertexSeesTheWedgesItsNormalDivesInto) {
  for (const bool concave : {true, false}) {
    Mesh m = makePlane(16, 2.0f);
    const Mesh wall = makePlane(16, 2.0f);
    const auto base = std::uint32_t(m.positions.size());
    // Rotated about x: +y to +z (concave, up from the floor) or to -z (convex, down).
    for (const glm::vec3& p : wall.positions)
      m.positions.push_back(concave ? glm::vec3(p.x, 1.0f - p.z, -1.0f)
                                    : glm::vec3(p.x, -1.0f - p.z, -1.0f));
    for (const glm::uvec3& t : wall.triangles)
      m.triangles.push_back(concave ? t + glm::uvec3(base)
                                    : glm::uvec3(t.x, t.z, t.y) + glm::uvec3(base));
    const Scene s = sceneOf(m);
    std::size_t edge = s.disks.size();
    for (std::size_t i = 0; i < s.disks.size(); ++i)
      if (glm::length(s.disks.position[i] - glm::vec3(0.0f, 0.0f, -1.0f)) < 1e-6f) edge = i;
    ASSERT_LT(edge, s.disks.size());
    const float ao = defaultAo(s)[edge];
    if (!concave) {
      EXPECT_GT(ao, 0.99f);
      continue;
    }
    const glm::vec3 n = s.disks.normal[edge];
    ASSERT_NEAR(n.x, 0.0f, 1e-5f);
    const double phiN = std::atan2(double(n.y), double(n.z));
    const double a = std::max(0.0, phiN - kPi / 2), b = std::min(kPi / 2, phiN + kPi / 2);
    const double expected = (std::sin(b - phiN) - std::sin(a - phiN)) / 2.0;
    EXPECT_NEAR(ao, expected, 0.03) << "normal at " << phiN * 180.0 / kPi << " degrees";
  }
}

// A long, thin triangle (400 x 6) 0.5 above the receiver, whose corners are 100 and more
// away: its corners' round disks (radius 11) are far-field specks from there, but their
// pieces of the triangle pass right overhead. With leaves as wide as their pieces reach
// (disks.h's leafRadius) the near field takes them, and the receiver sees what the rays
// see: the sliver covering most of its sky (AO about 0.05 where the disks read about 1).
// The bound is the sub-directions' resolution at the horizon: their lowest ring samples
// 20.4 degrees of elevation, and the sliver's long edges stand at 18.4, so the open band
// below them (the rays' 0.044) is not sampled.
TEST(UnionKernel, ASliverOverheadIsSeenThoughItsCornersAreFar) {
  Mesh sliver;
  sliver.positions = {{-300.0f, 0.5f, -1.5f}, {100.0f, 0.5f, -1.5f}, {-100.0f, 0.5f, 4.5f}};
  sliver.triangles = {{0, 2, 1}};
  const Scene s = receiverUnder(sliver);
  const std::size_t r = receiverIndex(s);
  const float tree = ao(s, CoverageKernel::Union);
  const RayScene rays(sliver.positions, sliver.triangles);
  RayReferenceOptions o;
  o.raysPerCell = 64;
  const float truth = traceVisibility(rays, {s.disks.position[r]}, {s.disks.normal[r]},
                                      makeHemisphereDirections(16), o)
                          .ao[0];
  EXPECT_LT(truth, 0.1f);
  EXPECT_NEAR(tree, truth, 0.05f);
}

// The cell cull keeps every cell a near-field quad covers, however wide it looks: a square
// just over the receiver fills nearly its whole sky, so its corners lie more than 90
// degrees from their mean direction (or sum to nothing), where a cap through them is no
// longer convex and need not hold the quad. Every sample the quad covers must lie in a
// cell the cull reaches (union_coverage.glsl's polygonSpread).
TEST(UnionKernel, QuadsWiderThanAHemisphereReachEveryCellTheyCover) {
  const SubDirections sub = makeSubDirections(makeHemisphereDirections(16));
  int wide = 0, covered = 0;
  for (float h : {1e-3f, 0.01f, 0.05f, 0.2f}) {
    for (float sx : {0.0f, 0.3f, 0.7f, 0.95f}) {
      for (float sy : {0.0f, 0.5f, 0.9f}) {
        // Corners of a square of half-side 1 at height h, offset by (sx, sy), in turn.
        const glm::vec3 a(-1 - sx, -1 - sy, h), b(1 - sx, -1 - sy, h), c(1 - sx, 1 - sy, h),
            d(-1 - sx, 1 - sy, h);
        const union_kernel::QuadView q = union_kernel::viewQuad(a, b, c, d);
        ASSERT_TRUE(q.visible);
        wide += q.cosSpread < 0.0f;
        for (int k = 0; k < sub.cells; ++k) {
          const bool reached =
              union_kernel::coneReaches(glm::dot(q.axis, sub.cellDir[k]), q.cosSpread, q.sinSpread,
                                        sub.cosBound[k], sub.sinBound[k]);
          for (int j = k * sub.perCell; j < (k + 1) * sub.perCell; ++j) {
            const glm::vec3 v(sub.x[j], sub.y[j], sub.z[j]);
            float e = 1.0f;
            for (const glm::vec3& edge : q.edge) e = std::min(e, glm::dot(edge, v));
            const bool inside = union_kernel::quadSubCoverage(e) > 0.0f;
            covered += inside;
            EXPECT_TRUE(reached || !inside)
                << "h " << h << " offset " << sx << ", " << sy << " cell " << k << " sample " << j;
          }
        }
      }
    }
  }
  EXPECT_GT(wide, 0);  // the case this is about occurred
  EXPECT_GT(covered, 0);
}

// The quads of the near field are set up in batches (viewQuads, vectorised across quads):
// every lane must give what that quad gives alone, whatever its neighbours are, and what
// its geometry says -- each edge's plane passes through the receiver and the edge's two
// corners and faces the quad's inside, the winding decides the side, and a quad with a
// corner at the receiver or in a plane through it is not visible.
TEST(UnionKernel, ABatchOfQuadsSetsUpEachAsAloneAndAsItsGeometrySays) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  union_kernel::QuadCorners in;
  glm::vec3 corners[union_kernel::kQuadBatch][4];
  for (int i = 0; i < union_kernel::kQuadBatch; ++i) {
    // A planar convex quad: a square of random size and orientation, away from the receiver.
    const glm::vec3 centre(u(rng), u(rng), 1.5f + u(rng));
    const glm::vec3 s = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
    const glm::vec3 t = glm::normalize(glm::cross(s, glm::vec3(u(rng), u(rng), u(rng))));
    const float h = 0.1f + 0.2f * (u(rng) + 1.0f);
    const glm::vec3 q[4] = {centre - h * s - h * t, centre + h * s - h * t, centre + h * s + h * t,
                            centre - h * s + h * t};
    for (int k = 0; k < 4; ++k) corners[i][k] = q[k];
  }
  corners[3][2] = glm::vec3(0.0f);  // a corner at the receiver
  for (int k = 0; k < 4; ++k)       // a quad in the plane z = 0, through the receiver
    corners[9][k] = glm::vec3(std::cos(1.6f * float(k)), std::sin(1.6f * float(k)), 0.0f) + 0.1f;
  for (int k = 0; k < 4; ++k) corners[9][k].z = 0.0f;
  for (int i = 0; i < union_kernel::kQuadBatch; ++i)
    for (int k = 0; k < 4; ++k) {
      in.x[k][i] = corners[i][k].x;
      in.y[k][i] = corners[i][k].y;
      in.z[k][i] = corners[i][k].z;
    }
  union_kernel::QuadViews views;
  union_kernel::viewQuads(in, union_kernel::kQuadBatch, views);
  int visible = 0;
  for (int i = 0; i < union_kernel::kQuadBatch; ++i) {
    const glm::vec3* c = corners[i];
    const union_kernel::QuadView alone = union_kernel::viewQuad(c[0], c[1], c[2], c[3]);
    const union_kernel::QuadView q = union_kernel::quadView(views, i);
    ASSERT_EQ(q.visible, alone.visible) << "quad " << i;
    if (i == 3 || i == 9) {
      EXPECT_FALSE(q.visible) << "quad " << i;
      continue;
    }
    ASSERT_TRUE(q.visible) << "quad " << i;
    ++visible;
    EXPECT_EQ(q.facing, glm::dot(c[0], glm::cross(c[1] - c[0], c[2] - c[0])) < 0.0f);
    const glm::vec3 inside = 0.25f * (c[0] + c[1] + c[2] + c[3]);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(q.edge[k], alone.edge[k]) << "quad " << i << " edge " << k;
      EXPECT_NEAR(glm::length(q.edge[k]), 1.0f, 1e-5f);
      EXPECT_NEAR(glm::dot(q.edge[k], glm::normalize(c[k])), 0.0f, 1e-5f);
      EXPECT_NEAR(glm::dot(q.edge[k], glm::normalize(c[(k + 1) % 4])), 0.0f, 1e-5f);
      EXPECT_GT(glm::dot(q.edge[k], inside), 0.0f);
      // The bounding cone holds every corner.
      EXPECT_GE(glm::dot(q.axis, glm::normalize(c[k])), q.cosSpread - 1e-5f);
    }
    EXPECT_EQ(q.axis, alone.axis);
    EXPECT_EQ(q.cosSpread, alone.cosSpread);
  }
  EXPECT_EQ(visible, union_kernel::kQuadBatch - 2);
}

TEST(UnionKernel, OtherCombinesAreUsageErrors) {
  const Scene s = receiverUnder(sphereAt(1.0f, {0, 2, 0}));
  EXPECT_NEAR(ao(s, CoverageKernel::Union, CombineMode::SumClamp), sphereAo(1.0f, 2.0f), 0.1f);
  EXPECT_THROW(ao(s, CoverageKernel::Union, CombineMode::Multiplicative), Error);
  EXPECT_EQ(parseCoverageKernel("union"), CoverageKernel::Union);
  EXPECT_EQ(coverageKernelName(CoverageKernel::Union), "union");
}

}  // namespace
}  // namespace envlight
