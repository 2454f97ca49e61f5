// A triangle mesh as envlight's modules see it: plain arrays in the world frame of
// docs/conventions.md (+Y up, right-handed, counter-clockwise front faces), optionally with
// keyframes of positions (MD2, procedural deformers) or a skin (glTF, FBX) when animated.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace envlight {

struct Skin;

struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;   // rest pose (frame 0 when animated)
  std::vector<glm::vec3> normals;     // one per position, unit length
  std::vector<glm::vec2> uvs;         // one per position, or empty when the mesh has none
  std::vector<glm::uvec3> triangles;  // indices into positions, CCW front faces

  // Keyframes: each holds one position per vertex. Empty for a static mesh.
  std::vector<std::vector<glm::vec3>> keyframes;
  // A skinned mesh has no keyframes: its poses come from the skin (skin.h), and frame k
  // is the time k / framesPerSecond. Shared: poses never change the skin.
  std::shared_ptr<const Skin> skin;
  double framesPerSecond = 0.0;

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return triangles.size(); }
  bool animated() const { return !keyframes.empty() || skin != nullptr; }
};

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 centre() const { return 0.5f * (min + max); }
  float radius() const;  // half the diagonal: a bounding sphere about centre()
};

Bounds computeBounds(const std::vector<glm::vec3>& positions);

// Area-weighted vertex normals (each face adds its unnormalised cross product).
// Vertices on no face, or on only zero-area faces, get +Y.
std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<glm::uvec3>& triangles);

// Throws Error(Input) naming `source` when indices are out of range, positions or
// normals are not finite, or the mesh has no triangles. Returns the number of
// degenerate (zero-area) triangles, which are legal but contribute nothing.
std::size_t validateMesh(const Mesh& mesh, const std::string& source);

}  // namespace envlight
