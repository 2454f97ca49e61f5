// What the GPU frame pipeline precomputes once on the CPU so that its per-frame passes
// are gathers with a fixed order (no float atomics, deterministic results).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/occlusion/disk_tree.h"

namespace envlight {

// Disk-to-triangle adjacency in CSR form: the triangles of disk d are
// triangle[offset[d] .. offset[d + 1]), ascending, the order in which buildDisks adds
// them. Triangles with two corners welded into one disk are left out (buildDisks skips
// them in every pose). `representative[d]` is the vertex whose position the disk takes:
// the last one welded into it, as buildDisks assigns.
struct DiskAdjacency {
  std::vector<std::uint32_t> offset;  // diskCount + 1
  std::vector<std::uint32_t> triangle;
  std::vector<std::uint32_t> representative;
};

DiskAdjacency buildDiskAdjacency(const std::vector<glm::uvec3>& triangles,
                                 const std::vector<std::uint32_t>& diskOfVertex,
                                 std::size_t diskCount);

// The tree's nodes grouped by depth: level L is node[offset[L] .. offset[L + 1]). A
// node's children are one level deeper, so refitting the levels deepest first needs one
// dispatch per level and no synchronisation within one.
struct TreeLevels {
  std::vector<std::uint32_t> offset;  // levels + 1
  std::vector<std::uint32_t> node;
  std::size_t levels() const { return offset.empty() ? 0 : offset.size() - 1; }
};

TreeLevels treeLevels(const DiskTree& tree);

}  // namespace envlight
