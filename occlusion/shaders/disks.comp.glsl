#version 450 core
// The disks of the deformed mesh (paper, sec. 2; disks.cpp's buildDisks): per disk the
// position of its vertex, the area-weighted normal of its incident triangles and a third
// of their area. Each invocation gathers its own triangles from a CSR adjacency built
// once on the CPU (triangles in ascending order, as buildDisks visits them), so the sums
// have a fixed order and need no float atomics: the result is deterministic. The sums
// are in double, as buildDisks computes them: a disk's normal decides its receiver's
// tangent frame, which jumps where |n.x| crosses cos 30 degrees (directions.h), so a
// normal one float ulp off there permutes the cells. In double (and `precise`, no
// fused multiply-add) the disks come out as the CPU's, bit for bit on llvmpipe. The pass
// is light (a handful of triangles per disk), so fp64's cost on consumer GPUs is small.
layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Positions { vec4 position[]; };     // per mesh vertex
// xyz; w: area
layout(std430, binding = 1) writeonly buffer DiskPositions { vec4 diskPosition[]; };
layout(std430, binding = 2) writeonly buffer DiskNormals { vec4 diskNormal[]; };
// 3 vertex indices each
layout(std430, binding = 3) readonly buffer Triangles { uint corner[]; };
// diskCount + 1
layout(std430, binding = 4) readonly buffer AdjacencyOffsets { uint firstIncident[]; };
layout(std430, binding = 5) readonly buffer Adjacency { uint incident[]; };      // triangle indices
layout(std430, binding = 6) readonly buffer Representative { uint vertexOfDisk[]; };

uniform uint diskCount;

void main() {
  uint d = gl_GlobalInvocationID.x;
  if (d >= diskCount) return;
  precise dvec3 normalSum = dvec3(0.0);
  precise double area = 0.0, reach = 0.0;
  dvec3 centre = dvec3(position[vertexOfDisk[d]].xyz);
  uint end = firstIncident[d + 1u];
  for (uint j = firstIncident[d]; j < end; ++j) {
    uint t = incident[j] * 3u;
    dvec3 a = dvec3(position[corner[t]].xyz), b = dvec3(position[corner[t + 1u]].xyz),
          c = dvec3(position[corner[t + 2u]].xyz);
    precise dvec3 u = b - a, v = c - a;
    precise dvec3 twice =
        dvec3(u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x);  // glm::cross
    precise double twiceArea = sqrt(twice.x * twice.x + twice.y * twice.y + twice.z * twice.z);
    if (twiceArea == 0.0) continue;  // degenerate in this pose: contributes nothing
    normalSum += twice;
    area += twiceArea / 6.0;  // a third of the triangle's area
    // disks.cpp's reach: the farthest edge midpoint or centroid of its pieces.
    precise dvec3 ma = 0.5 * (a - centre), mb = 0.5 * (b - centre), mc = 0.5 * (c - centre);
    precise dvec3 g = (a + b + c) / 3.0 - centre;
    reach = max(reach, max(max(sqrt(dot(ma, ma)), sqrt(dot(mb, mb))),
                           max(sqrt(dot(mc, mc)), sqrt(dot(g, g)))));
  }
  precise double len =
      sqrt(normalSum.x * normalSum.x + normalSum.y * normalSum.y + normalSum.z * normalSum.z);
  diskPosition[d] = vec4(position[vertexOfDisk[d]].xyz, float(area));
  diskNormal[d] = vec4(len > 0.0 ? vec3(normalSum / len) : vec3(0.0, 1.0, 0.0), float(reach));
}
