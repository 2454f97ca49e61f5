// The disk tree (disk_tree.h): refit after deformation equals a fresh build, coherence
// opens two-sided sheets, and `auto` keeps clean UVs and drops overlapping charts.
#include "envlight/occlusion/disk_tree.h"

#include <gtest/gtest.h>

#include "envlight/core/error.h"
#include "envlight/occlusion/disks.h"
#include "envlight/occlusion/scenes.h"

namespace envlight {
namespace {

TEST(Occlusion, RefitAfterDeformationEqualsAFreshBuild) {
  const Mesh t = makeTwistingTorus(8);
  std::size_t count = 0;
  const auto weld = weldByPosition(t.keyframes[0], &count);
  const DiskSet rest = buildDisks(t.keyframes[0], t.triangles, weld, count);
  DiskTree tree = buildDiskTree(rest, TreeKind::Uv, diskUvs(rest, t.uvs));
  const DiskSet moved = buildDisks(t.keyframes[3], t.triangles, weld, count);
  refit(tree, moved);
  DiskTree fresh = buildDiskTree(rest, TreeKind::Uv, diskUvs(rest, t.uvs));  // same topology
  refit(fresh, moved);
  DiskTree rebuilt =
      buildDiskTree(moved, TreeKind::Uv, diskUvs(moved, t.uvs));  // UV topology does not move
  for (std::size_t i = 0; i < tree.nodeCount(); ++i) {
    EXPECT_EQ(tree.position[i], fresh.position[i]);
    EXPECT_EQ(tree.position[i], rebuilt.position[i]);
    EXPECT_EQ(tree.radius[i], rebuilt.radius[i]);
  }
}

TEST(DiskTree, CoherenceOpensTwoSidedSheets) {
  // Two coincident sheets facing opposite ways: their parents' normals cancel.
  const Mesh plane = makePlane(4, 1.0f);
  DiskSet disks = buildDisks(plane.positions, plane.triangles);
  const std::size_t n = disks.size();
  for (std::size_t i = 0; i < n; ++i) {
    disks.position.push_back(disks.position[i] + glm::vec3(0, 1e-4f, 0));
    disks.normal.push_back(-disks.normal[i]);
    disks.area.push_back(disks.area[i]);
  }
  const DiskTree tree = buildDiskTree(disks, TreeKind::Spatial);
  EXPECT_LT(tree.coherence[0], 0.01f);
  EXPECT_EQ(tree.nodeCount(), 2 * disks.size() - 1);
  // Skip pointers: the root's skip is the end; every node's skip is past its children.
  EXPECT_EQ(tree.skip[0], tree.nodeCount());
  for (std::size_t i = 0; i < tree.nodeCount(); ++i) EXPECT_GT(tree.skip[i], i);
}

TEST(DiskTree, AutoKeepsCleanUvsAndDropsOverlappingCharts) {
  auto choice = [](const Mesh& m) {
    const DiskSet disks = buildDisks(m.positions, m.triangles);
    return chooseTreeKind(disks, diskUvs(disks, m.uvs));
  };
  // One chart per surface: the paper's uv tree.
  EXPECT_EQ(choice(makeTorus()), TreeKind::Uv);
  EXPECT_EQ(choice(makePlane(16, 2.0f)), TreeKind::Uv);
  // The same torus four times, 3 apart, every copy on the same [0, 1]^2: each uv node holds
  // pieces of all four, so its bound spans the scene.
  Mesh copies;
  for (int i = 0; i < 4; ++i)
    appendMesh(copies, makeTorus(), glm::vec3(3.0f * float(i), 0.0f, 0.0f));
  EXPECT_EQ(choice(copies), TreeKind::Spatial);
  {
    const DiskSet disks = buildDisks(copies.positions, copies.triangles);
    const std::vector<glm::vec2> uvs = diskUvs(disks, copies.uvs);
    EXPECT_GT(treeLooseness(buildDiskTree(disks, TreeKind::Uv, uvs)),
              kAutoTreeLooseness * treeLooseness(buildDiskTree(disks, TreeKind::Spatial)));
  }
  // No UVs, or all equal: spatial.
  Mesh bare = makeTorus();
  bare.uvs.clear();
  EXPECT_EQ(choice(bare), TreeKind::Spatial);
  for (glm::vec2& uv : bare.uvs = makeTorus().uvs) uv = glm::vec2(0.5f);
  EXPECT_EQ(choice(bare), TreeKind::Spatial);
  // Named, a tree is built as asked; auto keeps the tree it chose by.
  const DiskSet disks = buildDisks(copies.positions, copies.triangles);
  const std::vector<glm::vec2> uvs = diskUvs(disks, copies.uvs);
  EXPECT_EQ(buildNamedDiskTree("uv", disks, uvs).kind, TreeKind::Uv);
  const DiskTree chosen = buildNamedDiskTree("auto", disks, uvs),
                 spatial = buildDiskTree(disks, TreeKind::Spatial);
  EXPECT_EQ(chosen.kind, TreeKind::Spatial);
  EXPECT_EQ(chosen.position, spatial.position);
  EXPECT_EQ(chosen.skip, spatial.skip);
  EXPECT_THROW(buildNamedDiskTree("octree", disks, uvs), Error);
}

}  // namespace
}  // namespace envlight
