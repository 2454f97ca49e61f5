// The stackless traversal of the disk tree (disk_tree.h) that every CPU occlusion pass
// shares (occlusion.cpp, union_occlusion.cpp); occlusion.comp.glsl walks it the same way.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>

#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/disks.h"
#include "envlight/occlusion/occlusion.h"

namespace envlight::detail {

// Visits every occluder a receiver sees at the given LOD: leaves (except `self`) and
// far, coherent inner nodes; stackless, by skip pointers. Returns the count visited.
// `weight` (per node, or null for 1) scales each occluder's coverage: Bunnell's second pass.
// A subtree whose bounding sphere lies wholly below the receiver's tangent plane (normal
// `n`) is skipped: none of its disks can rise above the plane, which the kernel clips at
// (kernel.h, step 2), so it would occlude nothing (exactly: their `above` fraction is 0).
// The occluder gets (position, normal, area, weight, disk): disk is the leaf's disk, -1
// for an inner node.
template <typename F>
std::uint64_t traverse(const DiskTree& tree, const glm::vec3& p, const glm::vec3& n,
                       std::int32_t self, const OcclusionOptions& o,
                       const std::vector<float>* weight, F&& occluder) {
  std::uint64_t visited = 0;
  std::size_t i = 0;
  const std::size_t count = tree.nodeCount();
  while (i < count) {
    const glm::vec3 v = tree.position[i] - p;
    const float r = tree.radius[i];
    if (glm::dot(v, n) < -r) {
      i = tree.skip[i];
      continue;
    }
    if (tree.isLeaf(i)) {
      if (tree.disk[i] != self) {
        occluder(tree.position[i], tree.normal[i], tree.area[i], weight ? (*weight)[i] : 1.0f,
                 tree.disk[i]);
        ++visited;
      }
      i = tree.skip[i];
      continue;
    }
    if (tree.coherence[i] >= o.minCoherence && r * r < o.lod * o.lod * glm::dot(v, v)) {
      occluder(tree.position[i], tree.normal[i], tree.area[i], weight ? (*weight)[i] : 1.0f,
               std::int32_t(-1));
      ++visited;
      i = tree.skip[i];
    } else {
      ++i;
    }
  }
  return visited;
}

// `nodeWeight` per tree node, `diskWeight` per disk (brute force); null: 1. The occluder
// gets (position, normal, area, weight, disk): disk is the leaf's disk index, -1 for a node.
// The tree is walked as seen from `from`, the receiver's point: its disk's centre, where
// its own disk is left out, or with `withSelf` a point lifted off it, which sees its own
// piece of mesh too (union_coverage.glsl's receiverLift).
template <typename F>
std::uint64_t forEachOccluderFrom(const DiskSet& disks, const DiskTree& tree, std::size_t receiver,
                                  const glm::vec3& from, bool withSelf, const OcclusionOptions& o,
                                  const std::vector<float>* nodeWeight,
                                  const std::vector<float>* diskWeight, F&& occluder) {
  const std::int32_t self = withSelf ? std::int32_t(-1) : std::int32_t(receiver);
  if (!o.bruteForce)
    return detail::traverse(tree, from, disks.normal[receiver], self, o, nodeWeight, occluder);
  for (std::size_t d = 0; d < disks.size(); ++d) {
    if (std::int32_t(d) != self) {
      occluder(disks.position[d], disks.normal[d], disks.area[d],
               diskWeight ? (*diskWeight)[d] : 1.0f, std::int32_t(d));
    }
  }
  return withSelf ? disks.size() : disks.size() - 1;
}

template <typename F>
std::uint64_t forEachOccluder(const DiskSet& disks, const DiskTree& tree, std::size_t receiver,
                              const OcclusionOptions& o, const std::vector<float>* nodeWeight,
                              const std::vector<float>* diskWeight, F&& occluder) {
  return forEachOccluderFrom(disks, tree, receiver, disks.position[receiver], false, o, nodeWeight,
                             diskWeight, occluder);
}

}  // namespace envlight::detail
