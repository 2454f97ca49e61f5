#include "envlight/occlusion/disk_tree.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"

namespace envlight {

TreeKind parseTreeKind(const std::string& name) {
  if (name == "uv") return TreeKind::Uv;
  if (name == "spatial") return TreeKind::Spatial;
  throwUsageError("--tree", "unknown tree '" + name + "' (uv, spatial)");
}

bool usableUvs(const std::vector<glm::vec2>& uvs, std::size_t diskCount) {
  if (uvs.size() != diskCount || uvs.empty()) return false;
  glm::vec2 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec2& uv : uvs) {
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return false;
    lo = glm::min(lo, uv);
    hi = glm::max(hi, uv);
  }
  return hi.x > lo.x || hi.y > lo.y;
}

double treeLooseness(const DiskTree& tree) {
  double sum = 0.0;
  for (std::size_t i = 0; i < tree.nodeCount(); ++i)
    if (!tree.isLeaf(i)) sum += double(tree.radius[i]) * double(tree.radius[i]);
  return sum;
}

DiskTree buildNamedDiskTree(const std::string& name, const DiskSet& restDisks,
                            const std::vector<glm::vec2>& uvs) {
  if (name != "auto") return buildDiskTree(restDisks, parseTreeKind(name), uvs);
  DiskTree spatial = buildDiskTree(restDisks, TreeKind::Spatial);
  if (!usableUvs(uvs, restDisks.size())) return spatial;
  DiskTree uv = buildDiskTree(restDisks, TreeKind::Uv, uvs);
  return treeLooseness(uv) <= kAutoTreeLooseness * treeLooseness(spatial) ? uv : spatial;
}

TreeKind chooseTreeKind(const DiskSet& restDisks, const std::vector<glm::vec2>& uvs) {
  return buildNamedDiskTree("auto", restDisks, uvs).kind;
}

std::vector<glm::vec2> diskUvs(const DiskSet& disks, const std::vector<glm::vec2>& vertexUvs) {
  if (vertexUvs.size() != disks.diskOfVertex.size()) return {};
  std::vector<glm::vec2> uvs(disks.size(), glm::vec2(0.0f));
  std::vector<char> set(disks.size(), 0);
  for (std::size_t v = 0; v < vertexUvs.size(); ++v) {
    const std::uint32_t d = disks.diskOfVertex[v];
    if (!set[d]) uvs[d] = vertexUvs[v], set[d] = 1;
  }
  return uvs;
}

namespace {

struct Builder {
  const DiskSet& disks;
  const std::vector<glm::vec2>& uvs;
  TreeKind kind;
  DiskTree& tree;
  std::vector<std::uint32_t> order;
  // Spatial keys are positions quantised to 2^-16 of the mesh's extent, so the split
  // does not depend on the last bits of float positions: a uniformly scaled mesh (whose
  // positions round differently) gets the same tree, and with it the same LOD cut.
  glm::vec3 lo{0.0f};
  float invExtent = 1.0f;
  float spatialKey(std::uint32_t d, int a) const {
    return std::floor((disks.position[d][a] - lo[a]) * invExtent * 65536.0f);
  }

  void addNode() {
    tree.position.emplace_back(0.0f);
    tree.normal.emplace_back(0.0f);
    tree.area.push_back(0.0f);
    tree.coherence.push_back(0.0f);
    tree.radius.push_back(0.0f);
    tree.skip.push_back(0);
    tree.disk.push_back(-1);
    tree.secondChild.push_back(0);
  }

  // Builds the subtree over order[begin, end); `axis` alternates u, v for the UV tree.
  void build(std::size_t begin, std::size_t end, int axis, int depth) {
    const std::size_t node = tree.position.size();
    addNode();
    tree.depth = std::max(tree.depth, depth);
    if (end - begin == 1) {
      tree.disk[node] = std::int32_t(order[begin]);
      tree.skip[node] = std::uint32_t(tree.position.size());
      return;
    }
    auto key = [&](std::uint32_t d, int a) -> float {
      return kind == TreeKind::Uv ? uvs[d][a] : spatialKey(d, a);
    };
    int splitAxis = axis;
    if (kind == TreeKind::Spatial) {  // the longest axis of the range's bounds
      glm::vec3 rangeLo(INFINITY), rangeHi(-INFINITY);
      for (std::size_t i = begin; i < end; ++i) {
        const glm::vec3 q(spatialKey(order[i], 0), spatialKey(order[i], 1),
                          spatialKey(order[i], 2));
        rangeLo = glm::min(rangeLo, q);
        rangeHi = glm::max(rangeHi, q);
      }
      const glm::vec3 extent = rangeHi - rangeLo;
      splitAxis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
    }
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + std::ptrdiff_t(begin), order.begin() + std::ptrdiff_t(mid),
                     order.begin() + std::ptrdiff_t(end), [&](std::uint32_t a, std::uint32_t b) {
                       const float ka = key(a, splitAxis), kb = key(b, splitAxis);
                       return ka < kb || (ka == kb && a < b);  // deterministic on ties
                     });
    build(begin, mid, 1 - axis, depth + 1);
    tree.secondChild[node] = std::uint32_t(tree.position.size());
    build(mid, end, 1 - axis, depth + 1);
    tree.skip[node] = std::uint32_t(tree.position.size());
  }
};

}  // namespace

DiskTree buildDiskTree(const DiskSet& disks, TreeKind kind, const std::vector<glm::vec2>& uvs) {
  DiskTree tree;
  tree.kind = kind;
  if (disks.size() == 0) return tree;
  if (kind == TreeKind::Uv && !usableUvs(uvs, disks.size())) {
    throwUsageError(
        "--tree", "the mesh has no usable texture coordinates for a uv tree (use --tree spatial)");
  }
  Builder builder{disks, uvs, kind, tree, std::vector<std::uint32_t>(disks.size())};
  glm::vec3 hi(-INFINITY);
  builder.lo = glm::vec3(INFINITY);
  for (const glm::vec3& p : disks.position)
    builder.lo = glm::min(builder.lo, p), hi = glm::max(hi, p);
  const float extent = std::max({hi.x - builder.lo.x, hi.y - builder.lo.y, hi.z - builder.lo.z});
  builder.invExtent = extent > 0.0f ? 1.0f / extent : 1.0f;
  std::iota(builder.order.begin(), builder.order.end(), 0u);
  builder.build(0, disks.size(), 0, 0);
  refit(tree, disks);
  return tree;
}

void refit(DiskTree& tree, const DiskSet& disks) {
  // Pre-order: every child has a larger index than its parent, so a reverse sweep sees
  // children first.
  for (std::size_t i = tree.nodeCount(); i-- > 0;) {
    if (tree.isLeaf(i)) {
      const auto d = std::size_t(tree.disk[i]);
      tree.position[i] = disks.position[d];
      tree.normal[i] = disks.normal[d];
      tree.area[i] = disks.area[d];
      tree.coherence[i] = 1.0f;
      tree.radius[i] = leafRadius(disks, d);
      continue;
    }
    const std::size_t a = i + 1, b = tree.secondChild[i];
    const float area = tree.area[a] + tree.area[b];
    const float wa = area > 0.0f ? tree.area[a] / area : 0.5f, wb = 1.0f - wa;
    const glm::vec3 centre = wa * tree.position[a] + wb * tree.position[b];
    // Mean normal: the children's normals weighted by area and their own coherence, so
    // the coherence of the parent is that of all its disks together.
    const glm::vec3 sum = tree.area[a] * tree.coherence[a] * tree.normal[a] +
                          tree.area[b] * tree.coherence[b] * tree.normal[b];
    const float len = glm::length(sum);
    tree.position[i] = centre;
    tree.area[i] = area;
    tree.normal[i] = len > 0.0f ? sum / len : glm::vec3(0.0f, 1.0f, 0.0f);
    tree.coherence[i] = area > 0.0f ? std::min(1.0f, len / area) : 0.0f;
    tree.radius[i] = std::max(glm::length(tree.position[a] - centre) + tree.radius[a],
                              glm::length(tree.position[b] - centre) + tree.radius[b]);
  }
}

}  // namespace envlight
