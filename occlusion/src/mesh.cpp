#include "envlight/occlusion/mesh.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/occlusion/skin.h"

namespace envlight {

float Bounds::radius() const {
  return 0.5f * glm::length(max - min);
}

Bounds computeBounds(const std::vector<glm::vec3>& positions) {
  if (positions.empty()) return {};
  Bounds b{positions[0], positions[0]};
  for (const glm::vec3& p : positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<glm::uvec3>& triangles) {
  std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 a(positions[t.x]), b(positions[t.y]), c(positions[t.z]);
    const glm::dvec3 n = glm::cross(b - a, c - a);  // length = twice the area
    sum[t.x] += n;
    sum[t.y] += n;
    sum[t.z] += n;
  }
  std::vector<glm::vec3> normals(positions.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double len = glm::length(sum[i]);
    normals[i] = len > 0.0 ? glm::vec3(sum[i] / len) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return normals;
}

namespace {
bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A skin whose indices or numbers are wrong would read out of bounds on the GPU.
void validateSkin(const Skin& skin, std::size_t vertices, const std::string& source) {
  const std::size_t nodes = skin.nodes.size(), joints = skin.jointNode.size();
  if (skin.bindPositions.size() != vertices || skin.joints.size() != vertices ||
      skin.weights.size() != vertices) {
    throwInputError(source, "skin has per-vertex data for a different number of vertices");
  }
  if (joints == 0 || skin.inverseBind.size() != joints)
    throwInputError(source, "skin has no joints, or joints without bind matrices");
  if (!(skin.durationSeconds >= 0.0) || !std::isfinite(skin.durationSeconds)) {
    throwInputError(source, "animation has a negative or non-finite duration");
  }
  for (std::size_t i = 0; i < nodes; ++i) {
    const int parent = skin.nodes[i].parent;
    if (parent >= int(i))
      throwInputError(source, "skeleton node " + std::to_string(i) + " has a parent after it");
  }
  for (std::size_t j = 0; j < joints; ++j) {
    if (skin.jointNode[j] < 0 || std::size_t(skin.jointNode[j]) >= nodes) {
      throwInputError(source,
                      "joint " + std::to_string(j) + " refers to a node that does not exist");
    }
  }
  for (std::size_t v = 0; v < vertices; ++v) {
    const glm::uvec4 j = skin.joints[v];
    const glm::vec4 w = skin.weights[v];
    if (std::max({j.x, j.y, j.z, j.w}) >= joints) {
      throwInputError(source, "vertex " + std::to_string(v) + " is weighted to joint " +
                                  std::to_string(std::max({j.x, j.y, j.z, j.w})) + " of " +
                                  std::to_string(joints));
    }
    const float sum = w.x + w.y + w.z + w.w;
    if (!finite(skin.bindPositions[v]) || !std::isfinite(sum) ||
        std::min({w.x, w.y, w.z, w.w}) < 0.0f || std::abs(sum - 1.0f) > 1e-3f) {
      throwInputError(source,
                      "vertex " + std::to_string(v) +
                          " has a non-finite bind position or skin weights that do not sum to 1");
    }
  }
}
}  // namespace

std::size_t validateMesh(const Mesh& mesh, const std::string& source) {
  if (mesh.positions.empty()) throwInputError(source, "mesh has no vertices");
  if (mesh.triangles.empty()) throwInputError(source, "mesh has no triangles (faces)");
  const std::size_t n = mesh.positions.size();
  auto checkPositions = [&](const std::vector<glm::vec3>& ps, const std::string& where) {
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!finite(ps[i])) {
        throwInputError(source,
                        "vertex " + std::to_string(i) + where + " has a non-finite position");
      }
    }
  };
  checkPositions(mesh.positions, "");
  for (std::size_t f = 0; f < mesh.keyframes.size(); ++f) {
    if (mesh.keyframes[f].size() != n) {
      throwInputError(source, "keyframe " + std::to_string(f) + " has " +
                                  std::to_string(mesh.keyframes[f].size()) +
                                  " vertices, expected " + std::to_string(n));
    }
    checkPositions(mesh.keyframes[f], " in keyframe " + std::to_string(f));
  }
  if (mesh.skin) validateSkin(*mesh.skin, n, source);
  if (mesh.normals.size() != n) throwInputError(source, "normal count does not match vertex count");
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(mesh.normals[i])) {
      throwInputError(source, "vertex " + std::to_string(i) + " has a non-finite normal");
    }
  }
  if (!mesh.uvs.empty() && mesh.uvs.size() != n) {
    throwInputError(source, "texture coordinate count does not match vertex count");
  }
  std::size_t degenerate = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::uvec3& tri = mesh.triangles[t];
    if (tri.x >= n || tri.y >= n || tri.z >= n) {
      throwInputError(source, "triangle " + std::to_string(t) + " indexes vertex " +
                                  std::to_string(std::max({tri.x, tri.y, tri.z})) + " of " +
                                  std::to_string(n));
    }
    const glm::vec3 c = glm::cross(mesh.positions[tri.y] - mesh.positions[tri.x],
                                   mesh.positions[tri.z] - mesh.positions[tri.x]);
    if (glm::dot(c, c) == 0.0f) ++degenerate;
  }
  return degenerate;
}

}  // namespace envlight
