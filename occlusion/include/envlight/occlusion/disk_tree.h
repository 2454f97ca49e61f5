// The disk tree (paper, sec. 2): a binary tree over the disks whose inner nodes stand
// for their subtree as one larger disk, so that far groups occlude as one.
//
// Built once, from texture coordinates (the paper's bi-tree: alternating median splits
// in u and v) or from space (median split along the longest axis of the bounds, the
// fallback for meshes without usable UVs). Nodes are stored flat in depth-first
// pre-order with skip pointers (the index after the subtree), ready for stackless
// traversal on the GPU; a node's first child is the next node. `refit` recomputes the
// nodes bottom-up from new disks when the mesh deforms, without rebuilding the topology.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "envlight/occlusion/disks.h"

namespace envlight {

enum class TreeKind { Uv, Spatial };

// "uv" | "spatial"; throws Error(Usage, "--tree").
TreeKind parseTreeKind(const std::string& name);

struct DiskTree {
  // Per node, in pre-order.
  std::vector<glm::vec3> position;  // area-weighted mean of the subtree's disks
  std::vector<glm::vec3> normal;    // unit mean normal (area weighted); +Y when they cancel
  std::vector<float> area;          // summed area
  std::vector<float> coherence;     // |sum a n| / sum a: 1 = all parallel, 0 = cancelling
  std::vector<float> radius;        // bounds every disk of the subtree (centre +- its radius)
  std::vector<std::uint32_t> skip;  // index of the node after this subtree
  std::vector<std::int32_t> disk;   // leaf: its disk; inner node: -1
  std::vector<std::uint32_t> secondChild;  // inner node: index of its second child
  TreeKind kind = TreeKind::Spatial;
  int depth = 0;

  std::size_t nodeCount() const { return position.size(); }
  bool isLeaf(std::size_t i) const { return disk[i] >= 0; }
};

// Builds the topology and fills the nodes from `disks`. With TreeKind::Uv, `uvs` (per
// disk) must be present and not degenerate (all equal); callers check with usableUvs.
DiskTree buildDiskTree(const DiskSet& disks, TreeKind kind, const std::vector<glm::vec2>& uvs = {});

// Whether per-disk UVs can drive a split: present, finite, and spanning a non-zero range.
bool usableUvs(const std::vector<glm::vec2>& uvs, std::size_t diskCount);

// The tree `--tree auto` builds: the uv tree (the paper's) unless the UVs are not usable or
// its nodes are on the whole much looser than the spatial tree's -- overlapping or
// scattered charts put distant disks under one node, which the LOD test then opens for
// nearly every receiver. Looseness: the sum over inner nodes of the squared bounding
// radius, the quantity the LOD test weighs against distance; uv is kept up to
// kAutoTreeLooseness times the spatial tree's. Decide on the rest pose's disks, so every
// frame of an animation gets the same tree.
constexpr double kAutoTreeLooseness = 2.0;
double treeLooseness(const DiskTree& tree);
TreeKind chooseTreeKind(const DiskSet& restDisks, const std::vector<glm::vec2>& uvs);
// The tree `--tree name` asks for ("uv", "spatial", or "auto" as chooseTreeKind, keeping
// the tree it built to choose); throws Error(Usage, "--tree") for another name.
DiskTree buildNamedDiskTree(const std::string& name, const DiskSet& restDisks,
                            const std::vector<glm::vec2>& uvs);

// Per-disk UVs from per-vertex UVs (the first vertex welded into each disk).
std::vector<glm::vec2> diskUvs(const DiskSet& disks, const std::vector<glm::vec2>& vertexUvs);

// Recomputes every node from `disks` (same count as at build), children before parents.
void refit(DiskTree& tree, const DiskSet& disks);

}  // namespace envlight
