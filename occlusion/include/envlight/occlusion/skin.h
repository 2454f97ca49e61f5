// Skeletal animation (glTF and FBX skins, read by mesh_io through assimp): a node
// hierarchy with translation/rotation/scale key tracks, and per vertex up to four joints
// with weights. Linear blend skinning:
//   p(t) = sum_i w_i  J_i(t) p_bind,   J_i(t) = global(node_i, t) * inverseBind_i
// The joint matrices J_i(t) are computed here on the CPU (a few dozen matrices per
// frame); the vertices are skinned on the GPU by the frame pipeline's deform pass
// (shaders/skin.comp.glsl) or on the CPU by skinPose, which write the same sum.
// A rigidly animated mesh (a part under an animated node, no bones) is one joint with
// weight 1 and the identity inverse bind matrix.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace envlight {

template <typename T>
using KeyTrack = std::vector<std::pair<double, T>>;  // (seconds, value), times increasing

struct SkeletonNode {
  int parent = -1;            // an earlier node, or -1 for a root
  glm::mat4 restLocal{1.0f};  // the node's transform when it has no key track
  // Empty tracks keep restLocal's part; a node with any track is T * R * S of its tracks
  // (missing ones from restLocal's decomposition, done at load).
  KeyTrack<glm::vec3> translation;
  KeyTrack<glm::quat> rotation;
  KeyTrack<glm::vec3> scale;
  bool animated() const { return !translation.empty() || !rotation.empty() || !scale.empty(); }
};

struct Skin {
  std::vector<SkeletonNode> nodes;     // parents before children
  std::vector<int> jointNode;          // per joint: its node
  std::vector<glm::mat4> inverseBind;  // per joint: mesh space to the joint's space at bind
  // Per mesh vertex: bind-pose position (mesh space), four joints and their weights
  // (summing to 1; unused slots have weight 0 and joint 0).
  std::vector<glm::vec3> bindPositions;
  std::vector<glm::uvec4> joints;
  std::vector<glm::vec4> weights;
  double durationSeconds = 0.0;  // the clip loops over [0, duration); 0: a single pose
};

// The node's local transform at `timeSeconds` (keys clamped at the ends: linear
// translation and scale, shortest-path slerp for rotation).
glm::mat4 nodeLocalAt(const SkeletonNode& node, double timeSeconds);

// J_i(t) for every joint; time wraps into [0, duration).
std::vector<glm::mat4> jointMatrices(const Skin& skin, double timeSeconds);

// One skinned position, the sum the GLSL pass writes (weights in slot order).
inline glm::vec3 skinPosition(const glm::mat4* joint, const glm::uvec4& j, const glm::vec4& w,
                              const glm::vec3& p) {
  const glm::vec4 bind(p, 1.0f);
  const glm::vec4 s = w.x * (joint[j.x] * bind) + w.y * (joint[j.y] * bind) +
                      w.z * (joint[j.z] * bind) + w.w * (joint[j.w] * bind);
  return glm::vec3(s);
}

// Every vertex skinned by `jointMatrices` (one per joint).
std::vector<glm::vec3> skinPose(const Skin& skin, const std::vector<glm::mat4>& jointMatrices);

}  // namespace envlight
