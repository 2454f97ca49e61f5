// Shared by the stability tests: the disk-tree AO of a mesh pose, the Embree AO of the
// same receivers, and small mesh edits (flip, scale, duplicate).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/ray_reference.h"
#include "envlight/occlusion/scenes.h"

namespace envlight::test {

inline MeshShadingResult treeAo(const Mesh& mesh, float lod = 0.25f, int dirs = 16,
                                const std::string& tree = "auto",
                                const std::vector<glm::vec3>* pose = nullptr) {
  MeshShadingOptions o;
  o.directions = dirs;
  o.occlusion.lod = lod;
  o.tree = tree;
  o.mode = ShadingMode::Ao;
  return shadeMesh(mesh, pose ? *pose : mesh.positions, nullptr, o);
}

// Embree, 16 cells x 16 rays (256 per vertex), at the same welded receivers as `disks`.
inline std::vector<float> embreeAo(const Mesh& mesh, const std::vector<glm::vec3>& pose,
                                   const DiskSet& disks) {
  const RayScene scene(pose, mesh.triangles);
  RayReferenceOptions o;
  o.raysPerCell = 16;
  return traceVisibility(scene, disks.position, disks.normal, makeHemisphereDirections(16), o).ao;
}

inline bool finiteIn01(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(),
                     [](float x) { return std::isfinite(x) && x >= 0.0f && x <= 1.0f; });
}

inline float minOf(const std::vector<float>& v) {
  return *std::min_element(v.begin(), v.end());
}

inline double meanAbsDiff(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(double(a[i]) - double(b[i]));
  return a.empty() ? 0.0 : s / double(a.size());
}

inline Mesh flipped(Mesh m) {
  for (glm::uvec3& t : m.triangles) std::swap(t.y, t.z);
  for (glm::vec3& n : m.normals) n = -n;
  return m;
}

inline Mesh scaled(Mesh m, float s) {
  for (glm::vec3& p : m.positions) p *= s;
  for (auto& k : m.keyframes)
    for (glm::vec3& p : k) p *= s;
  return m;
}

}  // namespace envlight::test
