#include "envlight/occlusion/mesh_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

ErrorKind loadErrorKind(const std::string& path) {
  try {
    loadMesh(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), path);
    return e.kind();
  }
  ADD_FAILURE() << path << " loaded";
  return ErrorKind::Runtime;
}

TEST(MeshIo, BunnyHasTheStanfordCounts) {
  MeshLoadReport report;
  const Mesh bunny = loadMesh(test::sourcePath("meshes/bunny.obj"), &report);
  EXPECT_EQ(bunny.vertexCount(), 1839u);
  EXPECT_EQ(bunny.triangleCount(), 3674u);
  EXPECT_TRUE(bunny.uvs.empty());
  EXPECT_FALSE(report.normalsFromFile);  // the file has none: area-weighted from faces
  EXPECT_FALSE(bunny.animated());
  for (const glm::vec3& n : bunny.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(MeshIo, SydneyHasAllKeyframesWeldedAlike) {
  MeshLoadReport report;
  const Mesh sydney = loadMesh(test::sourcePath("meshes/sydney.md2"), &report);
  EXPECT_EQ(sydney.triangleCount(), 679u);  // the MD2 header's num_tris
  EXPECT_EQ(report.keyframes, 198u);        // its num_frames
  ASSERT_EQ(sydney.keyframes.size(), 198u);
  EXPECT_EQ(sydney.uvs.size(), sydney.vertexCount());
  // MD2 has 342 positions and 456 texture coordinates: welded vertices fall in between.
  EXPECT_GE(sydney.vertexCount(), 342u);
  EXPECT_LE(sydney.vertexCount(), 679u * 3);
  EXPECT_DOUBLE_EQ(sydney.framesPerSecond, 10.0);
  // Y up: a standing character is taller in Y than it is wide in X or deep in Z.
  const Bounds b = computeBounds(sydney.positions);
  const glm::vec3 size = b.max - b.min;
  EXPECT_GT(size.y, size.x);
  EXPECT_GT(size.y, size.z);
  // Frames differ (it is animated) but keep every vertex.
  EXPECT_NE(sydney.keyframes[0], sydney.keyframes[40]);
}

TEST(MeshIo, BadFilesAreInputErrors) {
  const auto dir = test::scratchDir();
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  EXPECT_EQ(loadErrorKind((dir / "missing.obj").string()), ErrorKind::Input);
  EXPECT_EQ(loadErrorKind(write("empty.obj", "")), ErrorKind::Input);
  EXPECT_EQ(loadErrorKind(write("faceless.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")), ErrorKind::Input);
  EXPECT_EQ(loadErrorKind(write("badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")),
            ErrorKind::Input);
  EXPECT_EQ(loadErrorKind(write("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")),
            ErrorKind::Input);
  EXPECT_EQ(
      loadErrorKind(write("garbage.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\n")),
      ErrorKind::Input);
  EXPECT_EQ(loadErrorKind(write("short.md2", "IDP2")), ErrorKind::Input);
}

// assimp 5.2 reads null on this glTF (found by fuzz_mesh: a skin whose inverseBindMatrices
// key is not valid UTF-8, so no check before assimp sees it). It runs in a child process,
// so its crash is this file's error.
TEST(MeshIo, AFileThatCrashesAssimpIsAnInputError) {
  const std::string path = test::sourcePath("tests/bad_input/corpus/skin_assimp_crashes_on.gltf");
  try {
    loadMesh(path);
    ADD_FAILURE() << path << " loaded";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.subject(), path);
    EXPECT_NE(std::string(e.what()).find("cannot read mesh: assimp crashed (signal"),
              std::string::npos)
        << e.what();
  }
}

TEST(MeshIo, ValidObjWithNormalsAndUvsKeepsThem) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "quad.obj").string();
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 1 0 -1\nv 0 0 -1\n"
                         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 1 0\n"
                         "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
  MeshLoadReport report;
  const Mesh quad = loadMesh(path, &report);
  EXPECT_EQ(quad.vertexCount(), 4u);  // corners shared by the two triangles are welded
  EXPECT_EQ(quad.triangleCount(), 2u);
  EXPECT_TRUE(report.normalsFromFile);
  ASSERT_EQ(quad.uvs.size(), 4u);
  for (const glm::vec3& n : quad.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

// Formats beyond OBJ and MD2, from Debian's assimp-testmodels (installed by
// scripts/install-deps): the Khronos textured box (24 vertices: 4 per face, split at
// normal and uv seams; 12 triangles), an FBX box and ASCII/binary PLY cubes (quads
// triangulated).
TEST(MeshIo, GltfFbxAndPlyLoadWithTheirCounts) {
  const std::string models = "/usr/share/assimp/models/";
  struct Case {
    std::string file;
    std::size_t vertices, triangles;
    bool uvs;
  };
  for (const Case& c : {Case{"glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", 24, 12, true},
                        Case{"FBX/box.fbx", 24, 12, false}, Case{"PLY/cube.ply", 8, 12, false},
                        Case{"PLY/cube_binary.ply", 8, 12, false}}) {
    const Mesh m = loadMesh(models + c.file);
    EXPECT_EQ(m.vertexCount(), c.vertices) << c.file;
    EXPECT_EQ(m.triangleCount(), c.triangles) << c.file;
    EXPECT_EQ(!m.uvs.empty(), c.uvs) << c.file;
  }
  // A glTF whose accessor holds infinities is refused, naming the vertex.
  EXPECT_EQ(loadErrorKind(models + "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"),
            ErrorKind::Input);
}

TEST(MeshValidation, DegenerateTrianglesAreCountedNotRejected) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 1, 3}};  // the second is collinear
  m.normals = computeVertexNormals(m.positions, m.triangles);
  EXPECT_EQ(validateMesh(m, "test"), 1u);
}

}  // namespace
}  // namespace envlight
