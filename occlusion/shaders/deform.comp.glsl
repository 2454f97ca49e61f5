#version 450 core
// Keyframe interpolation (MD2, procedural deformers): each vertex blends two consecutive
// keyframes, pose = (1 - t) K[first] + t K[second], as animation.h's interpolatePosition.
// The keyframe pair and weight come from posePhase on the CPU, so both sides blend the
// same pair. Writes the vec4 positions the disk, depth and render passes read.
layout(local_size_x = 64) in;

// frames x vertices x 3, packed
layout(std430, binding = 0) readonly buffer Keyframes { float keyframe[]; };
layout(std430, binding = 1) writeonly buffer Positions { vec4 position[]; };

uniform uint vertexCount;
uniform uint firstFrame;
uniform uint secondFrame;
uniform float weight;

vec3 fetch(uint frame, uint v) {
  uint i = (frame * vertexCount + v) * 3u;
  return vec3(keyframe[i], keyframe[i + 1u], keyframe[i + 2u]);
}

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= vertexCount) return;
  // precise: no fused multiply-add, so the GPU rounds as the CPU reference does.
  precise vec3 p = (1.0 - weight) * fetch(firstFrame, v) + weight * fetch(secondFrame, v);
  position[v] = vec4(p, 1.0);
}
