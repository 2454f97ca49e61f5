#version 450 core
// Linear blend skinning (glTF and FBX skins): p = sum_i w_i J_i p_bind, as skin.h's
// skinPosition, with the joint matrices J_i(t) computed on the CPU each frame
// (jointMatrices). Writes the vec4 positions the disk, depth and render passes read.
layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer BindPositions { vec4 bindPosition[]; };
layout(std430, binding = 1) readonly buffer Joints { uvec4 joints[]; };
layout(std430, binding = 2) readonly buffer Weights { vec4 weights[]; };
layout(std430, binding = 3) readonly buffer JointMatrices { mat4 joint[]; };
layout(std430, binding = 4) writeonly buffer Positions { vec4 position[]; };

uniform uint vertexCount;

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= vertexCount) return;
  vec4 p = vec4(bindPosition[v].xyz, 1.0);
  uvec4 j = joints[v];
  vec4 w = weights[v];
  vec4 s = w.x * (joint[j.x] * p) + w.y * (joint[j.y] * p) + w.z * (joint[j.z] * p) +
           w.w * (joint[j.w] * p);
  position[v] = vec4(s.xyz, 1.0);
}
