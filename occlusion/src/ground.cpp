#include "envlight/occlusion/ground.h"

#include <algorithm>
#include <cstdint>

#include <glm/common.hpp>

#include "envlight/core/error.h"

namespace envlight {

namespace {

Bounds allPoseBounds(const Mesh& mesh) {
  Bounds b = computeBounds(mesh.positions);
  for (const std::vector<glm::vec3>& k : mesh.keyframes) {
    const Bounds kb = computeBounds(k);
    b.min = glm::min(b.min, kb.min);
    b.max = glm::max(b.max, kb.max);
  }
  return b;
}

}  // namespace

float groundHeight(const Mesh& mesh) {
  const Bounds b = allPoseBounds(mesh);
  return b.min.y - 1e-4f * std::max(b.radius(), 1e-6f);
}

Mesh withGround(const Mesh& mesh, const GroundOptions& options) {
  if (mesh.skin)
    throwUsageError("--ground",
                    "a skinned mesh cannot take a ground yet (keyframed and static meshes can)");
  if (options.cells < 1 || options.cells > 1024)
    throwUsageError("--ground", "cells must be 1..1024");
  if (!(options.extent > 0.0f)) throwUsageError("--ground", "the extent must be positive");
  const Bounds b = allPoseBounds(mesh);
  const float half = options.extent * std::max(b.radius(), 1e-6f);
  const float y = groundHeight(mesh);
  const glm::vec3 centre(b.centre().x, y, b.centre().z);

  Mesh out = mesh;
  out.name = mesh.name + "+ground";
  const auto base = std::uint32_t(mesh.positions.size());
  const int n = options.cells + 1;
  std::vector<glm::vec3> ground;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const float u = float(c) / float(options.cells), v = float(r) / float(options.cells);
      ground.push_back(centre +
                       glm::vec3((2.0f * u - 1.0f) * half, 0.0f, (2.0f * v - 1.0f) * half));
      out.normals.emplace_back(0.0f, 1.0f, 0.0f);
      if (!mesh.uvs.empty()) out.uvs.emplace_back(u + 2.0f, v);
    }
  }
  out.positions.insert(out.positions.end(), ground.begin(), ground.end());
  for (std::vector<glm::vec3>& k : out.keyframes) k.insert(k.end(), ground.begin(), ground.end());
  for (int r = 0; r < options.cells; ++r) {
    for (int c = 0; c < options.cells; ++c) {
      const std::uint32_t i = base + std::uint32_t(r * n + c);
      const std::uint32_t right = i + 1, down = i + std::uint32_t(n), diag = down + 1;
      // Counter-clockwise seen from +Y (conventions.md): x right, z towards the viewer.
      out.triangles.emplace_back(i, down, right);
      out.triangles.emplace_back(right, down, diag);
    }
  }
  return out;
}

}  // namespace envlight
