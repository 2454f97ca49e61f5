#version 450 core
// One level of the bottom-up tree refit (disk_tree.cpp's refit, line for line): leaves
// copy their disk, inner nodes merge their two children, which the previous dispatch
// (one level deeper) has finished. One dispatch per level, deepest first.
layout(local_size_x = 64) in;

struct Node {
  vec4 positionArea;
  vec4 normalCoherence;
  float radius;
  uint skip;
  int disk;
  uint secondChild;
};
layout(std430, binding = 0) buffer Nodes { Node nodes[]; };
layout(std430, binding = 1) readonly buffer DiskPositions { vec4 diskPosition[]; };  // xyz; w: area
layout(std430, binding = 2) readonly buffer DiskNormals { vec4 diskNormal[]; };
// node indices, level by level
layout(std430, binding = 3) readonly buffer LevelNodes { uint levelNode[]; };

uniform uint levelFirst;
uniform float reachShare;  // disks.h's kReachShare, set by the host
uniform uint levelCount;

const float PI = 3.14159265358979323846;

void main() {
  uint j = gl_GlobalInvocationID.x;
  if (j >= levelCount) return;
  uint i = levelNode[levelFirst + j];
  Node node = nodes[i];
  if (node.disk >= 0) {
    vec4 pa = diskPosition[node.disk];
    node.positionArea = pa;
    node.normalCoherence = vec4(diskNormal[node.disk].xyz, 1.0);
    // disks.h's leafRadius; diskNormal's w is the disk's reach.
    node.radius = max(sqrt(pa.w / PI), reachShare * diskNormal[node.disk].w);
  } else {
    Node a = nodes[i + 1u], b = nodes[node.secondChild];
    // `precise`: no fused multiply-add, so the GPU rounds as the CPU does.
    float areaA = a.positionArea.w, areaB = b.positionArea.w;
    precise float area = areaA + areaB;
    precise float wa = area > 0.0 ? areaA / area : 0.5, wb = 1.0 - wa;
    precise vec3 centre = wa * a.positionArea.xyz + wb * b.positionArea.xyz;
    // The children's normals weighted by area and coherence (disk_tree.cpp).
    precise vec3 sum = areaA * a.normalCoherence.w * a.normalCoherence.xyz +
                       areaB * b.normalCoherence.w * b.normalCoherence.xyz;
    precise float len = length(sum);
    node.positionArea = vec4(centre, area);
    node.normalCoherence =
        vec4(len > 0.0 ? sum / len : vec3(0.0, 1.0, 0.0), area > 0.0 ? min(1.0, len / area) : 0.0);
    precise float ra = length(a.positionArea.xyz - centre) + a.radius,
                  rb = length(b.positionArea.xyz - centre) + b.radius;
    node.radius = max(ra, rb);
  }
  nodes[i] = node;
}
