#include "envlight/occlusion/scenes.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"

namespace envlight {
namespace {

// Outward normals: the signed volume of a closed CCW mesh is positive, and each vertex
// normal agrees with its faces' orientation.
double signedVolume(const Mesh& m) {
  double v = 0.0;
  for (const glm::uvec3& t : m.triangles) {
    v += glm::dot(glm::dvec3(m.positions[t.x]),
                  glm::cross(glm::dvec3(m.positions[t.y]), glm::dvec3(m.positions[t.z]))) /
         6.0;
  }
  return v;
}

void expectNormalsAgreeWithWinding(const Mesh& m) {
  const std::vector<glm::vec3> fromFaces = computeVertexNormals(m.positions, m.triangles);
  for (std::size_t i = 0; i < m.normals.size(); ++i) {
    EXPECT_GT(glm::dot(fromFaces[i], m.normals[i]), 0.5f) << m.name << " vertex " << i;
  }
}

TEST(Scenes, TorusHasThePapersVertexCount) {
  const Mesh torus = makeTorus();
  EXPECT_EQ(torus.vertexCount(), 1320u);
  EXPECT_EQ(torus.triangleCount(), 2640u);
  EXPECT_EQ(validateMesh(torus, "torus"), 0u);
  // Volume of a torus: 2 pi^2 R r^2.
  EXPECT_NEAR(signedVolume(torus), 2.0 * M_PI * M_PI * 1.0 * 0.16, 0.02 * 2.0 * M_PI * M_PI * 0.16);
  expectNormalsAgreeWithWinding(torus);
}

TEST(Scenes, ShapesIsAboutThePapersSize) {
  const Mesh shapes = makeShapes();
  EXPECT_NEAR(double(shapes.vertexCount()), 2072.0, 0.05 * 2072.0);
  EXPECT_NEAR(double(shapes.triangleCount()), 4136.0, 0.12 * 4136.0);
  EXPECT_EQ(validateMesh(shapes, "shapes"), 0u);
  expectNormalsAgreeWithWinding(shapes);
}

TEST(Scenes, IcosphereIsClosedAndOutward) {
  const Mesh sphere = makeIcosphere(3);
  EXPECT_EQ(sphere.vertexCount(), 642u);
  EXPECT_EQ(sphere.triangleCount(), 1280u);
  EXPECT_NEAR(signedVolume(sphere), 4.0 / 3.0 * M_PI, 0.02 * 4.0 / 3.0 * M_PI);
  expectNormalsAgreeWithWinding(sphere);
}

TEST(Scenes, TwistingTorusDeformsPeriodically) {
  const Mesh t = makeTwistingTorus(60);
  ASSERT_EQ(t.keyframes.size(), 60u);
  EXPECT_DOUBLE_EQ(t.framesPerSecond, 30.0);
  EXPECT_EQ(t.keyframes[0], t.positions);
  EXPECT_NE(t.keyframes[15], t.keyframes[0]);
  EXPECT_EQ(validateMesh(t, "twisting-torus"), 0u);
  // Standing on its rim: the lowest point touches y = 0.
  EXPECT_NEAR(computeBounds(t.positions).min.y, 0.0f, 1e-5f);
}

TEST(Scenes, UnknownBuiltinIsAUsageError) {
  try {
    makeBuiltinScene("teapot");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(std::string(e.what()).find("torus"), std::string::npos);
  }
}

}  // namespace
}  // namespace envlight
