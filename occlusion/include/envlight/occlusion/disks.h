// The disk approximation of a mesh (paper, sec. 2): one disk per vertex, with the
// vertex's position and normal and a third of the area of the triangles around it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace envlight {

// Disks, one per distinct vertex position: vertices the mesh splits at UV or normal
// seams share one disk, so a seam neither occludes twice nor leaks.
struct DiskSet {
  std::vector<glm::vec3> position;
  std::vector<glm::vec3> normal;  // unit; area-weighted over the welded vertex's faces
  std::vector<float> area;        // a third of the incident triangles' areas
  // How far the disk's piece of mesh (disk_regions.h) reaches from its centre: the farthest
  // midpoint of an incident edge or centroid of an incident triangle. About 1.1 disk
  // radii on a regular mesh, far more at the tip of a long, thin triangle. May be empty
  // (disks made by hand): read as 0.
  std::vector<float> reach;
  std::vector<std::uint32_t> diskOfVertex;  // mesh vertex -> disk
  std::size_t degenerateTriangles = 0;      // zero-area triangles, skipped
  std::size_t size() const { return position.size(); }
};

// The welding (which vertices share a disk) for the rest pose: built once.
std::vector<std::uint32_t> weldByPosition(const std::vector<glm::vec3>& positions,
                                          std::size_t* diskCount = nullptr);

// Disks for `positions` (any pose) with a fixed welding. Positions must be finite
// (validateMesh); degenerate triangles contribute nothing and are counted.
DiskSet buildDisks(const std::vector<glm::vec3>& positions,
                   const std::vector<glm::uvec3>& triangles,
                   const std::vector<std::uint32_t>& diskOfVertex, std::size_t diskCount);

// Convenience: weld by the given positions and build.
DiskSet buildDisks(const std::vector<glm::vec3>& positions,
                   const std::vector<glm::uvec3>& triangles);

// A disk's radius as the tree bounds it (disk_tree.h's leaf radius) and as the union
// kernel's near field measures distance by (union_occlusion.cpp): its own radius,
// sqrt(area / pi), or kReachShare of its piece's reach where that is larger, so that a
// sliver's disk, whose piece runs far past its round disk, is opened and rasterised when
// a receiver comes near the piece rather than its centre. A share rather than the whole
// reach leaves a regular mesh (reach about 1.1 radii) as it was; docs/design.md, "The
// union kernel", gives the measurements. refit.comp.glsl holds the same rule, given this
// share as a uniform.
inline constexpr float kReachShare = 0.7f;
float leafRadius(const DiskSet& disks, std::size_t d);

}  // namespace envlight
