// The whole path for one pose of a mesh: disks, tree, occlusion (disk tree on the CPU or
// the GPU, or Embree rays), per-light queries and shading, with the results per disk and
// per mesh vertex. Shared by `envlight occlusion`, `envlight render` and the viewer.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "envlight/occlusion/disk_regions.h"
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
  int rays = 64;                          // Reference only
  const Cubemap* radianceCube = nullptr;  // ShadingInput::radianceCube (tree backends)
};

struct MeshShadingResult {
  HemisphereDirections dirs;
  DiskSet disks;
  OcclusionResult occlusion;                        // per disk
  std::vector<std::vector<float>> lightVisibility;  // per light, per disk
  std::vector<glm::vec3> diskRadiance;              // per disk, when lighting was given
  std::vector<glm::vec3> vertexRadiance;            // per mesh vertex, when lighting was given
  TreeKind treeKind = TreeKind::Spatial;            // tree backends only
  int treeDepth = 0;
  std::size_t treeNodes = 0;
  std::size_t rays = 0;  // Reference only
  double treeMs = 0.0, occlusionMs = 0.0, shadeMs = 0.0;
  double gpuMs = 0.0;  // the occlusion pass's GPU time (timer query), Gpu only
  // Tree backends: the tree and near-field regions the queries ran through, kept so that a
  // moved light is queried again without rebuilding them (queryLightVisibility).
  std::shared_ptr<const DiskTree> tree;
  std::shared_ptr<const DiskRegions> regions;
};

// `positions` is the pose (the mesh's rest positions or a keyframe); the disks are
// welded by the rest pose so every frame has the same disks. `lighting` may be null
// (occlusion only). Hemisphere lights are not supported by the cone query: Error(Usage).
MeshShadingResult shadeMesh(const Mesh& mesh, const std::vector<glm::vec3>& positions,
                            const sh::LightingModel* lighting, const MeshShadingOptions& options);

// Relighting (paper, sec. 3: the n-direction visibility does not depend on the lighting).
// One light's visibility per disk of `r` (a tree backend's result: r.tree is set), the
// cone query shadeMesh runs for each light, through the kept tree and regions; a polygon
// light's cone is the one bounding its corners from each receiver (light_cone.h).
// Hemisphere lights: Error(Usage).
std::vector<float> queryLightVisibility(const MeshShadingResult& r, const sh::Light& light,
                                        const OcclusionOptions& options);

// A light's visibility per disk interpolated from the kept n-direction visibility (no
// query): the cells' values bilinearly interpolated on the concentric grid of
// directions.h at the light's axis as each receiver sees it (below the horizon: at the
// horizon). Exact at the cell centres, a preview while a light is dragged, until
// queryLightVisibility's exact answer replaces it.
std::vector<float> interpolatedLightVisibility(const MeshShadingResult& r, const sh::Light& light);

// Whether two lights cast the same shadows: everything the cone query sees (type,
// direction, size, position, spot axis and cone, a polygon's corners), not colour, intensity or
// name. A light that does keeps its visibility row across a lighting change.
bool castsSameShadows(const sh::Light& a, const sh::Light& b);

// The shading sum from the kept visibility of `r` under `lighting`: fills r.diskRadiance
// and r.vertexRadiance (and r.shadeMs). r.lightVisibility must hold one row per light of
// `lighting`, in order (Error(Usage) otherwise). Equals shadeMesh under the same lighting.
void shadeFromVisibility(const Mesh& mesh, const sh::LightingModel& lighting,
                         const MeshShadingOptions& options, MeshShadingResult& r);

}  // namespace envlight
