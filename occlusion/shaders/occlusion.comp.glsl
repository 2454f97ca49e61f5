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
// xyz: tangent-space dir, w: cap radius
layout(std430, binding = 3) readonly buffer SubCells { vec4 subCell[]; };
layout(std430, binding = 4) readonly buffer SubOmega { float subOmega[]; };
// xyz: tangent dir, w: bound
layout(std430, binding = 5) readonly buffer CellBound { vec4 cellDirBound[]; };
// Also the accumulators; with the sides combine (3) the second half, from
// receiverCount x cellCount on, holds the sums of the occluders facing away.
layout(std430, binding = 6) buffer Visibility { float visibility[]; };
// The compacted visible disks: the indirect dispatch's group counts, then the list.
layout(std430, binding = 7) readonly buffer ReceiverList {
  uint dispatchGroups[3];
  uint listCount;
  uint receiverIndex[];
};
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

#include "kernel.glsl"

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
  uint backBase = receiverCount * cellCount + base,
       backLightBase = receiverCount * lightCount + lightBase;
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
      } else if (node.normalCoherence.w >= minCoherence &&
                 node.radius * node.radius < lod * lod * dot(v, v)) {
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
    float capRadius = viewDisk(p, n, occluderPositionArea.xyz, occluderNormal,
                               occluderPositionArea.w, bunnellSolidAngle, dir);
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
      vec3 qa = receiverPosition[regions[j]].xyz - p,
           qb = receiverPosition[regions[j + 1u]].xyz - p;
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
      float blend =
          clamp(dist / diskRadius - (nearFieldRadii - 1.0), 0.0, 1.0);  // 0: exact, 1: disk
      if (blend > 0.0) {
        vec3 farDir = capRadius > 0.0 ? dir : vec3(0.0);
        float farOmega = capRadius > 0.0 ? capSolidAngle(capRadius) : 0.0;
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
        capRadius = capRadiusOf(omega);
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
      float g = angleBetween(dir, axis);
      float o = min(1.0, capIntersection(capRadius, coneRadius, g) / capSolidAngle(coneRadius));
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
      float g = angleBetween(dir, cb.xyz);  // both in tangent space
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
    float gs = angleBetween(dir, sc.xyz); \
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
    lightVisibility[lightBase + l] = combineMode == 0u   ? a
                                     : combineMode == 2u ? exp(-a)
                                                         : max(0.0, 1.0 - a);
  }
  if (!lightsOnly) atomicAdd(nodesVisited, visited);  // an integer atomic: exact in any order
}
