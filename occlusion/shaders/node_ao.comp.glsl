#version 450 core
// Bunnell's second pass needs each occluder's own AO (occlusion.h, CombineMode::Bunnell):
// one level of occlusion.cpp's nodeMeanOfDisks, line for line. Leaves copy their disk's
// first-pass AO, inner nodes take the area-weighted mean of their two children, which the
// previous dispatch (one level deeper) has finished, as refit.comp.glsl merges positions.
layout(local_size_x = 64) in;

struct Node {
  vec4 positionArea;
  vec4 normalCoherence;
  float radius;
  uint skip;
  int disk;
  uint secondChild;
};
layout(std430, binding = 0) readonly buffer Nodes { Node nodes[]; };
// node indices, level by level
layout(std430, binding = 3) readonly buffer LevelNodes { uint levelNode[]; };
// per disk, the first pass
layout(std430, binding = 8) readonly buffer Ao { float ao[]; };
layout(std430, binding = 16) buffer NodeAo { float nodeAo[]; };

uniform uint levelFirst;
uniform uint levelCount;

void main() {
  uint j = gl_GlobalInvocationID.x;
  if (j >= levelCount) return;
  uint i = levelNode[levelFirst + j];
  int disk = nodes[i].disk;
  if (disk >= 0) {
    nodeAo[i] = ao[disk];
    return;
  }
  uint a = i + 1u, b = nodes[i].secondChild;
  // `precise`: no fused multiply-add, so the GPU rounds as the CPU does.
  float areaA = nodes[a].positionArea.w, areaB = nodes[b].positionArea.w;
  precise float area = areaA + areaB;
  precise float wa = area > 0.0 ? areaA / area : 0.5, wb = 1.0 - wa;
  precise float mean = wa * nodeAo[a] + wb * nodeAo[b];
  nodeAo[i] = mean;
}
