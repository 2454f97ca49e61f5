// Disks (disks.h): one per welded vertex, a third of the area of the triangles around it,
// the area-weighted normal; seams welded, degenerate triangles skipped.
#include "envlight/occlusion/disks.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "envlight/occlusion/scenes.h"

namespace envlight {
namespace {

double totalArea(const Mesh& m) {
  double a = 0.0;
  for (const glm::uvec3& t : m.triangles) {
    a += 0.5 * glm::length(glm::cross(glm::dvec3(m.positions[t.y] - m.positions[t.x]),
                                      glm::dvec3(m.positions[t.z] - m.positions[t.x])));
  }
  return a;
}

TEST(Disks, OnePerPositionWithAThirdOfTheArea) {
  const Mesh shapes = makeShapes();
  const DiskSet disks = buildDisks(shapes.positions, shapes.triangles);
  double sum = 0.0;
  for (float a : disks.area) sum += a;
  EXPECT_NEAR(sum, totalArea(shapes), 1e-4 * totalArea(shapes));
  EXPECT_EQ(disks.degenerateTriangles, 0u);
  // The box's faces repeat their edge vertices: welded, there are fewer disks than vertices.
  EXPECT_LT(disks.size(), shapes.vertexCount());
  for (const glm::vec3& n : disks.normal) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(Disks, SeamVerticesWeldAndDegenerateTrianglesAreSkipped) {
  // Two triangles of a unit square whose shared edge is duplicated (a UV seam), plus a
  // zero-area triangle.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0},  {1, 0, -1},
                                    {0, 0, 0}, {1, 0, -1}, {0, 0, -1}};
  const std::vector<glm::uvec3> t = {{0, 1, 2}, {3, 4, 5}, {0, 3, 1}};
  const DiskSet disks = buildDisks(p, t);
  EXPECT_EQ(disks.size(), 4u);
  EXPECT_EQ(disks.degenerateTriangles, 1u);
  EXPECT_EQ(disks.diskOfVertex[0], disks.diskOfVertex[3]);
  float sum = 0.0f;
  for (float a : disks.area) sum += a;
  EXPECT_NEAR(sum, 1.0f, 1e-6f);
  for (const glm::vec3& n : disks.normal) EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

}  // namespace
}  // namespace envlight
