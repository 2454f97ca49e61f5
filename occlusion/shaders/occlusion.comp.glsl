#version 450 core
#include "light_cap.glsl"
// Anisotropic occlusion per receiver on the GPU: the same kernel as
// occlusion/include/envlight/occlusion/kernel.h and the same stackless traversal as
// occlusion/src/occlusion.cpp, line for line (tests hold the two equal). One invocation
// per receiver disk: every disk, or (useReceiverList) the visible disks of the
// image-space culling pass (paper, sec. 4) through an indirect dispatch. The disks and
// nodes are read where the frame pipeline's disk and refit passes left them. The cell
// coverage is one of occlusion.h's CoverageKernel (coverageKernel); Bunnell's combine
// is two dispatches of this pass, the second with weightByAo.
layout(local_size_x = 64) in;

struct Node {
  vec4 positionArea;     // xyz: mean position, w: summed area
  vec4 normalCoherence;  // xyz: mean normal, w: coherence
  float radius;          // bounds the subtree
  uint skip;             // index of the node after this subtree
  int disk;              // leaf: its disk (receiver r is disk r); inner node: -1
  uint secondChild;      // inner node: its second child (the refit pass reads it)
};
layout(std430, binding = 0) readonly buffer Nodes { Node nodes[]; };
layout(std430, binding = 1) readonly buffer Receivers { vec4 receiverPosition[]; };  // xyz; w: area
layout(std430, binding = 2) readonly buffer ReceiverNormals { vec4 receiverNormal[]; };
layout(std430, binding = 3) readonly buffer SubCells { vec4 subCell[]; };   // xyz: tangent-space dir, w: cap radius
layout(std430, binding = 4) readonly buffer SubOmega { float subOmega[]; };
layout(std430, binding = 5) readonly buffer CellBound { vec4 cellDirBound[]; };  // xyz: tangent dir, w: bound
layout(std430, binding = 6) buffer Visibility { float visibility[]; };  // also the accumulators
// The compacted visible disks: the indirect dispatch's group counts, then the list.
layout(std430, binding = 7) readonly buffer ReceiverList { uint dispatchGroups[3]; uint listCount; uint receiverIndex[]; };
layout(std430, binding = 8) writeonly buffer Ao { float ao[]; };
layout(std430, binding = 9) buffer Stats { uint nodesVisited; uint unfinished; };
// Resumable traversal: per receiver, the node to go on from (0: not begun; DONE:
// finished). llvmpipe ends a shader's loops after 65535 iterations (its guard against
// endless loops), counted per SIMD vector of 8 invocations: a loop iterates while any
// lane is in it, so the vector's count is at most the sum of its lanes'. A receiver with
// thousands of occluders passes that; so each dispatch does at most `workBudget` loop
// iterations per receiver (budget x 8 lanes < 65535), saves where it stopped, counts
// itself in `unfinished`, and the host dispatches again until none is (gpu_layout.h's
// dispatchUntilDone). One dispatch suffices for most receivers.
layout(std430, binding = 17) buffer Cursor { uint cursor[]; };
const uint DONE = 0xffffffffu;
// Per receiver and light: the visibility of the light's cone (mesh_shading.cpp's
// per-light query, occlusion.cpp's coneVisibility), also the accumulators. The lights
// (light_cap.glsl) are queried in the same traversal as the cells: the occluders a
// receiver sees do not depend on the direction.
layout(std430, binding = 14) buffer LightVisibility { float lightVisibility[]; };
// Per cell (sub_cells.h): x the cell's own cap radius, y its solid angle, z / w cos / sin
// of its bound (cellDirBound.w), for the cheap kernels and the cull.
layout(std430, binding = 15) readonly buffer CellCaps { vec4 cellCap[]; };
// Bunnell's second pass (weightByAo): each node's first-pass AO (node_ao.comp.glsl); the
// cells' coverages are weighted by it, the lights' are not (occlusion.h).
layout(std430, binding = 16) readonly buffer NodeAo { float nodeAo[]; };

uniform uint receiverCount;
uniform uint nodeCount;
uniform uint cellCount;
uniform float lod;
uniform float minCoherence;
uniform uint combineMode;  // 0 multiply, 1 sum, 2 exp
uniform bool useReceiverList;
uniform bool weightByAo;
uniform uint coverageKernel;  // 0 subcells, 1 cap, 2 adaptive (occlusion.h's CoverageKernel)
uniform uint workBudget;      // loop iterations per receiver and dispatch, all loops together

const float PI = 3.14159265358979323846;

// kernel.h: Mesa's acos and asin are polynomials good to ~1e-4, its atan to ~1e-6; the
// CPU's are exact to an ulp. Taken from atan, the GPU follows the CPU to ~1e-6.
float acosAccurate(float x) { return 2.0 * atan(sqrt(max(0.0, 1.0 - x)), sqrt(max(0.0, 1.0 + x))); }
float asinAccurate(float x) { return atan(x, sqrt(max(0.0, (1.0 - x) * (1.0 + x)))); }

float circularSegmentFraction(float x) {
  x = clamp(x, -1.0, 1.0);
  return (acosAccurate(x) - x * sqrt(max(0.0, 1.0 - x * x))) / PI;
}


// kernel.h's piecewise form with its linear hand-overs (planarLens, capPairClosedForm).
float planarLens(float a1, float a2, float g, float small, float smallCap) {
  float x1 = clamp((g * g + a1 * a1 - a2 * a2) / (2.0 * g * a1), -1.0, 1.0);
  float x2 = clamp((g * g + a2 * a2 - a1 * a1) / (2.0 * g * a2), -1.0, 1.0);
  float k = max(0.0, (-g + a1 + a2) * (g + a1 - a2) * (g - a1 + a2) * (g + a1 + a2));
  float lens = a1 * a1 * acosAccurate(x1) + a2 * a2 * acosAccurate(x2) - 0.5 * sqrt(k);
  return clamp(lens * smallCap / (PI * small * small), 0.0, smallCap);
}

float capPairClosedForm(float a1, float a2, float g, float smallCap) {
  float c1 = cos(a1), c2 = cos(a2), cg = cos(g);
  float s1 = sin(a1), s2 = sin(a2), sg = sin(g);
  float t0 = acosAccurate(clamp((cg - c1 * c2) / (s1 * s2), -1.0, 1.0));
  float t1 = acosAccurate(clamp((c2 - cg * c1) / (sg * s1), -1.0, 1.0));
  float t2 = acosAccurate(clamp((c1 - cg * c2) / (sg * s2), -1.0, 1.0));
  return clamp(2.0 * (PI - t0 - c1 * t1 - c2 * t2), 0.0, smallCap);
}

float capIntersection(float a1, float a2, float g) {
  if (g >= a1 + a2) return 0.0;
  float small = min(a1, a2), large = max(a1, a2);
  float s = sin(0.5 * small);
  float smallCap = 4.0 * PI * s * s;
  if (g <= large - small) return smallCap;
  float ratio = small / large;
  float segment = 0.0, pair = 0.0;
  if (ratio < 0.25) {
    segment = smallCap * circularSegmentFraction((g - large) / small);
    if (ratio <= 0.2) return segment;
  }
  float u = clamp((a1 + a2 - 0.6) / 0.2, 0.0, 1.0);
  float lens = u < 1.0 ? planarLens(a1, a2, g, small, smallCap) : 0.0;
  float exact = u > 0.0 ? capPairClosedForm(a1, a2, g, smallCap) : 0.0;
  pair = lens + u * (exact - lens);
  if (ratio >= 0.25) return pair;
  float v = (ratio - 0.2) / 0.05;
  return segment + v * (pair - segment);
}

float fractionAbovePlane(float h, float reach) {
  if (!(reach > 0.0)) return h > 0.0 ? 1.0 : 0.0;
  float x = clamp(-h / reach, -1.0, 1.0);
  return (acosAccurate(x) - x * sqrt(max(0.0, 1.0 - x * x))) / PI;
}

// Returns the cap radius (0: not visible) and the view direction.
float viewDisk(vec3 p, vec3 n, vec3 c, vec3 m, float area, out vec3 dir) {
  vec3 v = c - p;
  float d2 = dot(v, v);
  dir = vec3(0.0);
  if (!(d2 > 0.0) || !(area > 0.0)) return 0.0;
  float d = sqrt(d2);
  vec3 w = v / d;
  float r2 = area / PI;
  float mn = dot(m, n);
  float sinBeta = sqrt(max(0.0, 1.0 - mn * mn));
  float above = fractionAbovePlane(dot(v, n), sqrt(r2) * sinBeta);
  if (!(above > 0.0)) return 0.0;  // kernel.h: wholly below the tangent plane
  float re2 = r2 * abs(dot(m, w));
  float hyp = sqrt(d2 + re2);
  float omega = 2.0 * PI * (re2 / (hyp * (hyp + d))) * above;
  dir = w;
  float hm = dot(v, m);
  vec3 perp = m * hm;
  float rho = length(v - perp), r = sqrt(r2), h = abs(hm);
  if (rho < r && h > 0.0) {
    float rs = r - rho;
    float nearAbove = fractionAbovePlane(dot(perp, n), rs * sinBeta);
    float hypNear = sqrt(h * h + rs * rs);
    float nearOmega = 2.0 * PI * (rs * rs / (hypNear * (hypNear + h))) * nearAbove;
    float t = nearOmega / (nearOmega + omega);  // kernel.h: blend the two views
    dir = normalize((1.0 - t) * w + t * (perp / h));
    omega = max(omega, nearOmega);
  }
  if (!(omega > 0.0)) return 0.0;
  return 2.0 * asinAccurate(sqrt(min(1.0, omega / (4.0 * PI))));
}

void main() {
  uint r = gl_GlobalInvocationID.x;
  if (useReceiverList) {
    if (r >= listCount) return;
    r = receiverIndex[r];
  }
  if (r >= receiverCount) return;
  vec3 p = receiverPosition[r].xyz;
  int self = int(r);
  vec3 n = receiverNormal[r].xyz;
  // Tangent frame (directions.cpp: world +X projected, +Z within 30 degrees of +-X).
  vec3 reference = abs(n.x) < 0.8660254 ? vec3(1, 0, 0) : vec3(0, 0, 1);
  vec3 t = normalize(reference - dot(reference, n) * n);
  vec3 b = cross(n, t);

  // The accumulators live in this receiver's own slots of the output: a dynamically
  // indexed local array is spilled to scratch memory by llvmpipe, and it mixed up
  // invocations there in divergent loops.
  uint base = r * cellCount;
  uint lightBase = r * lightCount;
  uint i = cursor[r];
  if (i == DONE) return;  // finished in an earlier dispatch
  uint work = 0u;
  if (i == 0u) {
    for (uint k = 0u; k < cellCount; ++k) visibility[base + k] = combineMode == 0u ? 1.0 : 0.0;
    for (uint l = 0u; l < lightCount; ++l) lightVisibility[lightBase + l] = combineMode == 0u ? 1.0 : 0.0;
    work = cellCount + lightCount;
  }

  // llvmpipe runs both sides of every branch, masked, across its SIMD lanes; only a loop
  // whose lanes are all done is skipped. So the costly work sits in loops that run only
  // as often as needed: the traversal finds each lane's next occluder in an inner loop
  // (the evaluation then runs once per occluder, not once per node examined), the cells
  // an occluder touches are collected as a bit mask and visited bit by bit (about one of
  // 16 per occluder), and the sub-cells and the cell cap run in loops of zero or one trip.
  uint visited = 0u;
  bool suspended = false;
  while (true) {
    uint current = nodeCount;
    while (i < nodeCount) {
      if (++work > workBudget) break;
      Node node = nodes[i];
      vec3 v = node.positionArea.xyz - p;
      if (dot(v, n) < -node.radius) {
        i = node.skip;  // occlusion.cpp: the subtree lies wholly below the tangent plane
      } else if (node.disk >= 0) {
        if (node.disk != self) current = i;
        i = node.skip;
      } else if (node.normalCoherence.w >= minCoherence && node.radius * node.radius < lod * lod * dot(v, v)) {
        current = i;
        i = node.skip;
      } else {
        i = i + 1u;
      }
      if (current < nodeCount) break;
    }
    if (current >= nodeCount) {
      suspended = i < nodeCount;  // out of budget before the next occluder was found
      break;
    }
    ++visited;
    // Each loop entry counts once even when it makes no trip (llvmpipe's loops test at
    // the top and count at the bottom): the light loop, the cell loop, the touched loop.
    work += 3u + lightCount + cellCount;
    vec4 occluderPositionArea = nodes[current].positionArea;
    vec3 occluderNormal = nodes[current].normalCoherence.xyz;
    vec3 dir;
    float capRadius = viewDisk(p, n, occluderPositionArea.xyz, occluderNormal, occluderPositionArea.w, dir);
    if (capRadius <= 0.0) continue;
    for (uint l = 0u; l < lightCount; ++l) {
      vec3 axis, irradiance;
      float coneRadius;
      lightCap(l, p, axis, coneRadius, irradiance);
      // occlusion.cpp's coneQueryRadius: at least 0.25 degrees; solid angle 4 pi sin^2(a / 2).
      coneRadius = max(coneRadius, 0.25 * PI / 180.0);
      float sc = sin(0.5 * coneRadius);
      float g = 2.0 * asinAccurate(min(1.0, 0.5 * length(dir - axis)));
      float o = min(1.0, capIntersection(capRadius, coneRadius, g) / (4.0 * PI * sc * sc));
      if (o > 0.0) {
        if (combineMode == 0u) lightVisibility[lightBase + l] *= 1.0 - o;
        else lightVisibility[lightBase + l] += o;
      }
    }
    float weight = weightByAo ? nodeAo[current] : 1.0;
    // Into the tangent frame once per occluder: the cells are then compared as uploaded,
    // three multiplies per cell instead of a rotation (occlusion.cpp does the same).
    dir = vec3(dot(dir, t), dot(dir, b), dot(dir, n));
    // occlusion.cpp's cell loop: one trig pair per occluder for the cull. The touched
    // cells (up to 64) as a mask, visited in ascending order, the CPU's order.
    float ca = cos(capRadius), sa = sin(capRadius);
    uvec2 touched = uvec2(0u);
    for (uint k = 0u; k < cellCount; ++k) {
      vec4 cb = cellDirBound[k];
      vec4 cc = cellCap[k];
      float touch = capRadius + cb.w >= PI ? -1.0 : ca * cc.z - sa * cc.w;
      if (dot(dir, cb.xyz) > touch) {
        if (k < 32u) touched.x |= 1u << k;
        else touched.y |= 1u << (k - 32u);
      }
    }
    while ((touched.x | touched.y) != 0u) {
      uint k;
      if (touched.x != 0u) {
        k = uint(findLSB(touched.x));
        touched.x &= touched.x - 1u;
      } else {
        k = 32u + uint(findLSB(touched.y));
        touched.y &= touched.y - 1u;
      }
      work += 3u;  // this trip and the two zero-or-one-trip loops below
      vec4 cb = cellDirBound[k];
      vec4 cc = cellCap[k];
      float g = 2.0 * asinAccurate(min(1.0, 0.5 * length(dir - cb.xyz)));  // both in tangent space
      bool capPath = coverageKernel == 1u || (coverageKernel == 2u && capRadius <= cc.x);
      // Inside the occluder's cap, every sub-cap is covered.
      float o = !capPath && g + cb.w <= capRadius ? 1.0 : 0.0;
      for (uint once = capPath ? 0u : 1u; once < 1u; ++once) {
        o = min(1.0, capIntersection(capRadius, cc.x, g) / cc.y);
      }
      // The 25 sub-cells, unrolled: llvmpipe caps the iterations of each loop of an
      // invocation at 65535 in total (its guard against endless loops), and a loop over
      // them would pass that after about a thousand occluders.
      for (uint once = !capPath && g + cb.w > capRadius ? 0u : 1u; once < 1u; ++once) {
        uint first = k * 25u;
#define SUB(q) { vec4 sc = subCell[first + q]; \
    float gs = 2.0 * asinAccurate(min(1.0, 0.5 * length(dir - sc.xyz))); \
    o += min(1.0, capIntersection(capRadius, sc.w, gs) / subOmega[first + q]); }
        SUB(0u) SUB(1u) SUB(2u) SUB(3u) SUB(4u) SUB(5u) SUB(6u) SUB(7u) SUB(8u) SUB(9u)
        SUB(10u) SUB(11u) SUB(12u) SUB(13u) SUB(14u) SUB(15u) SUB(16u) SUB(17u) SUB(18u) SUB(19u)
        SUB(20u) SUB(21u) SUB(22u) SUB(23u) SUB(24u)
#undef SUB
        o /= 25.0;
      }
      o *= weight;
      if (o > 0.0) {
        if (combineMode == 0u) visibility[base + k] *= 1.0 - o;
        else visibility[base + k] += o;
      }
    }
  }
  if (suspended) {
    cursor[r] = i;
    atomicAdd(unfinished, 1u);
    atomicAdd(nodesVisited, visited);
    return;
  }
  cursor[r] = DONE;
  // AO as occlusion.cpp sums it: the cells in order, in float.
  float sum = 0.0;
  for (uint k = 0u; k < cellCount; ++k) {
    float a = visibility[base + k];
    float v = combineMode == 0u ? a : combineMode == 1u ? max(0.0, 1.0 - a) : exp(-a);
    visibility[base + k] = v;
    sum += v;
  }
  ao[r] = sum / float(cellCount);
  for (uint l = 0u; l < lightCount; ++l) {
    float a = lightVisibility[lightBase + l];
    lightVisibility[lightBase + l] = combineMode == 0u ? a : combineMode == 1u ? max(0.0, 1.0 - a) : exp(-a);
  }
  atomicAdd(nodesVisited, visited);  // an integer atomic: the sum is exact in any order
}
