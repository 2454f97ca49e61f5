// Exact near field for the occlusion kernel (OcclusionOptions::exactNearField); the CPU
// reference that occlusion/shaders/occlusion.comp.glsl follows line for line.
//
// kernel.h's disk view is exact only for a receiver on the disk's axis. Close to an
// occluder it fails two ways the ray reference shows (docs/results.md; shapes and
// sydney): round disks leave gaps between them that the mesh does not have (a receiver a
// few hundredths above the ground, between ground vertices, sees the ground's disks at
// grazing angles and almost nothing of the ground: visibility 0.9 where rays give 0), and
// on a coarse mesh the neighbours' disks rise above the receiver's tangent plane where
// their triangles do not (over-occlusion). Within `nearFieldRadii` disk radii of an
// occluder this view replaces the disk by the piece of the mesh it stands for
// (disk_regions.h), clipped at the receiver's tangent plane, and takes
//   - its solid angle exactly, per triangle by Van Oosterom & Strackee (1983, "The solid
//     angle of a plane triangle", IEEE Trans. Biomed. Eng. 30(2)):
//       tan(Omega / 2) = |a . (b x c)| / (|a||b||c| + (a . b)|c| + (a . c)|b| + (b . c)|a|);
//   - its direction as the mean direction over that solid angle, the integral of w dOmega,
//     which for a polygon is (1/2) sum over edges of theta_e u_e (Arvo 1995, "Applications
//     of irradiance tensors to the simulation of non-Lambertian phenomena", SIGGRAPH:
//     theta_e the angle the edge subtends, u_e the unit normal of the plane through the
//     receiver and the edge).
// The piece is then a cap of that solid angle about that direction and the cell coverage
// is kernel.h's step 3 unchanged. Triangles incident to the receiver are seen edge-on and
// contribute nothing, as for a real mesh. Between (nearFieldRadii - 1) and nearFieldRadii
// radii the two views blend linearly so the occlusion does not jump under animation.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "envlight/occlusion/disk_regions.h"
#include "envlight/occlusion/disks.h"
#include "envlight/occlusion/kernel.h"

namespace envlight::near_field {

// Solid angle of the triangle with corners a, b, c (relative to the receiver), in [0, 2 pi].
// A triangle in a plane through the receiver is seen edge-on: 0, even where the receiver
// lies inside it (the formula's 0 / negative limit there is 2 pi, one side's limit). So a
// wall vertex standing on the ground, or a receiver's own triangles, occlude nothing, as
// for the ray reference, whose rays start on that plane.
inline float triangleSolidAngle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const float la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
  const float triple = std::abs(glm::dot(a, glm::cross(b, c)));
  if (!(triple > 1e-6f * la * lb * lc)) return 0.0f;
  const float den = la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
  return 2.0f * std::atan2(triple, den);
}

// The integral of w dOmega over the triangle (Arvo 1995), oriented towards it; 0 where
// triangleSolidAngle sees it edge-on (by the same test): there the edge terms cancel to
// rounding noise, whose direction would otherwise be a piece's whole direction when all
// its triangles are edge-on (a neighbour in the receiver's plane) and so differ between
// CPU and GPU.
inline glm::vec3 triangleMeanVector(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const float triple = std::abs(glm::dot(a, glm::cross(b, c)));
  if (!(triple > 1e-6f * glm::length(a) * glm::length(b) * glm::length(c))) return glm::vec3(0.0f);
  const glm::vec3 q[3] = {a, b, c};
  glm::vec3 sum(0.0f);
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 x = glm::normalize(q[i]), y = glm::normalize(q[(i + 1) % 3]);
    const glm::vec3 cr = glm::cross(x, y);
    const float s = glm::length(cr);
    if (!(s > 0.0f)) continue;
    sum += (std::atan2(s, glm::dot(x, y)) / s) * cr;  // theta_e u_e
  }
  sum *= 0.5f;
  // Both windings give the same vector up to sign; the triangle's own centroid direction
  // lies inside it (a triangle subtends less than a hemisphere), so it fixes the sign.
  return glm::dot(sum, a + b + c) < 0.0f ? -sum : sum;
}

struct Subtended {
  float omega = 0.0f;
  glm::vec3 mean{0.0f};  // integral of w dOmega
};

// The part of triangle (a, b, c) (relative to the receiver) above the tangent plane
// dot(x, n) > 0, clipped exactly (Sutherland-Hodgman against one plane: at most a quad).
inline void addClippedTriangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                               const glm::vec3& n, Subtended& out) {
  const glm::vec3 in[3] = {a, b, c};
  glm::vec3 poly[4];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 &x = in[i], &y = in[(i + 1) % 3];
    const float hx = glm::dot(x, n), hy = glm::dot(y, n);
    if (hx > 0.0f) poly[count++] = x;
    if ((hx > 0.0f) != (hy > 0.0f)) poly[count++] = x + (hx / (hx - hy)) * (y - x);
  }
  for (int i = 1; i + 1 < count; ++i) {
    out.omega += triangleSolidAngle(poly[0], poly[i], poly[i + 1]);
    out.mean += triangleMeanVector(poly[0], poly[i], poly[i + 1]);
  }
}

// What receiver (p, n) sees of the region of disk `d` (disk_regions.h), exactly.
inline Subtended subtendedRegion(const glm::vec3& p, const glm::vec3& n, const DiskSet& disks,
                                 const DiskRegions& regions, std::size_t d) {
  Subtended s;
  const glm::vec3 c = disks.position[d] - p;
  for (std::uint32_t i = regions.offset[d]; i < regions.offset[d + 1]; ++i) {
    const glm::vec3 a = disks.position[regions.others[i].x] - p,
                    b = disks.position[regions.others[i].y] - p;
    const glm::vec3 ma = 0.5f * (c + a), mb = 0.5f * (c + b), g = (c + a + b) / 3.0f;
    addClippedTriangle(c, ma, g, n, s);
    addClippedTriangle(c, g, mb, n, s);
  }
  return s;
}

// The view of occluding disk `d` from receiver (p, n): exact within `radii` - 1 disk radii,
// kernel::viewDisk beyond `radii`, blended between.
// (`bunnell`: kernel::viewDisk's, for the disk view beyond the reach.)
inline kernel::DiskView viewDiskNearField(const glm::vec3& p, const glm::vec3& n,
                                          const DiskSet& disks, const DiskRegions& regions,
                                          std::size_t d, float radii, bool bunnell = false) {
  const glm::vec3 c = disks.position[d], m = disks.normal[d];
  const float area = disks.area[d];
  const float r = std::sqrt(area / kernel::kPi), dist = glm::length(c - p);
  if (!(dist < radii * r)) return kernel::viewDisk(p, n, c, m, area, bunnell);
  const Subtended exact = subtendedRegion(p, n, disks, regions, d);
  float omega = exact.omega;
  glm::vec3 dir = exact.mean;
  const float t = std::clamp(dist / r - (radii - 1.0f), 0.0f, 1.0f);  // 0: exact, 1: disk
  if (t > 0.0f) {
    const kernel::DiskView far = kernel::viewDisk(p, n, c, m, area, bunnell);
    const float farOmega = far.visible ? kernel::capSolidAngle(far.capRadius) : 0.0f;
    omega = (1.0f - t) * omega + t * farOmega;
    const float exactLength = glm::length(dir);
    const glm::vec3 exactDir = exactLength > 0.0f ? dir / exactLength : far.direction;
    dir = (1.0f - t) * exactDir + t * far.direction;
  }
  kernel::DiskView view;
  const float len = glm::length(dir);
  if (!(omega > 0.0f) || !(len > 0.0f)) return view;
  view.direction = dir / len;
  view.capRadius = kernel::capRadius(omega);
  view.visible = true;
  return view;
}

}  // namespace envlight::near_field
