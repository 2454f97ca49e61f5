// The piece of the mesh each disk stands for (paper, sec. 2: a disk per vertex with a
// third of its triangles' area), as actual geometry: for every triangle (v, a, b) around
// disk v, the quad v, mid(v, a), centroid, mid(v, b) -- the barycentric dual cell, whose
// area is exactly a third of the triangle's. The regions of all disks tile the mesh
// without gaps or overlap, which the round disks do not; near_field.h measures their exact
// solid angle for receivers close to an occluder. Topology only: the corners are taken
// from DiskSet::position of the pose at hand, so one DiskRegions serves every frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace envlight {

struct DiskRegions {
  // The triangles around disk d are others[offset[d] .. offset[d + 1]): the other two
  // disks of each, in the triangle's winding order starting after d.
  std::vector<std::uint32_t> offset;  // disks + 1
  std::vector<glm::uvec2> others;
  std::size_t size() const { return offset.empty() ? 0 : offset.size() - 1; }
};

// From the mesh's triangles and the welding of buildDisks (`diskOfVertex`, `diskCount`
// disks). Triangles whose corners weld to fewer than three disks are skipped, as
// buildDisks skips them (a zero-area triangle whose corners are distinct is kept: its
// region has no solid angle).
DiskRegions buildDiskRegions(const std::vector<glm::uvec3>& triangles,
                             const std::vector<std::uint32_t>& diskOfVertex, std::size_t diskCount);

}  // namespace envlight
