#version 450 core
#include "light_cap.glsl"
// The union kernel on the GPU (docs/design.md, "The union kernel"): the CPU's
// occlusion/src/union_occlusion.cpp and union_kernel.h, occluder for occluder, with the
// per-sub-direction coverage from union_coverage.glsl, the one source both include. The
// traversal, the resumable budget and the bindings are occlusion.comp.glsl's; what
// differs is what an occluder marks: sub-directions, which saturate per side, instead of
// whole cells. The host (gpu_occlusion_pass.cpp) runs this program for
// CoverageKernel::Union and uploads the sub-directions (sub_directions.h) in the cell
// tables' bindings.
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
// Per sub-direction, cell-major (sub_directions.h): xyz its tangent-space direction, w yb.
layout(std430, binding = 3) readonly buffer SubCells { vec4 subCell[]; };
layout(std430, binding = 4) readonly buffer SubOmega { float subSine[]; };  // sb
// xyz: the cell's centre
layout(std430, binding = 5) readonly buffer CellBound { vec4 cellDirBound[]; };
// Visibility per receiver and cell, then the accumulators: one float per receiver, cell
// and sub-direction for the occluders facing the receiver (from receiverCount x cellCount
// on), then as many for those facing away.
layout(std430, binding = 6) buffer Visibility { float visibility[]; };
layout(std430, binding = 7) readonly buffer ReceiverList {
  uint dispatchGroups[3];
  uint listCount;
  uint receiverIndex[];
};
layout(std430, binding = 8) writeonly buffer Ao { float ao[]; };
layout(std430, binding = 9) buffer Stats { uint nodesVisited; uint unfinished; };
// occlusion.comp.glsl's cursor; a quad's coverage goes straight to the accumulators, so
// resuming inside a near-field piece needs only where in it (`region`).
struct Cursor {
  uint node;
  uint region;
  float unused0;
  float unused1;
  vec4 unused2;
};
layout(std430, binding = 17) buffer Cursors { Cursor cursor[]; };
const uint DONE = 0xffffffffu;
layout(std430, binding = 18) readonly buffer Regions { uint regions[]; };
// Per receiver and light the visibility, then kConeSamples accumulators per receiver and
// light for each side, as Visibility.
layout(std430, binding = 14) buffer LightVisibility { float lightVisibility[]; };
// z / w: cos / sin of its bound
layout(std430, binding = 15) readonly buffer CellCaps { vec4 cellCap[]; };
layout(std430, binding = 16) readonly buffer NodeAo { float nodeAo[]; };  // unused: no Bunnell pass

uniform uint receiverCount;
uniform uint nodeCount;
uniform uint cellCount;
uniform uint perCell;    // sub-directions per cell
uniform uint cellSide;   // cells per side of the square grid
uniform uint blendSide;  // cells per side of a blend block (sub_directions.h)
uniform float lod;
uniform float minCoherence;
uniform uint combineMode;  // 1 sum, 3 sides (the union kernel's two)
uniform bool useReceiverList;
uniform uint workBudget;
uniform bool exactNearField;
uniform bool bunnellSolidAngle;
uniform float nearFieldRadii;
uniform bool lightsOnly;
uniform uvec2 lightQuery;

bool queried(uint l) {
  return !lightsOnly || ((l < 32u ? lightQuery.x >> l : lightQuery.y >> (l - 32u)) & 1u) != 0u;
}

#include "kernel.glsl"
#define ENVLIGHT_FN
#include "union_coverage.glsl"

const uint kConeSamples = 16u;  // union_occlusion.h

// union_coverage.glsl's coneReaches, for a cone's axis u and a cell's centre.
bool coneTouches(vec3 u, float ca, float sa, vec3 cellDir, float cb, float sb) {
  return coneReaches(dot(u, cellDir), ca, sa, cb, sb);
}

// directions.cpp's tangentFrame.
void tangentFrame(vec3 n, out vec3 t, out vec3 b) {
  vec3 reference = abs(n.x) < 0.8660254 ? vec3(1, 0, 0) : vec3(0, 0, 1);
  t = normalize(reference - dot(reference, n) * n);
  b = cross(n, t);
}

// directions.cpp's concentricSquareToDisk.
vec2 concentricSquareToDisk(vec2 u) {
  vec2 q = 2.0 * u - vec2(1.0);
  if (q.x == 0.0 && q.y == 0.0) return vec2(0.0);
  float r, theta;
  if (abs(q.x) > abs(q.y)) {
    r = q.x;
    theta = (PI / 4.0) * (q.y / q.x);
  } else {
    r = q.y;
    theta = PI / 2.0 - (PI / 4.0) * (q.x / q.y);
  }
  return r * vec2(cos(theta), sin(theta));
}

// union_occlusion.cpp's makeConeSamples: sample j of a cone (world space).
vec3 coneSample(uint j, vec3 axis, float oneMinusCos, vec3 t, vec3 b) {
  vec2 disk =
      concentricSquareToDisk(vec2((float(j % 4u) + 0.5) / 4.0, (float(j / 4u) + 0.5) / 4.0));
  float rho2 = dot(disk, disk), rho = sqrt(rho2);
  float y = rho2 * oneMinusCos, cosTheta = 1.0 - y, sinTheta = sqrt(max(0.0, y * (2.0 - y)));
  vec2 dir2 = rho > 0.0 ? disk / rho : vec2(1.0, 0.0);
  return normalize(cosTheta * axis + sinTheta * (dir2.x * t + dir2.y * b));
}

// The cells a cone (unit axis u in the tangent frame, cos / sin of its radius) can reach,
// as a mask of up to 64 bits, and the next of them in ascending order (the CPU's order).
uvec2 touchedCells(vec3 u, float ca, float sa) {
  uvec2 touched = uvec2(0u);
  for (uint k = 0u; k < cellCount; ++k) {
    if (coneTouches(u, ca, sa, cellDirBound[k].xyz, cellCap[k].z, cellCap[k].w)) {
      if (k < 32u) touched.x |= 1u << k;
      else touched.y |= 1u << (k - 32u);
    }
  }
  return touched;
}

uint nextCell(inout uvec2 touched) {
  if (touched.x != 0u) {
    uint k = uint(findLSB(touched.x));
    touched.x &= touched.x - 1u;
    return k;
  }
  uint k = 32u + uint(findLSB(touched.y));
  touched.y &= touched.y - 1u;
  return k;
}

// The receiver, its frame and where its accumulators are.
vec3 p, n, tFrame, bFrame;
uint frontBase, backBase;          // cell accumulators: + k * perCell + q
uint lightFrontBase, lightBackBase;  // light accumulators: + l * kConeSamples + j
bool sides;
vec3 probe;  // the receiver's disk centre; p is lifted off it (receiverLift)

// The light's cone as the CPU's coneVisibility takes it (coneQueryRadius, capSolidAngle).
// Seen from the receiver's disk centre, `probe`, as the CPU's callers give the cones.
void lightCone(uint l, out vec3 axis, out float radius, out float oneMinusCos) {
  vec3 irradiance;
  lightCap(l, probe, axis, radius, irradiance);
  radius = max(radius, 0.25 * PI / 180.0);
  oneMinusCos = capSolidAngle(radius) / (2.0 * PI);
}

// union_occlusion.cpp's Raster::cap: a cap of solid angle omega about dirWorld.
void addCap(vec3 dirWorld, float omega, bool facing, float weight, inout uint work) {
  float ya = min(2.0, omega / (2.0 * PI));
  float sa = capSine(omega), ca = 1.0 - ya;
  bool back = sides && !facing;
  if (!lightsOnly) {
    vec3 w = vec3(dot(dirWorld, tFrame), dot(dirWorld, bFrame), dot(dirWorld, n));
    uvec2 touched = touchedCells(w, ca, sa);
    work += cellCount + 1u;
    while ((touched.x | touched.y) != 0u) {
      uint k = nextCell(touched);
      uint base = (back ? backBase : frontBase) + k * perCell;
      for (uint q = 0u; q < perCell; ++q) {
        vec4 s = subCell[k * perCell + q];
        visibility[base + q] +=
            weight * capSubCoverage(dot(w, s.xyz), ya, sa, s.w, subSine[k * perCell + q]);
      }
      work += perCell + 1u;
    }
  }
  for (uint l = 0u; l < lightCount; ++l) {
    if (!queried(l)) continue;
    vec3 axis;
    float radius, oneMinusCos;
    lightCone(l, axis, radius, oneMinusCos);
    float yb = oneMinusCos / float(kConeSamples), sb = sqrt(max(0.0, yb * (2.0 - yb)));
    float bound = min(PI, radius + acosAccurate(1.0 - yb) + 1e-3);
    if (!coneTouches(dirWorld, ca, sa, axis, cos(bound), sin(bound))) continue;
    vec3 lt, lb;
    tangentFrame(axis, lt, lb);
    uint base = (back ? lightBackBase : lightFrontBase) + l * kConeSamples;
    for (uint j = 0u; j < kConeSamples; ++j) {
      vec3 s = coneSample(j, axis, oneMinusCos, lt, lb);
      lightVisibility[base + j] += weight * capSubCoverage(dot(dirWorld, s), ya, sa, yb, sb);
    }
    work += kConeSamples + 1u;
  }
  work += lightCount + 1u;
}

// union_kernel.h's viewQuad and rasterQuad, for the cells and the queried lights. Corners
// relative to the receiver, world frame.
// `lights`: false for the receiver's own piece, which only the cells see (receiverLift).
void addQuad(vec3 a, vec3 b, vec3 c, vec3 d, float weight, bool lights, inout uint work) {
  if (dot(a, n) <= 0.0 && dot(b, n) <= 0.0 && dot(c, n) <= 0.0 && dot(d, n) <= 0.0) return;
  float la = length(a), lb = length(b), lc = length(c), ld = length(d);
  if (!(la > 0.0 && lb > 0.0 && lc > 0.0 && ld > 0.0)) return;
  float det = dot(a, cross(b, c));
  if (!(abs(det) > 1e-6 * la * lb * lc)) return;
  bool back = sides && !(det < 0.0);
  float sgn = det < 0.0 ? -1.0 : 1.0;
  vec3 e0 = sgn * normalize(cross(a, b)), e1 = sgn * normalize(cross(b, c));
  vec3 e2 = sgn * normalize(cross(c, d)), e3 = sgn * normalize(cross(d, a));
  vec3 ua = a / la, ub = b / lb, uc = c / lc, ud = d / ld;
  vec3 sum = ua + ub + uc + ud;
  float ls = length(sum);
  vec3 axis = ls > 0.0 ? sum / ls : vec3(0.0, 0.0, 1.0);
  float leastCos =
      ls > 0.0 ? min(min(dot(axis, ua), dot(axis, ub)), min(dot(axis, uc), dot(axis, ud))) : 1.0;
  float cs = polygonSpread(ls, leastCos);
  float ss = sqrt(max(0.0, 1.0 - cs * cs));
  if (!lightsOnly) {
    // Into the tangent frame, as the CPU's Frame does to the corners.
    vec3 axisL = vec3(dot(axis, tFrame), dot(axis, bFrame), dot(axis, n));
    vec3 f0 = vec3(dot(e0, tFrame), dot(e0, bFrame), dot(e0, n)),
         f1 = vec3(dot(e1, tFrame), dot(e1, bFrame), dot(e1, n));
    vec3 f2 = vec3(dot(e2, tFrame), dot(e2, bFrame), dot(e2, n)),
         f3 = vec3(dot(e3, tFrame), dot(e3, bFrame), dot(e3, n));
    uvec2 touched = touchedCells(axisL, cs, ss);
    work += cellCount + 1u;
    while ((touched.x | touched.y) != 0u) {
      uint k = nextCell(touched);
      uint base = (back ? backBase : frontBase) + k * perCell;
      for (uint q = 0u; q < perCell; ++q) {
        vec3 s = subCell[k * perCell + q].xyz;
        float e = min(min(dot(f0, s), dot(f1, s)), min(dot(f2, s), dot(f3, s)));
        visibility[base + q] += weight * quadConeCoverage(e, dot(axisL, s), cs, ss);
      }
      work += perCell + 1u;
    }
  }
  for (uint l = 0u; l < (lights ? lightCount : 0u); ++l) {
    if (!queried(l)) continue;
    vec3 lightAxis;
    float radius, oneMinusCos;
    lightCone(l, lightAxis, radius, oneMinusCos);
    float yb = oneMinusCos / float(kConeSamples);
    float bound = min(PI, radius + acosAccurate(1.0 - yb) + 1e-3);
    if (!coneTouches(axis, cs, ss, lightAxis, cos(bound), sin(bound))) continue;
    vec3 lt, lb;
    tangentFrame(lightAxis, lt, lb);
    uint base = (back ? lightBackBase : lightFrontBase) + l * kConeSamples;
    for (uint j = 0u; j < kConeSamples; ++j) {
      vec3 s = coneSample(j, lightAxis, oneMinusCos, lt, lb);
      float e = min(min(dot(e0, s), dot(e1, s)), min(dot(e2, s), dot(e3, s)));
      lightVisibility[base + j] += weight * quadConeCoverage(e, dot(axis, s), cs, ss);
    }
    work += kConeSamples + 1u;
  }
  work += lightCount + 1u;
}

void main() {
  uint r = gl_GlobalInvocationID.x;
  if (useReceiverList) {
    if (r >= listCount) return;
    r = receiverIndex[r];
  }
  if (r >= receiverCount) return;
  n = receiverNormal[r].xyz;
  probe = receiverPosition[r].xyz;
  // union_occlusion.cpp's liftedReceiver.
  p = receiverPosition[r].xyz + (exactNearField ? receiverLift(receiverPosition[r].w) : 0.0) * n;
  tangentFrame(n, tFrame, bFrame);
  // Lifted, a receiver's cells see its own piece too (union_coverage.glsl's receiverLift).
  int self = exactNearField ? -1 : int(r);
  sides = combineMode == 3u;
  uint cellSubs = cellCount * perCell, lightSubs = lightCount * kConeSamples;
  frontBase = receiverCount * cellCount + r * cellSubs;
  backBase = frontBase + receiverCount * cellSubs;
  lightFrontBase = receiverCount * lightCount + r * lightSubs;
  lightBackBase = lightFrontBase + receiverCount * lightSubs;

  uint i = cursor[r].node;
  if (i == DONE) return;
  uint resumeRegion = cursor[r].region;
  uint work = 0u;
  if (i == 0u && resumeRegion == 0u) {
    for (uint q = 0u; q < (lightsOnly ? 0u : cellSubs); ++q) {
      visibility[frontBase + q] = 0.0;
      visibility[backBase + q] = 0.0;
    }
    for (uint l = 0u; l < lightCount; ++l) {
      for (uint j = 0u; j < (queried(l) ? kConeSamples : 0u); ++j) {
        lightVisibility[lightFrontBase + l * kConeSamples + j] = 0.0;
        lightVisibility[lightBackBase + l * kConeSamples + j] = 0.0;
      }
    }
    work = (lightsOnly ? 0u : cellSubs) + lightCount * (kConeSamples + 1u) + 2u;
  }

  uint visited = 0u;
  bool suspended = false;
  uint regionNext = 0u;
  // Every dispatch takes at least one step of the traversal, whatever the budget (the
  // accumulators' clearing alone can spend a small one), so that each makes progress.
  bool stepped = false;
  while (true) {
    uint current = nodeCount;
    while (i < nodeCount) {
      if (++work > workBudget && stepped) break;
      stepped = true;
      Node node = nodes[i];
      vec3 v = node.positionArea.xyz - p;
      if (dot(v, n) < -node.radius) {
        i = node.skip;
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
      suspended = i < nodeCount;
      break;
    }
    work += 2u;
    vec4 occluderPositionArea = nodes[current].positionArea;
    vec3 occluderNormal = nodes[current].normalCoherence.xyz;
    int occluderDisk = nodes[current].disk;
    // union_occlusion.cpp's addOccluder: the near field's pieces within reach, blended
    // into the cap over the last disk radius; else the cap.
    vec3 c = occluderPositionArea.xyz - p;
    // A leaf's radius is disks.h's leafRadius (refit), as union_occlusion.cpp's addOccluder.
    float diskRadius = nodes[current].radius, dist = length(c);
    bool inNearField = exactNearField && occluderDisk >= 0 && dist < nearFieldRadii * diskRadius;
    float capWeight =
        inNearField ? clamp(dist / diskRadius - (nearFieldRadii - 1.0), 0.0, 1.0) : 1.0;
    uint d = inNearField ? uint(occluderDisk) : 0u;
    uint j = inNearField ? regions[d] : 0u, end = inNearField ? regions[d + 1u] : 0u;
    if (resumeRegion != 0u) {
      j = resumeRegion;
      resumeRegion = 0u;
    }
    for (uint first = j; j < end; j += 2u) {
      if (j != first && work >= workBudget) break;
      vec3 qa = receiverPosition[regions[j]].xyz - p,
           qb = receiverPosition[regions[j + 1u]].xyz - p;
      addQuad(c, 0.5 * (c + qa), (c + qa + qb) / 3.0, 0.5 * (c + qb), 1.0 - capWeight,
              occluderDisk != int(r), work);
    }
    if (j < end) {
      regionNext = j;
      i = current;
      suspended = true;
      break;
    }
    ++visited;
    if (!(capWeight > 0.0)) continue;
    vec3 dir;
    float capRadius = viewDisk(p, n, occluderPositionArea.xyz, occluderNormal,
                               occluderPositionArea.w, bunnellSolidAngle, dir);
    if (capRadius <= 0.0) continue;
    bool facing = dot(occluderNormal, p - occluderPositionArea.xyz) >= 0.0;
    addCap(dir, capSolidAngle(capRadius), facing, capWeight, work);
  }
  if (suspended) {
    cursor[r].node = i;
    cursor[r].region = regionNext;
    atomicAdd(unfinished, 1u);
    if (!lightsOnly) atomicAdd(nodesVisited, visited);
    return;
  }
  cursor[r].node = DONE;
  // union_occlusion.cpp's cellVisibilities: cellOccluded per block of blendSide x blendSide
  // cells (union_coverage.glsl's blockCellOccluded), in float, summed in the same order. A
  // cell's union sum waits in its result slot until its block is done.
  if (!lightsOnly) {
    for (uint bj = 0u; bj < cellSide; bj += blendSide) {
      for (uint bi = 0u; bi < cellSide; bi += blendSide) {
        uint iEnd = min(cellSide, bi + blendSide), jEnd = min(cellSide, bj + blendSide);
        float covered = 0.0, frontSum = 0.0, backSum = 0.0;
        uint cells = 0u;
        for (uint cj = bj; cj < jEnd; ++cj) {
          for (uint ci = bi; ci < iEnd; ++ci) {
            uint k = cj * cellSide + ci, o = k * perCell;
            float cellCovered = 0.0, cellFront = 0.0, cellBack = 0.0;
            for (uint q = 0u; q < perCell; ++q) {
              float f = visibility[frontBase + o + q], bk = visibility[backBase + o + q];
              cellCovered += min(1.0, sides ? max(f, bk) : f + bk);
              cellFront += f;
              cellBack += bk;
            }
            visibility[r * cellCount + k] = cellCovered;
            covered += cellCovered;
            frontSum += cellFront;
            backSum += cellBack;
            ++cells;
          }
        }
        float samples = float(cells * perCell);
        float blockUnion = covered / samples;
        float blockOccluded = cellOccluded(
            blockUnion, sides ? max(frontSum, backSum) / samples : (frontSum + backSum) / samples);
        for (uint cj = bj; cj < jEnd; ++cj) {
          for (uint ci = bi; ci < iEnd; ++ci) {
            uint k = cj * cellSide + ci;
            float occluded =
                cells == 1u ? blockOccluded
                            : blockCellOccluded(visibility[r * cellCount + k] / float(perCell),
                                                blockUnion, blockOccluded);
            visibility[r * cellCount + k] = 1.0 - occluded;
          }
        }
      }
    }
    float sum = 0.0;
    for (uint k = 0u; k < cellCount; ++k) sum += visibility[r * cellCount + k];
    ao[r] = sum / float(cellCount);
  }
  for (uint l = 0u; l < lightCount; ++l) {
    if (!queried(l)) continue;
    float occluded = 0.0, frontSum = 0.0, backSum = 0.0;
    for (uint q = 0u; q < kConeSamples; ++q) {
      float f = lightVisibility[lightFrontBase + l * kConeSamples + q];
      float bk = lightVisibility[lightBackBase + l * kConeSamples + q];
      occluded += min(1.0, sides ? max(f, bk) : f + bk);
      frontSum += f;
      backSum += bk;
    }
    float samples = float(kConeSamples);
    lightVisibility[r * lightCount + l] =
        1.0 - cellOccluded(occluded / samples, sides ? max(frontSum, backSum) / samples
                                                     : (frontSum + backSum) / samples);
  }
  if (!lightsOnly) atomicAdd(nodesVisited, visited);
}
