#version 450 core
// Per mesh vertex radiance from its disk's (mesh_shading.cpp: welded vertices share a
// disk), into the buffer the renderer draws from.
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer DiskOfVertex { uint diskOfVertex[]; };
layout(std430, binding = 1) readonly buffer DiskRadiance { vec4 diskRadiance[]; };
layout(std430, binding = 2) writeonly buffer VertexRadiance { vec4 vertexRadiance[]; };
uniform uint vertexCount;
void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= vertexCount) return;
  vertexRadiance[v] = diskRadiance[diskOfVertex[v]];
}
