#version 450 core
#include "light_cap.glsl"
// Anisotropic occlusion per receiver on the GPU: the same kernel as
// occlusion/include/envlight/occlusion/kernel.h and the same stackless traversal as
// occlusion/src/occlusion.cpp, line for line (tests hold the two equal). One invocation
// per receiver disk: every disk, or (useReceiverList) the visible disks of the
// image-space culling pass (paper, sec. 4) through an indirect dispatch. The disks and
// nodes are read where the frame pipeline's disk and refit passes left them.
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
layout(std430, binding = 9) buffer Stats { uint nodesVisited; };
// Per receiver and light: the visibility of the light's cone (mesh_shading.cpp's
// per-light query, occlusion.cpp's coneVisibility), also the accumulators. The lights
// (light_cap.glsl) are queried in the same traversal as the cells: the occluders a
// receiver sees do not depend on the direction.
layout(std430, binding = 14) buffer LightVisibility { float lightVisibility[]; };

uniform uint receiverCount;
uniform uint nodeCount;
uniform uint cellCount;
uniform float lod;
uniform float minCoherence;
uniform uint combineMode;  // 0 multiply, 1 sum, 2 exp
uniform bool useReceiverList;

const float PI = 3.14159265358979323846;

float circularSegmentFraction(float x) {
  x = clamp(x, -1.0, 1.0);
  return (acos(x) - x * sqrt(max(0.0, 1.0 - x * x))) / PI;
}

// kernel.h's piecewise form: segment, planar lens, or the closed form for large caps.
float capIntersection(float a1, float a2, float g) {
  if (g >= a1 + a2) return 0.0;
  float small = min(a1, a2), large = max(a1, a2);
  float s = sin(0.5 * small);
  float smallCap = 4.0 * PI * s * s;
  if (g <= large - small) return smallCap;
  if (small < 0.25 * large) return smallCap * circularSegmentFraction((g - large) / small);
  if (a1 + a2 < 0.8) {
    float x1 = clamp((g * g + a1 * a1 - a2 * a2) / (2.0 * g * a1), -1.0, 1.0);
    float x2 = clamp((g * g + a2 * a2 - a1 * a1) / (2.0 * g * a2), -1.0, 1.0);
    float k = max(0.0, (-g + a1 + a2) * (g + a1 - a2) * (g - a1 + a2) * (g + a1 + a2));
    float lens = a1 * a1 * acos(x1) + a2 * a2 * acos(x2) - 0.5 * sqrt(k);
    return clamp(lens * smallCap / (PI * small * small), 0.0, smallCap);
  }
  float c1 = cos(a1), c2 = cos(a2), cg = cos(g);
  float s1 = sin(a1), s2 = sin(a2), sg = sin(g);
  float t0 = acos(clamp((cg - c1 * c2) / (s1 * s2), -1.0, 1.0));
  float t1 = acos(clamp((c2 - cg * c1) / (sg * s1), -1.0, 1.0));
  float t2 = acos(clamp((c1 - cg * c2) / (sg * s2), -1.0, 1.0));
  return clamp(2.0 * (PI - t0 - c1 * t1 - c2 * t2), 0.0, smallCap);
}

float fractionAbovePlane(float h, float reach) {
  if (!(reach > 0.0)) return h > 0.0 ? 1.0 : 0.0;
  float x = clamp(-h / reach, -1.0, 1.0);
  return (acos(x) - x * sqrt(max(0.0, 1.0 - x * x))) / PI;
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
  return 2.0 * asin(sqrt(min(1.0, omega / (4.0 * PI))));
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
  for (uint k = 0u; k < cellCount; ++k) visibility[base + k] = combineMode == 0u ? 1.0 : 0.0;

  uint lightBase = r * lightCount;
  for (uint l = 0u; l < lightCount; ++l) lightVisibility[lightBase + l] = combineMode == 0u ? 1.0 : 0.0;

  uint i = 0u, visited = 0u;
  while (i < nodeCount) {
    Node node = nodes[i];
    int disk = node.disk;
    uint skip = node.skip;
    bool use = false;
    if (disk >= 0) {
      use = disk != self;
      i = skip;
    } else {
      vec3 v = node.positionArea.xyz - p;
      float rad = node.radius;
      if (node.normalCoherence.w >= minCoherence && rad * rad < lod * lod * dot(v, v)) {
        use = true;
        i = skip;
      } else {
        i = i + 1u;
      }
    }
    if (!use) continue;
    ++visited;
    vec3 dir;
    float capRadius = viewDisk(p, n, node.positionArea.xyz, node.normalCoherence.xyz, node.positionArea.w, dir);
    if (capRadius <= 0.0) continue;
    for (uint l = 0u; l < lightCount; ++l) {
      vec3 axis, irradiance;
      float coneRadius;
      lightCap(l, p, axis, coneRadius, irradiance);
      // occlusion.cpp's coneQueryRadius: at least 0.25 degrees; solid angle 4 pi sin^2(a / 2).
      coneRadius = max(coneRadius, 0.25 * PI / 180.0);
      float sc = sin(0.5 * coneRadius);
      float g = 2.0 * asin(min(1.0, 0.5 * length(dir - axis)));
      float o = min(1.0, capIntersection(capRadius, coneRadius, g) / (4.0 * PI * sc * sc));
      if (o > 0.0) {
        if (combineMode == 0u) lightVisibility[lightBase + l] *= 1.0 - o;
        else lightVisibility[lightBase + l] += o;
      }
    }
    for (uint k = 0u; k < cellCount; ++k) {
      vec4 cb = cellDirBound[k];
      vec3 cellDir = cb.x * t + cb.y * b + cb.z * n;
      if (dot(dir, cellDir) <= cos(min(capRadius + cb.w, PI))) continue;
      // The 25 sub-cells, unrolled: llvmpipe caps the iterations of each loop of an
      // invocation at 65535 in total (its guard against endless loops), and a loop here
      // would pass that after about a thousand occluders.
      float o = 0.0;
      uint first = k * 25u;
#define SUB(q) { vec4 sc = subCell[first + q]; vec3 sd = sc.x * t + sc.y * b + sc.z * n; \
    float g = 2.0 * asin(min(1.0, 0.5 * length(dir - sd))); \
    o += min(1.0, capIntersection(capRadius, sc.w, g) / subOmega[first + q]); }
      SUB(0u) SUB(1u) SUB(2u) SUB(3u) SUB(4u) SUB(5u) SUB(6u) SUB(7u) SUB(8u) SUB(9u)
      SUB(10u) SUB(11u) SUB(12u) SUB(13u) SUB(14u) SUB(15u) SUB(16u) SUB(17u) SUB(18u) SUB(19u)
      SUB(20u) SUB(21u) SUB(22u) SUB(23u) SUB(24u)
#undef SUB
      if (o > 0.0) {
        o /= 25.0;
        if (combineMode == 0u) visibility[base + k] *= 1.0 - o;
        else visibility[base + k] += o;
      }
    }
  }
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
