// Known answers for the Embree ground truth (ray_reference.h): scenes whose visibility is
// exact (a plane, a convex sphere), a receiver under a disk (the cosine-weighted open
// fraction h^2 / (h^2 + r^2)), scale invariance, determinism, convergence and shadow rays.
#include "envlight/occlusion/ray_reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/occlusion/directions.h"
#include "envlight/occlusion/scenes.h"

namespace envlight {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A horizontal disk of radius r at height h, facing down, as a fan of `segments`
// triangles (inscribed in the circle).
Mesh makeDisk(float radius, float height, int segments = 256) {
  Mesh m;
  m.positions.emplace_back(0.0f, height, 0.0f);
  for (int i = 0; i < segments; ++i) {
    const float a = 2.0f * kPi * float(i) / float(segments);
    m.positions.emplace_back(radius * std::cos(a), height, radius * std::sin(a));
  }
  for (int i = 0; i < segments; ++i) {
    m.triangles.emplace_back(0u, unsigned(1 + (i + 1) % segments), unsigned(1 + i));
  }
  m.normals.assign(m.positions.size(), glm::vec3(0.0f, -1.0f, 0.0f));
  return m;
}

RayReferenceOptions optionsWith(int raysPerCell, std::uint32_t seed = 1) {
  RayReferenceOptions o;
  o.raysPerCell = raysPerCell;
  o.seed = seed;
  return o;
}

double mean(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

double rmsDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += double(a[i] - b[i]) * double(a[i] - b[i]);
  return std::sqrt(s / double(a.size()));
}

double maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, double(std::abs(a[i] - b[i])));
  return m;
}

std::size_t countBelow(const std::vector<float>& v, float threshold) {
  return std::size_t(std::count_if(v.begin(), v.end(), [&](float x) { return x < threshold; }));
}

// --- Exactly unoccluded scenes --------------------------------------------------------

// Nothing lies above a plane or outside a convex mesh, and every ray starts above the
// receiver's tangent plane (a supporting plane), so every ray escapes: exactly 1.
void expectUnoccluded(const Mesh& mesh) {
  const RayScene scene(mesh.positions, mesh.triangles);
  const HemisphereDirections dirs = makeHemisphereDirections(16);
  const RayReferenceResult r =
      traceVisibility(scene, mesh.positions, mesh.normals, dirs, optionsWith(16));
  ASSERT_EQ(r.visibility.size(), mesh.positions.size() * 16);
  ASSERT_EQ(r.ao.size(), mesh.positions.size());
  EXPECT_EQ(r.rays, mesh.positions.size() * 16 * 16);
  EXPECT_EQ(countBelow(r.visibility, 1.0f), 0u) << mesh.name;
  EXPECT_GE(*std::min_element(r.ao.begin(), r.ao.end()), 0.999f) << mesh.name;
}

TEST(RayReference, PlaneIsUnoccluded) {
  expectUnoccluded(makePlane(16, 4.0f));
}

TEST(RayReference, ConvexIcosphereIsUnoccluded) {
  expectUnoccluded(makeIcosphere(3));
}

// --- Exactly occluded --------------------------------------------------------------

// Every ray from inside a closed cube meets a wall, from its corners too, where the walls
// lie a third of the way round the normal: a receiver's rays begin past its own offset
// only by a share of it (ray_reference.h's kRayStartShare), so they cannot skip the walls
// beside it (rays that started the whole offset out read AO 0.18 there).
TEST(RayReference, TheCornersInsideAClosedCubeSeeNothing) {
  std::vector<glm::vec3> corners, normals;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
    normals.push_back(-glm::normalize(corners.back()));
  }
  // Two triangles per face; which way they wind does not matter to a ray.
  const std::vector<glm::uvec3> triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5},
                                             {0, 4, 5}, {0, 5, 1}, {2, 3, 7}, {2, 7, 6},
                                             {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  const RayScene scene(corners, triangles);
  const RayReferenceResult r =
      traceVisibility(scene, corners, normals, makeHemisphereDirections(16), optionsWith(16));
  for (std::size_t i = 0; i < corners.size(); ++i) EXPECT_EQ(r.ao[i], 0.0f) << "corner " << i;
}

TEST(RayReference, EmptySceneOccludesNothing) {
  // Zero triangles are legal: Embree commits an empty scene.
  const Mesh plane = makePlane(4, 1.0f);
  const RayScene scene({}, {});
  EXPECT_EQ(scene.triangleCount(), 0u);
  EXPECT_EQ(scene.boundingRadius(), 0.0f);
  const RayReferenceResult r = traceVisibility(scene, plane.positions, plane.normals,
                                               makeHemisphereDirections(4), optionsWith(4));
  EXPECT_EQ(countBelow(r.visibility, 1.0f), 0u);
}

// --- A receiver under a disk ----------------------------------------------------------

// The unit disk under the concentric map: cell k covers p = 2u - 1 in a square, and its
// directions have sin(theta) = max(|p.x|, |p.y|). Range of that over the cell:
std::pair<float, float> cellSinThetaRange(int k, int side) {
  const int i = k % side, j = k / side;
  auto range = [&](int c) {
    const float lo = 2.0f * float(c) / float(side) - 1.0f;
    const float hi = 2.0f * float(c + 1) / float(side) - 1.0f;
    const float minAbs = lo <= 0.0f && hi >= 0.0f ? 0.0f : std::min(std::abs(lo), std::abs(hi));
    return std::pair(minAbs, std::max(std::abs(lo), std::abs(hi)));
  };
  const auto [xMin, xMax] = range(i);
  const auto [yMin, yMax] = range(j);
  return {std::max(xMin, yMin), std::max(xMax, yMax)};
}

TEST(RayReference, DiskAboveReceiverMatchesFormFactor) {
  // A receiver facing a disk of radius r at height h sees it within theta < atan(r / h):
  // the cosine-weighted occluded fraction is sin^2 of that, so AO = h^2 / (h^2 + r^2).
  // Tolerance: 2% relative covers the 256-gon (inscribed: 1.5e-4 less area) and the
  // stratified estimate (64 cells x 256 rays; the error is in the ~100 cells the rim
  // crosses, each off by at most a few rays in 256).
  constexpr double kRelativeTolerance = 0.02;
  const int segments = 256;
  const HemisphereDirections dirs = makeHemisphereDirections(64);
  const std::vector<glm::vec3> position{glm::vec3(0.0f)}, normal{glm::vec3(0.0f, 1.0f, 0.0f)};
  const std::pair<float, float> cases[] = {{1.0f, 1.0f}, {1.0f, 2.0f}, {2.0f, 1.0f}, {1.0f, 3.0f}};
  int totalHits = 0, totalMisses = 0;
  for (const auto& [h, r] : cases) {
    const Mesh disk = makeDisk(r, h, segments);
    const RayScene scene(disk.positions, disk.triangles);
    const RayReferenceResult res = traceVisibility(scene, position, normal, dirs, optionsWith(256));
    const double expected = double(h * h) / double(h * h + r * r);
    EXPECT_NEAR(res.ao[0], expected, kRelativeTolerance * expected) << "h " << h << " r " << r;

    // Cells whose whole cone is inside the inscribed polygon's disk see 0; cells whose
    // whole cone is outside the circumscribed circle see 1 (margin: float rounding).
    constexpr float kMargin = 1e-4f;
    const float inner = r * std::cos(kPi / float(segments));
    const float sinHit = inner / std::sqrt(h * h + inner * inner);
    const float sinMiss = r / std::sqrt(h * h + r * r);
    int hits = 0, misses = 0;
    for (int k = 0; k < dirs.count; ++k) {
      const auto [lo, hi] = cellSinThetaRange(k, dirs.side);
      if (hi < sinHit - kMargin) {
        EXPECT_EQ(res.visibility[k], 0.0f) << "cell " << k << " h " << h << " r " << r;
        ++hits;
      } else if (lo > sinMiss + kMargin) {
        EXPECT_EQ(res.visibility[k], 1.0f) << "cell " << k << " h " << h << " r " << r;
        ++misses;
      }
    }
    // (With h = 1, r = 2 the rim is at sin 0.89: no 8 x 8 cell lies wholly outside.)
    EXPECT_GT(hits + misses, 0) << "h " << h << " r " << r;
    totalHits += hits;
    totalMisses += misses;
  }
  EXPECT_GT(totalHits, 0);
  EXPECT_GT(totalMisses, 0);
}

TEST(RayReference, OccludedHonoursTheRaySegment) {
  const Mesh disk = makeDisk(1.0f, 1.0f, 16);
  const RayScene scene(disk.positions, disk.triangles);
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(scene.occluded(glm::vec3(0.0f), up, 0.0f, inf));
  EXPECT_TRUE(scene.occluded(glm::vec3(0.0f), up, 0.0f, 1.5f));
  EXPECT_FALSE(scene.occluded(glm::vec3(0.0f), up, 0.0f, 0.5f));             // ends before the disk
  EXPECT_FALSE(scene.occluded(glm::vec3(0.0f), up, 1.5f, inf));              // starts beyond it
  EXPECT_FALSE(scene.occluded(glm::vec3(0.0f), -up, 0.0f, inf));             // points away
  EXPECT_TRUE(scene.occluded(glm::vec3(0.0f, 2.0f, 0.0f), -up, 0.0f, inf));  // back side
  EXPECT_FALSE(scene.occluded(glm::vec3(2.0f, 0.0f, 0.0f), up, 0.0f, inf));  // beside it
}

TEST(RayReference, MovedSceneStillTraces) {
  const Mesh disk = makeDisk(1.0f, 1.0f, 16);
  RayScene a(disk.positions, disk.triangles);
  RayScene b(std::move(a));
  EXPECT_TRUE(b.occluded(glm::vec3(0.0f), glm::vec3(0, 1, 0), 0.0f, 10.0f));
  RayScene c({}, {});
  c = std::move(b);
  EXPECT_TRUE(c.occluded(glm::vec3(0.0f), glm::vec3(0, 1, 0), 0.0f, 10.0f));
  EXPECT_EQ(c.triangleCount(), 16u);
}

// --- Scale, seeds, convergence on the torus -------------------------------------------

TEST(RayReference, UniformScalingDoesNotChangeAo) {
  // The origin offset and tnear scale with the mesh, and the directions do not depend on
  // it, so the same rays are traced: only rays grazing an edge could flip, within the
  // rounding of the scaled positions.
  constexpr double kMeanTolerance = 1e-4;
  const Mesh torus = makeTorus();
  const HemisphereDirections dirs = makeHemisphereDirections(16);
  const RayReferenceOptions options = optionsWith(16, 7);
  const RayScene base(torus.positions, torus.triangles);
  const RayReferenceResult ref =
      traceVisibility(base, torus.positions, torus.normals, dirs, options);
  EXPECT_LT(mean(ref.ao), 0.99);  // the torus does occlude itself
  for (const float scale : {1e-3f, 1e3f}) {
    std::vector<glm::vec3> scaled = torus.positions;
    for (glm::vec3& p : scaled) p *= scale;
    const RayScene scene(scaled, torus.triangles);
    const RayReferenceResult r = traceVisibility(scene, scaled, torus.normals, dirs, options);
    double meanAbs = 0.0;
    for (std::size_t i = 0; i < r.ao.size(); ++i) meanAbs += std::abs(double(r.ao[i] - ref.ao[i]));
    meanAbs /= double(r.ao.size());
    EXPECT_LT(meanAbs, kMeanTolerance) << "scale " << scale;
  }
}

TEST(RayReference, SeedsAreDeterministic) {
  // Different seeds: independent estimates of the same AO. 16 cells x 64 stratified rays
  // per vertex; observed: 0.003 rms, 0.016 at worst over the 1320 vertices, 1e-4 in the
  // mean. The bounds leave a factor of ~3 for other platforms' rounding.
  constexpr double kMeanTolerance = 0.002;
  constexpr double kMaxTolerance = 0.05;
  const Mesh torus = makeTorus();
  const HemisphereDirections dirs = makeHemisphereDirections(16);
  const RayScene scene(torus.positions, torus.triangles);
  const RayReferenceResult a =
      traceVisibility(scene, torus.positions, torus.normals, dirs, optionsWith(64, 1));
  const RayReferenceResult b =
      traceVisibility(scene, torus.positions, torus.normals, dirs, optionsWith(64, 1));
  const RayReferenceResult c =
      traceVisibility(scene, torus.positions, torus.normals, dirs, optionsWith(64, 2));
  EXPECT_EQ(a.visibility, b.visibility);
  EXPECT_EQ(a.ao, b.ao);
  EXPECT_NE(a.visibility, c.visibility);
  EXPECT_NEAR(mean(a.ao), mean(c.ao), kMeanTolerance);
  EXPECT_LT(maxDifference(a.ao, c.ao), kMaxTolerance);
}

TEST(RayReference, ConvergesWithRaysPerCell) {
  // Successive estimates with S = 16, 64, 256 (different seeds): with an error ~ S^-1/2,
  // rms(AO16 - AO64) / rms(AO64 - AO256) = sqrt(1/16 + 1/64) / sqrt(1/64 + 1/256) = 2;
  // stratification makes it larger (observed 2.9, an error ~ S^-0.77). Require 1.5.
  constexpr double kMinRatio = 1.5;
  const Mesh torus = makeTorus();
  const HemisphereDirections dirs = makeHemisphereDirections(16);
  const RayScene scene(torus.positions, torus.triangles);
  std::vector<std::vector<float>> ao;
  for (const int s : {16, 64, 256}) {
    ao.push_back(traceVisibility(scene, torus.positions, torus.normals, dirs,
                                 optionsWith(s, std::uint32_t(s)))
                     .ao);
  }
  const double d1 = rmsDifference(ao[0], ao[1]), d2 = rmsDifference(ao[1], ao[2]);
  EXPECT_GT(d2, 0.0);
  EXPECT_GT(d1 / d2, kMinRatio) << "d1 " << d1 << " d2 " << d2;
}

// --- Shadow rays towards lights -------------------------------------------------------

struct SphereOverPlane {
  Mesh plane = makePlane(24, 6.0f);
  Mesh all;
  SphereOverPlane() {
    all = plane;
    appendMesh(all, makeIcosphere(3, 0.5f), glm::vec3(0.0f, 1.5f, 0.0f));
  }
  float horizontalDistance(std::size_t i) const {
    return std::hypot(plane.positions[i].x, plane.positions[i].z);
  }
};

TEST(RayReference, DirectionalLightCastsTheSphereShadow) {
  const SphereOverPlane s;
  const RayScene scene(s.all.positions, s.all.triangles);
  sh::Light light;  // directional, from +Y
  const std::vector<float> v = traceLightVisibility(scene, s.plane.positions, s.plane.normals,
                                                    light, 16, RayReferenceOptions{});
  ASSERT_EQ(v.size(), s.plane.positions.size());
  int shadowed = 0, lit = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const float d = s.horizontalDistance(i);
    // The icosphere's silhouette lies between 0.49 and 0.5 (level 3 is within 1%).
    if (d < 0.45f) {
      EXPECT_EQ(v[i], 0.0f) << i;
      ++shadowed;
    } else if (d > 0.55f) {
      EXPECT_EQ(v[i], 1.0f) << i;
      ++lit;
    }
  }
  EXPECT_GT(shadowed, 0);
  EXPECT_GT(lit, 0);
}

TEST(RayReference, DistantSphereLightHasAPenumbra) {
  // A cap of angular radius 0.1 rad from +Y: the sphere (angular radius asin(1/3) = 0.34
  // from the point below it) hides all of it there; far away everything is lit; the
  // penumbra in between is partial.
  const SphereOverPlane s;
  const RayScene scene(s.all.positions, s.all.triangles);
  sh::Light light;
  light.type = sh::LightType::Sphere;
  light.angularRadius = 0.1;
  const std::vector<float> v = traceLightVisibility(scene, s.plane.positions, s.plane.normals,
                                                    light, 64, RayReferenceOptions{});
  int partial = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const float d = s.horizontalDistance(i);
    if (d < 0.2f) {
      EXPECT_EQ(v[i], 0.0f) << i;
    }
    if (d > 1.0f) {
      EXPECT_EQ(v[i], 1.0f) << i;
    }
    if (v[i] > 0.0f && v[i] < 1.0f) ++partial;
  }
  EXPECT_GT(partial, 0);
}

TEST(RayReference, PositionedLightsStopAtTheLight) {
  const SphereOverPlane s;
  const RayScene scene(s.all.positions, s.all.triangles);
  const RayReferenceOptions options;
  sh::Light point;
  point.type = sh::LightType::Point;
  point.positioned = true;

  // Above the sphere: the vertex under it is in shadow.
  point.position = glm::dvec3(0.0, 3.0, 0.0);
  const std::vector<float> above =
      traceLightVisibility(scene, s.plane.positions, s.plane.normals, point, 1, options);
  for (std::size_t i = 0; i < above.size(); ++i) {
    if (s.horizontalDistance(i) < 0.3f) {
      EXPECT_EQ(above[i], 0.0f) << i;
    }
  }

  // Between the plane and the sphere: the sphere is beyond the light and shadows nothing
  // (an infinite shadow ray from the vertex under it would hit the sphere).
  point.position = glm::dvec3(0.0, 0.8, 0.0);
  EXPECT_TRUE(scene.occluded(glm::vec3(0.0f, 1e-3f, 0.0f), glm::vec3(0, 1, 0), 0.0f,
                             std::numeric_limits<float>::infinity()));
  const std::vector<float> below =
      traceLightVisibility(scene, s.plane.positions, s.plane.normals, point, 1, options);
  EXPECT_EQ(countBelow(below, 1.0f), 0u);

  // The same for a positioned sphere light (rays end on its near surface).
  sh::Light sphere = point;
  sphere.type = sh::LightType::Sphere;
  sphere.radius = 0.1;
  const std::vector<float> sphereBelow =
      traceLightVisibility(scene, s.plane.positions, s.plane.normals, sphere, 16, options);
  EXPECT_EQ(countBelow(sphereBelow, 1.0f), 0u);

  // A spot light there pointing up reaches no receiver: 0 everywhere.
  sh::Light spot = point;
  spot.type = sh::LightType::Spot;
  spot.spotAxis = glm::dvec3(0.0, 1.0, 0.0);
  spot.coneAngle = 0.5;
  const std::vector<float> away =
      traceLightVisibility(scene, s.plane.positions, s.plane.normals, spot, 1, options);
  EXPECT_EQ(*std::max_element(away.begin(), away.end()), 0.0f);
}

// --- Errors ---------------------------------------------------------------------------

TEST(RayReference, ErrorsAreReported) {
  const Mesh disk = makeDisk(1.0f, 1.0f, 8);
  // Embree itself: an unparsable device configuration fails rtcNewDevice.
  try {
    RayScene bad(disk.positions, disk.triangles, "threads=abc");
    FAIL() << "expected Error(Runtime)";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Runtime);
    EXPECT_EQ(e.subject(), "Embree");
  }
  // Ours: indices Embree would read out of bounds.
  std::vector<glm::uvec3> badTriangles = disk.triangles;
  badTriangles.back().z = unsigned(disk.positions.size());
  EXPECT_THROW(RayScene(disk.positions, badTriangles), Error);

  const RayScene scene(disk.positions, disk.triangles);
  const HemisphereDirections dirs = makeHemisphereDirections(4);
  const std::vector<glm::vec3> p{glm::vec3(0.0f)}, n{glm::vec3(0, 1, 0)};
  EXPECT_THROW(traceVisibility(scene, p, {}, dirs, RayReferenceOptions{}), Error);
  EXPECT_THROW(traceVisibility(scene, p, n, dirs, optionsWith(0)), Error);
  EXPECT_THROW(traceVisibility(scene, p, n, HemisphereDirections{}, RayReferenceOptions{}), Error);
  sh::Light sky;
  sky.type = sh::LightType::Hemisphere;
  try {
    traceLightVisibility(scene, p, n, sky, 16, RayReferenceOptions{});
    FAIL() << "expected Error(Usage)";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
  }
  EXPECT_THROW(traceLightVisibility(scene, p, n, sh::Light{}, 0, RayReferenceOptions{}), Error);
}

}  // namespace
}  // namespace envlight
