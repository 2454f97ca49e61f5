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

// A batch of quads for viewQuads: corners a, b, c, d (index 0-3) relative to the receiver,
// in the samples' frame, structure of arrays.
constexpr int kQuadBatch = 16;
struct QuadCorners {
  float x[4][kQuadBatch], y[4][kQuadBatch], z[4][kQuadBatch];
};
// viewQuad's results for a batch, structure of arrays.
struct QuadViews {
  float ex[4][kQuadBatch], ey[4][kQuadBatch], ez[4][kQuadBatch];
  float axisX[kQuadBatch], axisY[kQuadBatch], axisZ[kQuadBatch];
  float cosSpread[kQuadBatch], sinSpread[kQuadBatch];
  int facing[kQuadBatch], visible[kQuadBatch];
};

// viewQuad for quads [0, n) of a batch, in one loop that the compiler vectorises across
// quads: no branch, only selections (quads set up one at a time spent 16 % of a scan's
// frame in scalar square roots and divisions; docs/design.md, "Cost").
// Corners in order around the quad. A quad in a plane through the receiver is seen edge-on
// and covers nothing (a receiver's own triangles; near_field.h's rule).
inline void viewQuads(const QuadCorners& in, int n, QuadViews& out) {
  for (int i = 0; i < n; ++i) {
    float l[4], ux[4], uy[4], uz[4];
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) {
      const float x = in.x[k][i], y = in.y[k][i], z = in.z[k][i];
      l[k] = std::sqrt(x * x + y * y + z * z);
      ux[k] = x / l[k];
      uy[k] = y / l[k];
      uz[k] = z / l[k];
    }
    // det(a, b, c) = a . (b x c) < 0: the receiver is on the side the quad's winding faces.
    const float bcx = in.y[1][i] * in.z[2][i] - in.z[1][i] * in.y[2][i];
    const float bcy = in.z[1][i] * in.x[2][i] - in.x[1][i] * in.z[2][i];
    const float bcz = in.x[1][i] * in.y[2][i] - in.y[1][i] * in.x[2][i];
    const float det = in.x[0][i] * bcx + in.y[0][i] * bcy + in.z[0][i] * bcz;
    const bool lengths = (l[0] > 0.0f) & (l[1] > 0.0f) & (l[2] > 0.0f) & (l[3] > 0.0f);
    out.visible[i] = lengths & (std::abs(det) > 1e-6f * l[0] * l[1] * l[2]);
    out.facing[i] = det < 0.0f;
    const float sign = det < 0.0f ? -1.0f : 1.0f;
    // The edges' planes through the receiver, unit inward normals: quadSubCoverage reads
    // distances to them.
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) {
      const int m = (k + 1) & 3;
      const float cx = in.y[k][i] * in.z[m][i] - in.z[k][i] * in.y[m][i];
      const float cy = in.z[k][i] * in.x[m][i] - in.x[k][i] * in.z[m][i];
      const float cz = in.x[k][i] * in.y[m][i] - in.y[k][i] * in.x[m][i];
      const float s = sign / std::sqrt(cx * cx + cy * cy + cz * cz);
      out.ex[k][i] = s * cx;
      out.ey[k][i] = s * cy;
      out.ez[k][i] = s * cz;
    }
    // The bounding cone for the cell cull: the corners' mean direction and least cosine.
    const float sx = ux[0] + ux[1] + ux[2] + ux[3], sy = uy[0] + uy[1] + uy[2] + uy[3],
                sz = uz[0] + uz[1] + uz[2] + uz[3];
    const float ls = std::sqrt(sx * sx + sy * sy + sz * sz);
    const bool hasAxis = ls > 0.0f;
    const float ax = hasAxis ? sx / ls : 0.0f, ay = hasAxis ? sy / ls : 0.0f,
                az = hasAxis ? sz / ls : 1.0f;
    float least = 1.0f;
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) least = min(least, ax * ux[k] + ay * uy[k] + az * uz[k]);
    out.axisX[i] = ax;
    out.axisY[i] = ay;
    out.axisZ[i] = az;
    const float cs = polygonSpread(ls, hasAxis ? least : 1.0f);
    out.cosSpread[i] = cs;
    out.sinSpread[i] = std::sqrt(std::max(0.0f, 1.0f - cs * cs));
  }
}

// Quad i of a batch's views.
inline QuadView quadView(const QuadViews& v, int i) {
  QuadView q;
  for (int k = 0; k < 4; ++k) q.edge[k] = vec3(v.ex[k][i], v.ey[k][i], v.ez[k][i]);
  q.axis = vec3(v.axisX[i], v.axisY[i], v.axisZ[i]);
  q.cosSpread = v.cosSpread[i];
  q.sinSpread = v.sinSpread[i];
  q.facing = v.facing[i] != 0;
  q.visible = v.visible[i] != 0;
  return q;
}

// One quad (a batch of one): corners a, b, c, d in the samples' frame.
inline QuadView viewQuad(const vec3& a, const vec3& b, const vec3& c, const vec3& d) {
  QuadCorners in;
  const vec3* corner[4] = {&a, &b, &c, &d};
  for (int k = 0; k < 4; ++k) {
    in.x[k][0] = corner[k]->x;
    in.y[k][0] = corner[k]->y;
    in.z[k][0] = corner[k]->z;
  }
  QuadViews out;
  viewQuads(in, 1, out);
  return quadView(out, 0);
}

// acc[j] += weight where sample j lies inside the quad (quadConeCoverage's soft edge).
inline void rasterQuad(const SampleSpan& s, float* __restrict acc, const QuadView& q,
                       float weight) {
  const vec3 e0 = q.edge[0], e1 = q.edge[1], e2 = q.edge[2], e3 = q.edge[3], axis = q.axis;
  const float cs = q.cosSpread, ss = q.sinSpread;
  for (int j = 0; j < s.count; ++j) {
    const float x = s.x[j], y = s.y[j], z = s.z[j];
    const float d =
        std::min(std::min(e0.x * x + e0.y * y + e0.z * z, e1.x * x + e1.y * y + e1.z * z),
                 std::min(e2.x * x + e2.y * y + e2.z * z, e3.x * x + e3.y * y + e3.z * z));
    acc[j] += weight * quadConeCoverage(d, axis.x * x + axis.y * y + axis.z * z, cs, ss);
  }
}

// A run of samples' sums: of min(1, max(front, back)) (sides; sum: min(1, front + back),
// `back` all zero), of front and of back.
struct SampleSums {
  float covered = 0.0f, front = 0.0f, back = 0.0f;
};
inline SampleSums sampleSums(const float* front, const float* back, int count, bool sides) {
  SampleSums s;
  for (int j = 0; j < count; ++j) {
    s.covered += std::min(1.0f, sides ? std::max(front[j], back[j]) : front[j] + back[j]);
    s.front += front[j];
    s.back += back[j];
  }
  return s;
}

// cellOccluded of sums over `count` samples: the mean union and the larger side's mean.
inline float occludedOf(const SampleSums& s, int count, bool sides) {
  const float n = float(count);
  return cellOccluded(s.covered / n,
                      sides ? std::max(s.front, s.back) / n : (s.front + s.back) / n);
}

// The occluded fraction of a run of samples (a light's cone, or a cell that is its own
// blend block).
inline float occludedFraction(const float* front, const float* back, int count, bool sides) {
  return occludedOf(sampleSums(front, back, count, sides), count, sides);
}

}  // namespace envlight::union_kernel
