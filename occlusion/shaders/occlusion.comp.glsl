#version 450 core
#include "light_cap.glsl"
// Anisotropic occlusion per receiver on the GPU: the same kernel as
// occlusion/include/envlight/occlusion/kernel.h and the same stackless traversal as
// occlusion/src/occlusion.cpp, line for line (tests hold the two equal). One invocation
// per receiver disk: every disk, or (useReceiverList) the visible disks of the
// image-space culling pass (paper, sec. 4) through an indirect dispatch. The disks and
// nodes are read where the frame pipeline's disk and refit passes left them. The cell
// coverage is one of occlusion.h's CoverageKernel (coverageKernel); Bunnell's combine
// is two dispatches of this pass, the second with weightByAo. With exactNearField a leaf
// occluder close to the receiver is measured as its piece of mesh (near_field.h).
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
// Also the accumulators; with the sides combine (3) the second half, from
// receiverCount x cellCount on, holds the sums of the occluders facing away.
layout(std430, binding = 6) buffer Visibility { float visibility[]; };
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
// dispatchUntilDone). One dispatch suffices for most receivers. The exact near field's
// loop over an occluder's mesh piece counts into the same budget and can stop inside the
// piece: `region` is then where in it to go on (0: not inside one) and omega / mean the
// partial sums so far, in the order the CPU adds them, so resuming changes no bit.
struct Cursor {
  uint node;    // the node to go on from (0: not begun; DONE: finished)
  uint region;  // inside the near field of `node`: the next entry of `regions`, else 0
  float omega;  // the piece's solid angle so far (near_field.h's Subtended)
  float unused;
  vec4 mean;    // xyz: its integral of w dOmega so far
};
layout(std430, binding = 17) buffer Cursors { Cursor cursor[]; };
const uint DONE = 0xffffffffu;
// The exact near field (near_field.h, disk_regions.h; exactNearField): regions[d] for
// d <= receiverCount is where disk d's triangles start in this same array, each as the
// pair of its other two disks (DiskRegions::others), so regions[d] .. regions[d + 1]
// holds disk d's pairs. One buffer, not two: with it the pass has 16 storage blocks,
// llvmpipe's limit for a compute shader (and others'). The corners are the disks of the
// current pose (Receivers).
layout(std430, binding = 18) readonly buffer Regions { uint regions[]; };
// Per receiver and light: the visibility of the light's cone (mesh_shading.cpp's
// per-light query, occlusion.cpp's coneVisibility), also the accumulators. The lights
// (light_cap.glsl) are queried in the same traversal as the cells: the occluders a
// receiver sees do not depend on the direction.
// With the sides combine, as visibility, the second half sums the occluders facing away.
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
uniform uint combineMode;  // 0 multiply, 1 sum, 2 exp, 3 sides (occlusion.h's CombineMode)
uniform bool useReceiverList;
uniform bool weightByAo;
uniform uint coverageKernel;  // 0 subcells, 1 cap, 2 adaptive (occlusion.h's CoverageKernel)
uniform uint workBudget;      // loop iterations per receiver and dispatch, all loops together
uniform bool exactNearField;  // occlusion.h's OcclusionOptions::exactNearField
uniform bool bunnellSolidAngle;  // OcclusionOptions::solidAngle == Bunnell (kernel.h's `bunnell`)
uniform float nearFieldRadii; // its reach, in occluder disk radii
// Only the lights' cone queries, of the lights in lightQuery's bits (light l: bit l % 32
// of component l / 32): GpuFramePipeline's setLighting after a light moved. The cells,
// the AO, the other lights' visibility and the nodes-visited count are left as they are;
// the queried lights come out bit for bit as in a full pass (they never read the cells).
uniform bool lightsOnly;
uniform uvec2 lightQuery;

bool queried(uint l) {
  return !lightsOnly || ((l < 32u ? lightQuery.x >> l : lightQuery.y >> (l - 32u)) & 1u) != 0u;
}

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
  if (bunnellSolidAngle) {  // kernel.h's `bunnell`: Bunnell 2005's element form factor
    float hb = sqrt(d2 + r2);
    float omegaB = 2.0 * PI * (r2 / (hb * (hb + d))) * abs(dot(m, w)) * above;
    if (!(omegaB > 0.0)) return 0.0;
    dir = w;
    return 2.0 * asinAccurate(sqrt(min(1.0, omegaB / (4.0 * PI))));
  }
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

// atan2(y, x) for y >= 0, to a couple of float ulps (std::atan2's answer): Mesa's atan
// is a polynomial whose relative error reaches 2e-5 for small angles, and the mean
// direction sums edge angles that nearly cancel (by the piece's angular size), which a
// tiny light cone then reads at its rim. Cephes' atanf on [0, 1]: reduced by tan(pi / 8).
float atan2Accurate(float y, float x) {
  float ax = abs(x), big = max(y, ax), small = min(y, ax);
  float q = big > 0.0 ? small / big : 0.0;  // in [0, 1]
  bool reduce = q > 0.41421356;             // tan(pi / 8)
  float z = reduce ? (q - 1.0) / (q + 1.0) : q;
  float z2 = z * z;
  float t = (((8.05374449538e-2 * z2 - 1.38776856032e-1) * z2 + 1.99777106478e-1) * z2 - 3.33329491539e-1) * z2 * z + z;
  if (reduce) t += 0.78539816339744831;     // pi / 4
  if (y > ax) t = 0.5 * PI - t;
  return x < 0.0 ? PI - t : t;
}

// near_field.h, line for line: the solid angle of a triangle (Van Oosterom & Strackee;
// 0 seen edge-on), its mean direction (Arvo: the integral of w dOmega), and the part of a
// triangle above the tangent plane. No dynamically indexed local arrays (llvmpipe spills
// them to scratch, where divergent loops mixed invocations up) and no loops but the fan:
// the clipped polygon's corners are p0..p3, filled in near_field.h's order.
float triangleSolidAngle(vec3 a, vec3 b, vec3 c) {
  float la = length(a), lb = length(b), lc = length(c);
  float triple = abs(dot(a, cross(b, c)));
  if (!(triple > 1e-6 * la * lb * lc)) return 0.0;
  float den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  return 2.0 * atan2Accurate(triple, den);
}

vec3 edgeMeanVector(vec3 x, vec3 y) {  // theta_e u_e for unit corners x, y (0 for a null edge)
  vec3 cr = cross(x, y);
  float s = length(cr);
  return s > 0.0 ? (atan2Accurate(s, dot(x, y)) / s) * cr : vec3(0.0);
}

vec3 triangleMeanVector(vec3 a, vec3 b, vec3 c) {
  float triple = abs(dot(a, cross(b, c)));
  if (!(triple > 1e-6 * length(a) * length(b) * length(c))) return vec3(0.0);  // edge-on: no direction
  vec3 x = normalize(a), y = normalize(b), z = normalize(c);
  vec3 sum = vec3(0.0);
  sum += edgeMeanVector(x, y);
  sum += edgeMeanVector(y, z);
  sum += edgeMeanVector(z, x);
  sum *= 0.5;
  return dot(sum, a + b + c) < 0.0 ? -sum : sum;
}

void pushCorner(vec3 v, inout uint count, inout vec3 p0, inout vec3 p1, inout vec3 p2, inout vec3 p3) {
  if (count == 0u) p0 = v;
  else if (count == 1u) p1 = v;
  else if (count == 2u) p2 = v;
  else p3 = v;
  ++count;
}

void clipEdge(vec3 x, vec3 y, vec3 n, inout uint count, inout vec3 p0, inout vec3 p1, inout vec3 p2, inout vec3 p3) {
  float hx = dot(x, n), hy = dot(y, n);
  if (hx > 0.0) pushCorner(x, count, p0, p1, p2, p3);
  if ((hx > 0.0) != (hy > 0.0)) pushCorner(x + (hx / (hx - hy)) * (y - x), count, p0, p1, p2, p3);
}

// Adds the part of triangle (a, b, c) above the plane dot(x, n) > 0 to omega and mean.
// Loop iterations: the fan loop's entry and its 0 to 2 trips, at most 3.
void addClippedTriangle(vec3 a, vec3 b, vec3 c, vec3 n, inout float omega, inout vec3 mean) {
  vec3 p0 = vec3(0.0), p1 = vec3(0.0), p2 = vec3(0.0), p3 = vec3(0.0);
  uint count = 0u;
  clipEdge(a, b, n, count, p0, p1, p2, p3);
  clipEdge(b, c, n, count, p0, p1, p2, p3);
  clipEdge(c, a, n, count, p0, p1, p2, p3);
  for (uint f = 1u; f + 1u < count; ++f) {
    vec3 q1 = f == 1u ? p1 : p2, q2 = f == 1u ? p2 : p3;
    omega += triangleSolidAngle(p0, q1, q2);
    mean += triangleMeanVector(p0, q1, q2);
  }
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
  uint backBase = receiverCount * cellCount + base, backLightBase = receiverCount * lightCount + lightBase;
  uint i = cursor[r].node;
  if (i == DONE) return;  // finished in an earlier dispatch
  uint resumeRegion = cursor[r].region;  // stopped inside node i's near-field piece
  uint work = 0u;
  uint cells = lightsOnly ? 0u : cellCount;  // the cell loops run only in a full pass
  if (i == 0u && resumeRegion == 0u) {
    for (uint k = 0u; k < cells; ++k) visibility[base + k] = combineMode == 0u ? 1.0 : 0.0;
    for (uint l = 0u; l < lightCount; ++l) {
      if (queried(l)) lightVisibility[lightBase + l] = combineMode == 0u ? 1.0 : 0.0;
    }
    work = cellCount + lightCount;
    for (uint k = 0u; k < (combineMode == 3u ? cells : 0u); ++k) visibility[backBase + k] = 0.0;
    for (uint l = 0u; l < (combineMode == 3u ? lightCount : 0u); ++l) {
      if (queried(l)) lightVisibility[backLightBase + l] = 0.0;
    }
    work += combineMode == 3u ? cellCount + lightCount : 2u;
  }

  // llvmpipe runs both sides of every branch, masked, across its SIMD lanes; only a loop
  // whose lanes are all done is skipped. So the costly work sits in loops that run only
  // as often as needed: the traversal finds each lane's next occluder in an inner loop
  // (the evaluation then runs once per occluder, not once per node examined), the cells
  // an occluder touches are collected as a bit mask and visited bit by bit (about one of
  // 16 per occluder), and the sub-cells and the cell cap run in loops of zero or one trip.
  uint visited = 0u;
  bool suspended = false, suspendedInRegion = false;
  uint regionNext = 0u;
  float nearOmega = 0.0;
  vec3 nearMean = vec3(0.0);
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
    // Each loop entry counts once even when it makes no trip (llvmpipe's loops test at
    // the top and count at the bottom): the near-field loop, the light loop, the cell
    // loop, the touched loop.
    work += 4u + lightCount + cellCount;
    vec4 occluderPositionArea = nodes[current].positionArea;
    vec3 occluderNormal = nodes[current].normalCoherence.xyz;
    int occluderDisk = nodes[current].disk;
    vec3 dir;
    float capRadius = viewDisk(p, n, occluderPositionArea.xyz, occluderNormal, occluderPositionArea.w, dir);
    // near_field.h's viewDiskNearField: a leaf within nearFieldRadii of its own radius is
    // the piece of mesh it stands for, exactly (a leaf's node fields are its disk's).
    vec3 c = occluderPositionArea.xyz - p;
    float diskRadius = sqrt(occluderPositionArea.w / PI), dist = length(c);
    bool inNearField = exactNearField && occluderDisk >= 0 && dist < nearFieldRadii * diskRadius;
    uint d = inNearField ? uint(occluderDisk) : 0u;
    uint j = inNearField ? regions[d] : 0u, end = inNearField ? regions[d + 1u] : 0u;
    nearOmega = 0.0;
    nearMean = vec3(0.0);
    if (resumeRegion != 0u) {  // this occluder's piece was begun in an earlier dispatch
      j = resumeRegion;
      nearOmega = cursor[r].omega;
      nearMean = cursor[r].mean.xyz;
      resumeRegion = 0u;
    }
    // Each trip: its own iteration and two clipped triangles' fan loops (3 each). The
    // first trip runs whatever the budget, so a piece resumed always advances.
    for (uint first = j; j < end; j += 2u) {
      if (j != first && work >= workBudget) break;
      work += 7u;
      // near_field.h's subtendedRegion: the quad c, mid(c, qa), the centroid mid3, mid(c, qb).
      vec3 qa = receiverPosition[regions[j]].xyz - p, qb = receiverPosition[regions[j + 1u]].xyz - p;
      vec3 ma = 0.5 * (c + qa), mb = 0.5 * (c + qb), mid3 = (c + qa + qb) / 3.0;
      addClippedTriangle(c, ma, mid3, n, nearOmega, nearMean);
      addClippedTriangle(c, mid3, mb, n, nearOmega, nearMean);
    }
    if (j < end) {  // out of budget inside the piece: go on from here next dispatch
      regionNext = j;
      i = current;
      suspendedInRegion = true;
      break;
    }
    if (inNearField) {
      float omega = nearOmega;
      vec3 v = nearMean;
      float blend = clamp(dist / diskRadius - (nearFieldRadii - 1.0), 0.0, 1.0);  // 0: exact, 1: disk
      if (blend > 0.0) {
        vec3 farDir = capRadius > 0.0 ? dir : vec3(0.0);
        float sf = sin(0.5 * capRadius);
        float farOmega = capRadius > 0.0 ? 4.0 * PI * sf * sf : 0.0;
        omega = (1.0 - blend) * omega + blend * farOmega;
        float exactLength = length(v);
        vec3 exactDir = exactLength > 0.0 ? v / exactLength : farDir;
        v = (1.0 - blend) * exactDir + blend * farDir;
      }
      float len = length(v);
      if (!(omega > 0.0) || !(len > 0.0)) {
        capRadius = 0.0;
      } else {
        dir = v / len;
        capRadius = 2.0 * asinAccurate(sqrt(clamp(omega / (4.0 * PI), 0.0, 1.0)));
      }
    }
    ++visited;  // counted once the occluder is measured: a piece resumed is one occluder
    if (capRadius <= 0.0) continue;
    // occlusion.cpp's facesReceiver: the sides combine sums the two sides apart.
    bool back = combineMode == 3u && dot(occluderNormal, p - occluderPositionArea.xyz) < 0.0;
    for (uint l = 0u; l < lightCount; ++l) {
      vec3 axis, irradiance;
      float coneRadius;
      lightCap(l, p, axis, coneRadius, irradiance);
      // occlusion.cpp's coneQueryRadius: at least 0.25 degrees; solid angle 4 pi sin^2(a / 2).
      coneRadius = max(coneRadius, 0.25 * PI / 180.0);
      float sc = sin(0.5 * coneRadius);
      float g = 2.0 * asinAccurate(min(1.0, 0.5 * length(dir - axis)));
      float o = min(1.0, capIntersection(capRadius, coneRadius, g) / (4.0 * PI * sc * sc));
      if (o > 0.0 && queried(l)) {
        if (combineMode == 0u) lightVisibility[lightBase + l] *= 1.0 - o;
        else if (back) lightVisibility[backLightBase + l] += o;
        else lightVisibility[lightBase + l] += o;
      }
    }
    if (lightsOnly) continue;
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
        else if (back) visibility[backBase + k] += o;
        else visibility[base + k] += o;
      }
    }
  }
  if (suspended || suspendedInRegion) {
    cursor[r].node = i;
    cursor[r].region = suspendedInRegion ? regionNext : 0u;
    if (suspendedInRegion) {
      cursor[r].omega = nearOmega;
      cursor[r].mean = vec4(nearMean, 0.0);
    }
    atomicAdd(unfinished, 1u);
    if (!lightsOnly) atomicAdd(nodesVisited, visited);
    return;
  }
  cursor[r].node = DONE;
  // AO as occlusion.cpp sums it: the cells in order, in float.
  float sum = 0.0;
  for (uint k = 0u; k < cells; ++k) {
    float a = visibility[base + k];
    if (combineMode == 3u) a = max(a, visibility[backBase + k]);
    float v = combineMode == 0u ? a : combineMode == 2u ? exp(-a) : max(0.0, 1.0 - a);
    visibility[base + k] = v;
    sum += v;
  }
  if (!lightsOnly) ao[r] = sum / float(cellCount);
  for (uint l = 0u; l < lightCount; ++l) {
    if (!queried(l)) continue;
    float a = lightVisibility[lightBase + l];
    if (combineMode == 3u) a = max(a, lightVisibility[backLightBase + l]);
    lightVisibility[lightBase + l] = combineMode == 0u ? a : combineMode == 2u ? exp(-a) : max(0.0, 1.0 - a);
  }
  if (!lightsOnly) atomicAdd(nodesVisited, visited);  // an integer atomic: exact in any order
}
