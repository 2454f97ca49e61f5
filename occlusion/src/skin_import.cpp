#include "skin_import.h"

#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "envlight/core/error.h"

namespace envlight::skin_import {

namespace {

// assimp's matrices are row-major; glm's are column-major.
glm::mat4 toGlm(const aiMatrix4x4& m) {
  return glm::transpose(glm::make_mat4(&m.a1));
}

void addNodes(const aiNode* node, int parent, Skin& skin,
              std::unordered_map<const aiNode*, int>& nodeOf,
              std::unordered_map<std::string, int>& named, std::vector<const aiNode*>& sources) {
  const int index = int(skin.nodes.size());
  SkeletonNode n;
  n.parent = parent;
  n.restLocal = toGlm(node->mTransformation);
  skin.nodes.push_back(n);
  nodeOf[node] = index;
  sources.push_back(node);
  named.try_emplace(node->mName.C_Str(), index);
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    addNodes(node->mChildren[c], index, skin, nodeOf, named, sources);
}

// Key times in seconds, checked: the sampler's binary search needs them increasing.
template <typename Key, typename T, typename Convert>
KeyTrack<T> track(const Key* keys, unsigned count, double ticksPerSecond, Convert convert,
                  const std::string& path, const std::string& channel) {
  KeyTrack<T> out;
  out.reserve(count);
  for (unsigned k = 0; k < count; ++k) {
    const double t = keys[k].mTime / ticksPerSecond;
    if (!std::isfinite(t) || (!out.empty() && t < out.back().first)) {
      throwInputError(path,
                      "animation channel '" + channel + "' has non-finite or decreasing key times");
    }
    const T value = convert(keys[k].mValue);
    // A non-finite key would pose NaN vertices at some frames only, past validateMesh.
    for (int c = 0; c < T::length(); ++c) {
      if (!std::isfinite(value[c])) {
        throwInputError(path, "animation channel '" + channel + "' has a non-finite key value");
      }
    }
    out.emplace_back(t, value);
  }
  return out;
}

}  // namespace

SkinBuilder::SkinBuilder(const aiScene* scene, const std::string& path) : path_(path) {
  std::vector<const aiNode*> sources;
  addNodes(scene->mRootNode, -1, skin_, nodeOf_, nodeNamed_, sources);
  if (scene->mNumAnimations == 0) return;
  const aiAnimation* clip = scene->mAnimations[0];
  // assimp: 0 ticks per second means the format did not say; it documents 25 as the default.
  const double tps = clip->mTicksPerSecond > 0.0 ? clip->mTicksPerSecond : 25.0;
  skin_.durationSeconds =
      std::isfinite(clip->mDuration) && clip->mDuration > 0.0 ? clip->mDuration / tps : 0.0;
  for (unsigned c = 0; c < clip->mNumChannels; ++c) {
    const aiNodeAnim* ch = clip->mChannels[c];
    const auto found = nodeNamed_.find(ch->mNodeName.C_Str());
    if (found == nodeNamed_.end()) continue;  // a track for a node the scene lacks moves nothing
    SkeletonNode& node = skin_.nodes[std::size_t(found->second)];
    const std::string name = ch->mNodeName.C_Str();
    const auto vec = [](const aiVector3D& v) { return glm::vec3(v.x, v.y, v.z); };
    const auto quat = [](const aiQuaternion& q) {
      return glm::normalize(glm::quat(q.w, q.x, q.y, q.z));
    };
    node.translation = track<aiVectorKey, glm::vec3>(ch->mPositionKeys, ch->mNumPositionKeys, tps,
                                                     vec, path, name);
    node.rotation =
        track<aiQuatKey, glm::quat>(ch->mRotationKeys, ch->mNumRotationKeys, tps, quat, path, name);
    node.scale =
        track<aiVectorKey, glm::vec3>(ch->mScalingKeys, ch->mNumScalingKeys, tps, vec, path, name);
    // A channel without one of the three keeps that part of the node's own transform.
    aiVector3D s, t;
    aiQuaternion r;
    sources[std::size_t(found->second)]->mTransformation.Decompose(s, r, t);
    if (node.translation.empty()) node.translation = {{0.0, vec(t)}};
    if (node.rotation.empty()) node.rotation = {{0.0, quat(r)}};
    if (node.scale.empty()) node.scale = {{0.0, vec(s)}};
  }
}

int SkinBuilder::joint(int node, const glm::mat4& inverseBind) {
  for (std::size_t j = 0; j < skin_.jointNode.size(); ++j) {
    if (skin_.jointNode[j] == node && skin_.inverseBind[j] == inverseBind) return int(j);
  }
  skin_.jointNode.push_back(node);
  skin_.inverseBind.push_back(inverseBind);
  return int(skin_.jointNode.size() - 1);
}

std::vector<VertexSkin> SkinBuilder::vertexSkins(const aiMesh* mesh, const aiNode* node) {
  const int rigid = joint(nodeOf_.at(node), glm::mat4(1.0f));
  std::vector<std::vector<std::pair<float, int>>> influences(mesh->mNumVertices);
  for (unsigned b = 0; b < mesh->mNumBones; ++b) {
    const aiBone* bone = mesh->mBones[b];
    const auto found = nodeNamed_.find(bone->mName.C_Str());
    if (found == nodeNamed_.end()) {
      throwInputError(path_,
                      std::string("bone '") + bone->mName.C_Str() + "' names no node of the scene");
    }
    const int j = joint(found->second, toGlm(bone->mOffsetMatrix));
    for (unsigned w = 0; w < bone->mNumWeights; ++w) {
      const aiVertexWeight& vw = bone->mWeights[w];
      if (vw.mVertexId >= mesh->mNumVertices) {
        throwInputError(path_, std::string("bone '") + bone->mName.C_Str() + "' weights vertex " +
                                   std::to_string(vw.mVertexId) + " of " +
                                   std::to_string(mesh->mNumVertices));
      }
      if (!std::isfinite(vw.mWeight) || vw.mWeight < 0.0f) {
        throwInputError(path_, std::string("bone '") + bone->mName.C_Str() +
                                   "' has a negative or non-finite weight");
      }
      if (vw.mWeight > 0.0f) influences[vw.mVertexId].emplace_back(vw.mWeight, j);
    }
  }
  std::vector<VertexSkin> out(mesh->mNumVertices);
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    auto& list = influences[v];
    VertexSkin& vs = out[v];
    if (list.empty()) {
      vs.joints = glm::uvec4(unsigned(rigid), 0u, 0u, 0u);
      continue;
    }
    // The four largest (ties by joint, so the choice does not depend on bone order).
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    list.resize(std::min<std::size_t>(list.size(), 4));
    float sum = 0.0f;
    for (const auto& [w, j] : list) sum += w;
    vs.weights = glm::vec4(0.0f);
    for (std::size_t i = 0; i < list.size(); ++i) {
      vs.joints[int(i)] = unsigned(list[i].second);
      vs.weights[int(i)] = list[i].first / sum;
    }
  }
  return out;
}

}  // namespace envlight::skin_import
