// The skeleton, joints and per-vertex weights of an animated assimp scene (glTF, FBX,
// Collada skins and rigidly animated nodes), as skin.h's Skin. Private to mesh_io.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "envlight/occlusion/skin.h"

struct aiScene;
struct aiNode;
struct aiMesh;

namespace envlight::skin_import {

// One vertex's skinning: up to four joints, weights summing to 1.
struct VertexSkin {
  glm::uvec4 joints{0u};
  glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};
};

class SkinBuilder {
 public:
  // Takes the scene's first animation; every node becomes a skeleton node. Throws
  // Error(Input) naming `path` for key tracks with non-finite or unordered times.
  SkinBuilder(const aiScene* scene, const std::string& path);

  // Per vertex of `mesh` (placed at `node`): its bones' four largest weights,
  // renormalised; a mesh without bones (or a vertex no bone weights) moves rigidly with
  // `node`, as a joint with the identity inverse bind matrix.
  std::vector<VertexSkin> vertexSkins(const aiMesh* mesh, const aiNode* node);

  // The skeleton and joints gathered so far (per-vertex arrays left empty).
  Skin skeleton() const { return skin_; }

 private:
  int joint(int node, const glm::mat4& inverseBind);

  std::string path_;
  Skin skin_;
  std::unordered_map<const aiNode*, int> nodeOf_;
  std::unordered_map<std::string, int> nodeNamed_;  // the first node of each name
};

}  // namespace envlight::skin_import
