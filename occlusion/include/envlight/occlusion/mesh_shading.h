// The whole path for one pose of a mesh: disks, tree, occlusion (disk tree on the CPU or
// the GPU, or Embree rays), per-light queries and shading, with the results per disk and
// per mesh vertex. Shared by `envlight occlusion`, `envlight render` and the viewer.
#pragma once

#include <string>
#include <vector>

#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/occlusion/shading.h"

namespace envlight {

enum class OcclusionBackend {
  Cpu,        // the disk tree (or brute force, occlusion.bruteForce) with oneTBB
  Gpu,        // the same as an OpenGL 4.5 compute pass (needs a current context)
  Reference,  // Embree rays: `rays` per direction cell and per light
};

struct MeshShadingOptions {
  int directions = 16;
  OcclusionOptions occlusion{.exactNearField = true};  // the mesh is at hand: its regions too
  std::string tree = "auto";  // "uv", "spatial" or "auto" (disk_tree.h's chooseTreeKind)
  ShadingMode mode = ShadingMode::Aniso;
  float albedo = 0.8f;
  // Gpu: the per-light cone queries and shading stay on the CPU for now.
  OcclusionBackend backend = OcclusionBackend::Cpu;
  int rays = 64;  // Reference only
  const Cubemap* radianceCube = nullptr;  // ShadingInput::radianceCube (tree backends)
};

struct MeshShadingResult {
  HemisphereDirections dirs;
  DiskSet disks;
  OcclusionResult occlusion;                   // per disk
  std::vector<std::vector<float>> lightVisibility;  // per light, per disk
  std::vector<glm::vec3> diskRadiance;         // per disk, when lighting was given
  std::vector<glm::vec3> vertexRadiance;       // per mesh vertex, when lighting was given
  TreeKind treeKind = TreeKind::Spatial;  // tree backends only
  int treeDepth = 0;
  std::size_t treeNodes = 0;
  std::size_t rays = 0;  // Reference only
  double treeMs = 0.0, occlusionMs = 0.0, shadeMs = 0.0;
  double gpuMs = 0.0;  // the occlusion pass's GPU time (timer query), Gpu only
};

// `positions` is the pose (the mesh's rest positions or a keyframe); the disks are
// welded by the rest pose so every frame has the same disks. `lighting` may be null
// (occlusion only). Hemisphere lights are not supported by the cone query: Error(Usage).
MeshShadingResult shadeMesh(const Mesh& mesh, const std::vector<glm::vec3>& positions,
                            const sh::LightingModel* lighting, const MeshShadingOptions& options);

}  // namespace envlight
