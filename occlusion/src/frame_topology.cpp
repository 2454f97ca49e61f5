#include "envlight/occlusion/frame_topology.h"

#include <algorithm>

namespace envlight {

DiskAdjacency buildDiskAdjacency(const std::vector<glm::uvec3>& triangles,
                                 const std::vector<std::uint32_t>& diskOfVertex,
                                 std::size_t diskCount) {
  DiskAdjacency adj;
  adj.offset.assign(diskCount + 1, 0u);
  auto welded = [&](const glm::uvec3& t) {
    const std::uint32_t a = diskOfVertex[t.x], b = diskOfVertex[t.y], c = diskOfVertex[t.z];
    return a == b || b == c || a == c;
  };
  // Counting sort by disk, filled in ascending triangle order.
  for (const glm::uvec3& t : triangles) {
    if (welded(t)) continue;
    for (int i = 0; i < 3; ++i) ++adj.offset[diskOfVertex[t[i]] + 1];
  }
  for (std::size_t d = 0; d < diskCount; ++d) adj.offset[d + 1] += adj.offset[d];
  adj.triangle.resize(adj.offset[diskCount]);
  std::vector<std::uint32_t> fill(adj.offset.begin(), adj.offset.end() - 1);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (welded(triangles[t])) continue;
    for (int i = 0; i < 3; ++i)
      adj.triangle[fill[diskOfVertex[triangles[t][i]]]++] = std::uint32_t(t);
  }
  adj.representative.assign(diskCount, 0u);
  for (std::size_t v = 0; v < diskOfVertex.size(); ++v)
    adj.representative[diskOfVertex[v]] = std::uint32_t(v);
  return adj;
}

TreeLevels treeLevels(const DiskTree& tree) {
  TreeLevels levels;
  const std::size_t n = tree.nodeCount();
  if (n == 0) return levels;
  std::vector<std::uint32_t> depth(n, 0u);
  std::uint32_t deepest = 0;
  for (std::size_t i = 0; i < n; ++i) {  // pre-order: parents come before children
    deepest = std::max(deepest, depth[i]);
    if (tree.isLeaf(i)) continue;
    depth[i + 1] = depth[i] + 1;
    depth[tree.secondChild[i]] = depth[i] + 1;
  }
  levels.offset.assign(deepest + 2, 0u);
  for (std::uint32_t d : depth) ++levels.offset[d + 1];
  for (std::size_t l = 0; l <= deepest; ++l) levels.offset[l + 1] += levels.offset[l];
  levels.node.resize(n);
  std::vector<std::uint32_t> fill(levels.offset.begin(), levels.offset.end() - 1);
  for (std::size_t i = 0; i < n; ++i) levels.node[fill[depth[i]]++] = std::uint32_t(i);
  return levels;
}

}  // namespace envlight
