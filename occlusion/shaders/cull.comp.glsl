#version 450 core
// Image-space culling, second pass (paper, sec. 4: the paper renders the vertices as
// points against the depth buffer and writes the survivors to a vertex array). Each disk
// is projected and kept when no surface lies in front of it: its depth against the
// farthest depth of the 3 x 3 pixels around it (a vertex on a silhouette or a grazing
// surface still finds its own triangles there), with a bias in world units for the
// rest. Disks off screen or outside the depth range are dropped. Survivors are appended
// to a compact list with an integer atomic, and every 64th bumps the group count of the
// indirect dispatch that runs the occlusion and shading passes on the list.
layout(local_size_x = 64) in;

layout(std430, binding = 1) readonly buffer DiskPositions { vec4 diskPosition[]; };
layout(std430, binding = 7) buffer ReceiverList {
  uint dispatchGroups[3];
  uint listCount;
  uint receiverIndex[];
};
layout(binding = 0) uniform sampler2D depthMap;

uniform uint diskCount;
uniform mat4 viewProjection;
uniform mat4 inverseViewProjection;
uniform ivec2 viewport;
uniform float worldBias;

float depthAt(ivec2 pixel) {
  return texelFetch(depthMap, clamp(pixel, ivec2(0), viewport - 1), 0).r;
}

void main() {
  uint d = gl_GlobalInvocationID.x;
  if (d >= diskCount) return;
  vec3 p = diskPosition[d].xyz;
  vec4 clip = viewProjection * vec4(p, 1.0);
  if (!(clip.w > 0.0)) return;
  vec3 ndc = clip.xyz / clip.w;
  if (any(greaterThan(abs(ndc), vec3(1.0)))) return;
  ivec2 pixel = clamp(ivec2(floor((ndc.xy * 0.5 + 0.5) * vec2(viewport))), ivec2(0), viewport - 1);
  float farthest = max(max(max(depthAt(pixel + ivec2(-1, -1)), depthAt(pixel + ivec2(0, -1))),
                           max(depthAt(pixel + ivec2(1, -1)), depthAt(pixel + ivec2(-1, 0)))),
                       max(max(depthAt(pixel), depthAt(pixel + ivec2(1, 0))),
                           max(max(depthAt(pixel + ivec2(-1, 1)), depthAt(pixel + ivec2(0, 1))),
                               depthAt(pixel + ivec2(1, 1)))));
  bool visible = ndc.z * 0.5 + 0.5 <= farthest;
  if (!visible) {
    // How far in front the surface is, in world units: unproject the depth on the
    // disk's own ray (window depth is not linear in distance under perspective).
    vec4 q = inverseViewProjection * vec4(ndc.xy, farthest * 2.0 - 1.0, 1.0);
    visible = distance(q.xyz / q.w, p) <= worldBias;
  }
  if (!visible) return;
  uint slot = atomicAdd(listCount, 1u);
  receiverIndex[slot] = d;
  if (slot % 64u == 0u) atomicAdd(dispatchGroups[0], 1u);
}
