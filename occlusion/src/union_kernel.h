// The union kernel on the CPU (docs/design.md, "The union kernel"; sub_directions.h):
// occluders mark the sub-directions they cover in per-receiver accumulators, one for the
// occluders facing the receiver and one for those facing away (the `sides` combine, per
// sub-direction), and a sub-direction's coverage saturates at 1 when it is resolved.
//   - A far occluder (a disk or a tree node) is a cap of kernel.h's solid angle about its
//     direction, spread over the sub-directions by capSubCoverage (union_coverage.glsl,
//     shared with the GPU): fractional, and conserving the cap's solid angle.
//   - A near leaf (within OcclusionOptions::nearFieldRadii of its disk radius, with the
//     mesh's regions at hand) is the piece of mesh it stands for (disk_regions.h), one
//     convex quad per incident triangle, rasterised exactly: a sub-direction is covered
//     when its centre lies inside the quad's spherical polygon (four edge planes through
//     the receiver). Overlapping pieces of different surfaces saturate instead of adding.
// Loops over sub-directions are branch-free over structure-of-arrays data, so the
// compiler vectorises them. occlusion/shaders/occlusion_union.comp.glsl is the GPU twin.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace envlight::union_kernel {

using glm::clamp;
using glm::dot;
using glm::max;
using glm::min;
using glm::vec3;
#define ENVLIGHT_FN inline
#include "union_coverage.glsl"
#undef ENVLIGHT_FN

// A run of sample directions in one frame, structure of arrays (sub_directions.h's fields).
struct SampleSpan {
  const float* x;
  const float* y;
  const float* z;
  const float* yb;
  const float* sb;
  int count;
};

// acc[j] += weight * (coverage of sample j by the cap about w of 1 - cos a = ya, sin a = sa).
inline void splatCap(const SampleSpan& s, float* __restrict acc, const vec3& w, float ya, float sa,
                     float weight) {
  for (int j = 0; j < s.count; ++j) {
    const float x = w.x * s.x[j] + w.y * s.y[j] + w.z * s.z[j];
    acc[j] += weight * capSubCoverage(x, ya, sa, s.yb[j], s.sb[j]);
  }
}

// A convex planar quad seen from the receiver (its corners relative to the receiver, in
// the samples' frame): the inward normals of the four planes through the receiver and an
// edge, a bounding cone for the cull, and which side it shows.
struct QuadView {
  vec3 edge[4];
  vec3 axis{0.0f};
  float cosSpread = 1.0f, sinSpread = 0.0f;
  bool facing = true;
  bool visible = false;
};

// Corners a, b, c, d in order around the quad. A quad in a plane through the receiver is
// seen edge-on and covers nothing (a receiver's own triangles; near_field.h's rule).
inline QuadView viewQuad(const vec3& a, const vec3& b, const vec3& c, const vec3& d) {
  QuadView q;
  const float la = glm::length(a), lb = glm::length(b), lc = glm::length(c), ld = glm::length(d);
  if (!(la > 0.0f && lb > 0.0f && lc > 0.0f && ld > 0.0f)) return q;
  const float det = dot(a, glm::cross(b, c));
  if (!(std::abs(det) > 1e-6f * la * lb * lc)) return q;
  // det(a, b, c) < 0: the receiver is on the side the quad's winding faces (its front).
  q.facing = det < 0.0f;
  const float sign = det < 0.0f ? -1.0f : 1.0f;
  // Unit normals: quadSubCoverage reads distances to the planes.
  q.edge[0] = sign * glm::normalize(glm::cross(a, b));
  q.edge[1] = sign * glm::normalize(glm::cross(b, c));
  q.edge[2] = sign * glm::normalize(glm::cross(c, d));
  q.edge[3] = sign * glm::normalize(glm::cross(d, a));
  const vec3 ua = a / la, ub = b / lb, uc = c / lc, ud = d / ld;
  const vec3 sum = ua + ub + uc + ud;
  const float ls = glm::length(sum);
  q.axis = ls > 0.0f ? sum / ls : vec3(0.0f, 0.0f, 1.0f);
  const float leastCos =
      ls > 0.0f ? std::min({dot(q.axis, ua), dot(q.axis, ub), dot(q.axis, uc), dot(q.axis, ud)})
                : 1.0f;
  q.cosSpread = polygonSpread(ls, leastCos);
  q.sinSpread = std::sqrt(std::max(0.0f, 1.0f - q.cosSpread * q.cosSpread));
  q.visible = true;
  return q;
}

// acc[j] += weight where sample j lies inside the quad (quadSubCoverage's soft edge).
inline void rasterQuad(const SampleSpan& s, float* __restrict acc, const QuadView& q,
                       float weight) {
  const vec3 e0 = q.edge[0], e1 = q.edge[1], e2 = q.edge[2], e3 = q.edge[3];
  for (int j = 0; j < s.count; ++j) {
    const float x = s.x[j], y = s.y[j], z = s.z[j];
    const float d =
        std::min(std::min(e0.x * x + e0.y * y + e0.z * z, e1.x * x + e1.y * y + e1.z * z),
                 std::min(e2.x * x + e2.y * y + e2.z * z, e3.x * x + e3.y * y + e3.z * z));
    acc[j] += weight * quadSubCoverage(d);
  }
}

// The occluded fraction of a run of samples: cellOccluded of the mean of min(1, max(front,
// back)) (sides; sum: min(1, front + back), `back` all zero) and of the larger side's mean.
inline float occludedFraction(const float* front, const float* back, int count, bool sides) {
  float sum = 0.0f, frontSum = 0.0f, backSum = 0.0f;
  for (int j = 0; j < count; ++j) {
    sum += std::min(1.0f, sides ? std::max(front[j], back[j]) : front[j] + back[j]);
    frontSum += front[j];
    backSum += back[j];
  }
  const float n = float(count);
  return cellOccluded(sum / n, sides ? std::max(frontSum, backSum) / n : (frontSum + backSum) / n);
}

}  // namespace envlight::union_kernel
