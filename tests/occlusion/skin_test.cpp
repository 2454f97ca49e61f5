// Skeletal animation: joint matrices and linear blend skinning against poses worked out
// by hand, and a glTF skin written here and read back through assimp (mesh_io).
#include "envlight/occlusion/skin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "envlight/core/error.h"
#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/scenes.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

constexpr float kTolerance = 1e-5f;  // float matrix products of unit-sized values
constexpr float kPi = std::numbers::pi_v<float>;

void expectNear(const glm::vec3& got, const glm::vec3& want, const std::string& what) {
  EXPECT_LE(glm::length(got - want), kTolerance)
      << what << ": got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x
      << ", " << want.y << ", " << want.z << ")";
}

// A two-joint chain along +x: the root at the origin, the elbow at x = 1 turning about Z
// by 90 degrees at t = 1 s and back at 2 s.
Skin twoJointChain() {
  Skin s;
  s.nodes.resize(2);
  s.nodes[1].parent = 0;
  s.nodes[1].translation = {{0.0, glm::vec3(1, 0, 0)}};
  s.nodes[1].scale = {{0.0, glm::vec3(1.0f)}};
  s.nodes[1].rotation = {{0.0, glm::quat(1, 0, 0, 0)},
                         {1.0, glm::angleAxis(kPi / 2, glm::vec3(0, 0, 1))},
                         {2.0, glm::quat(1, 0, 0, 0)}};
  s.jointNode = {0, 1};
  s.inverseBind = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(-1, 0, 0))};
  s.durationSeconds = 2.0;
  return s;
}

TEST(Skin, JointMatricesTurnTheElbowByTheKeyedAngle) {
  const Skin s = twoJointChain();
  for (double t : {0.0, 0.5, 1.0, 1.5}) {
    const float angle = float(t <= 1.0 ? t : 2.0 - t) * kPi / 2;  // slerp: the angle is linear in t
    const std::vector<glm::mat4> j = jointMatrices(s, t);
    const glm::vec3 tip = glm::vec3(j[1] * glm::vec4(2, 0, 0, 1));
    expectNear(tip, {1.0f + std::cos(angle), std::sin(angle), 0.0f},
               "tip at t=" + std::to_string(t));
    expectNear(glm::vec3(j[0] * glm::vec4(2, 0, 0, 1)), {2, 0, 0}, "root joint");
  }
  // The clip loops: t = 2.5 s is t = 0.5 s, and negative times wrap too.
  EXPECT_EQ(jointMatrices(s, 2.5)[1], jointMatrices(s, 0.5)[1]);
  const glm::mat4 a = jointMatrices(s, -1.5)[1], b = jointMatrices(s, 0.5)[1];
  for (int c = 0; c < 4; ++c) expectNear(glm::vec3(a[c]), glm::vec3(b[c]), "t=-1.5");
}

TEST(Skin, BlendedVerticesAreTheWeightedSumOfTheirJoints) {
  Skin s = twoJointChain();
  s.bindPositions = {{2, 0, 0}, {2, 0, 0}, {0.5f, 0, 0}};
  s.joints = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}};
  s.weights = {{1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}};
  const std::vector<glm::vec3> pose = skinPose(s, jointMatrices(s, 1.0));
  expectNear(pose[0], {1, 1, 0}, "fully on the elbow");
  expectNear(pose[1], {1.5f, 0.5f, 0}, "half and half: the mean of (2,0,0) and (1,1,0)");
  expectNear(pose[2], {0.5f, 0, 0}, "on the root");
}

TEST(Skin, TheBendingTubeLiftsItsOuterEndAndKeepsTheGround) {
  const Mesh m = makeBendingTube();
  ASSERT_TRUE(m.skin);
  EXPECT_EQ(validateMesh(m, m.name), 0u);
  EXPECT_EQ(frameCount(m), 60u);
  const std::vector<glm::vec3> rest = poseAtFrame(m, 0),
                               bent = poseAtFrame(m, 30);  // t = 1 s: 70 degrees
  for (std::size_t v = 0; v < rest.size(); ++v) expectNear(rest[v], m.positions[v], "rest pose");
  const float angle = 70.0f * kPi / 180.0f;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    const glm::vec3 p = m.skin->bindPositions[v];
    if (p.y < 0.01f) {
      expectNear(bent[v], p, "ground vertex");
    } else if (p.x >= 0.3f) {  // outer end, all on the elbow: turned about (0, 0.5, 0)
      const glm::vec3 d = p - glm::vec3(0, 0.5f, 0);
      const glm::vec3 want =
          glm::vec3(0, 0.5f, 0) + glm::vec3(std::cos(angle) * d.x - std::sin(angle) * d.y,
                                            std::sin(angle) * d.x + std::cos(angle) * d.y, d.z);
      expectNear(bent[v], want, "outer tube vertex " + std::to_string(v));
    } else if (p.x <= -0.3f) {
      expectNear(bent[v], p, "inner tube vertex");
    }
  }
}

TEST(Skin, ValidationNamesBadJointsAndWeights) {
  Mesh m = makeBendingTube();
  auto broken = std::make_shared<Skin>(*m.skin);
  broken->joints[5].y = 7;
  m.skin = broken;
  try {
    validateMesh(m, "tube.gltf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.subject(), "tube.gltf");
    EXPECT_NE(std::string(e.what()).find("vertex 5"), std::string::npos) << e.what();
  }
  broken = std::make_shared<Skin>(*makeBendingTube().skin);
  broken->weights[3] = glm::vec4(0.5f, 0.2f, 0.0f, 0.0f);
  m.skin = broken;
  EXPECT_EQ(test::errorKindOf([&] { validateMesh(m, "tube.gltf"); }), ErrorKind::Input);
}

// ---- A glTF 2.0 file with the two-joint chain, written byte by byte ----

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned n = unsigned(bytes[i]) << 16 |
                       (i + 1 < bytes.size() ? unsigned(bytes[i + 1]) << 8 : 0u) |
                       (i + 2 < bytes.size() ? unsigned(bytes[i + 2]) : 0u);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

template <typename T>
std::size_t append(std::vector<unsigned char>& buffer, const std::vector<T>& values) {
  const std::size_t offset = buffer.size();
  buffer.resize(offset + values.size() * sizeof(T));
  std::memcpy(buffer.data() + offset, values.data(), values.size() * sizeof(T));
  return offset;
}

// A strip from x = 0 to 2 (y = 0 and 0.1, z = 0): x <= 1 on the root joint, x = 2 on the
// elbow; the elbow's rotation keys at 0, 1 and 2 s are 0, 90 and 0 degrees about Z.
std::string writeGltfChain(const std::filesystem::path& dir,
                           float middleRotationW = std::sqrt(0.5f)) {
  std::vector<unsigned char> b;
  const std::vector<float> positions{0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 0.1f, 0, 1, 0.1f, 0, 2, 0.1f, 0};
  const std::vector<unsigned char> joints{0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0,
                                          0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0};
  std::vector<float> weights;
  for (int v = 0; v < 6; ++v) weights.insert(weights.end(), {1, 0, 0, 0});
  const std::vector<unsigned short> indices{0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};
  std::vector<float> ibm{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,  0, 0, 1,  // column-major
                         1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1};
  const std::vector<float> times{0, 1, 2};
  const float h = std::sqrt(0.5f);
  const std::vector<float> rotations{0, 0, 0, 1, 0, 0, h, middleRotationW, 0, 0, 0, 1};  // x y z w
  const std::size_t oPos = append(b, positions), oJoints = append(b, joints),
                    oWeights = append(b, weights), oIndices = append(b, indices),
                    oIbm = append(b, ibm), oTimes = append(b, times), oRot = append(b, rotations);
  auto view = [](std::size_t offset, std::size_t length) {
    return "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
           ",\"byteLength\":" + std::to_string(length) + "}";
  };
  const std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],
 "nodes":[{"mesh":0,"skin":0},{"name":"root","children":[2]},
          {"name":"elbow","translation":[1,0,0]}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2},"indices":3}]}],
 "skins":[{"joints":[1,2],"inverseBindMatrices":4}],
 "animations":[{"channels":[{"sampler":0,"target":{"node":2,"path":"rotation"}}],
   "samplers":[{"input":5,"output":6,"interpolation":"LINEAR"}]}],
 "accessors":[
  {"bufferView":0,"componentType":5126,"count":6,"type":"VEC3","min":[0,0,0],"max":[2,0.1,0]},
  {"bufferView":1,"componentType":5121,"count":6,"type":"VEC4"},
  {"bufferView":2,"componentType":5126,"count":6,"type":"VEC4"},
  {"bufferView":3,"componentType":5123,"count":12,"type":"SCALAR"},
  {"bufferView":4,"componentType":5126,"count":2,"type":"MAT4"},
  {"bufferView":5,"componentType":5126,"count":3,"type":"SCALAR","min":[0],"max":[2]},
  {"bufferView":6,"componentType":5126,"count":3,"type":"VEC4"}],
 "bufferViews":[)" + view(oPos, 72) +
                           "," + view(oJoints, 24) + "," + view(oWeights, 96) + "," +
                           view(oIndices, 24) + "," + view(oIbm, 128) + "," + view(oTimes, 12) +
                           "," + view(oRot, 48) +
                           R"(],
 "buffers":[{"byteLength":)" +
                           std::to_string(b.size()) +
                           R"(,"uri":"data:application/octet-stream;base64,)" + base64(b) + "\"}]}";
  const std::string path = (dir / "chain.gltf").string();
  std::ofstream(path) << json;
  return path;
}

TEST(Skin, AGltfSkinIsReadAndPosedAsWritten) {
  const std::string path = writeGltfChain(test::scratchDir());
  MeshLoadReport report;
  const Mesh m = loadMesh(path, &report);
  ASSERT_TRUE(m.skin) << "the file's animation was not read as a skin";
  EXPECT_EQ(m.vertexCount(), 6u);
  EXPECT_EQ(m.triangleCount(), 4u);
  EXPECT_NEAR(report.animationSeconds, 2.0, 1e-9);
  EXPECT_EQ(frameCount(m), 60u);
  // Find each written vertex by its bind position, and check it at 0, 45 and 90 degrees.
  for (double t : {0.0, 0.5, 1.0}) {
    const float a = float(t) * kPi / 2;
    const std::vector<glm::vec3> pose = interpolatePose(m, t);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
      const glm::vec3 p = m.skin->bindPositions[v];
      glm::vec3 want = p;
      if (p.x > 1.5f)
        want = {1.0f + std::cos(a) * (p.x - 1.0f) - std::sin(a) * p.y,
                std::sin(a) * (p.x - 1.0f) + std::cos(a) * p.y, 0};
      expectNear(pose[v], want,
                 "vertex at (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                     ") t=" + std::to_string(t));
    }
  }
}

// A key that is not a number would pose NaN vertices at some frames only: refused at load.
TEST(Skin, ANonFiniteKeyIsAnInputError) {
  const std::string path =
      writeGltfChain(test::scratchDir(), std::numeric_limits<float>::quiet_NaN());
  try {
    loadMesh(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.subject(), path);
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace envlight
