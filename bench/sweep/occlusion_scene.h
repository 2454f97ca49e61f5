// `envlight bench`: one occlusion scene (a mesh in one pose) and what every measurement of
// it shares: the disk welding, the trees, the Embree ground truth; and the per-frame work
// of each method (disks, tree refit and traversal; or the Embree build and rays).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "envlight/gl/context.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/gpu_occlusion.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/occlusion/ray_reference.h"
#include "front.h"

namespace envlight::bench {

struct OcclusionScene {
  std::string name;
  Mesh mesh;
  std::vector<glm::vec3> pose;
  std::vector<std::uint32_t> weld;
  std::size_t diskCount = 0;
  DiskSet disks;
  std::vector<glm::vec2> uvs;  // per disk
  std::map<TreeKind, DiskTree> trees;
  DiskRegions regions;             // for the exact near field (topology: every pose)
  std::vector<float> groundTruth;  // AO per disk: Embree, 16 cells x 16 rays, seed 1
  std::vector<float> ref1024;      // AO per disk: Embree, 16 cells x 64 rays, seed 2
};

// Welding, disks and the trees (uv only when the mesh has usable UVs).
void prepareScene(OcclusionScene& scene, const Mesh& mesh, const std::vector<glm::vec3>& pose);

// One frame of the disk tree on the CPU: disks of the pose, refit, traversal. AO per disk;
// `nodesPerReceiver`, where given, the occluders evaluated per receiver (mean).
std::vector<float> diskFrame(const OcclusionScene& scene, TreeKind kind, int dirs,
                             const OcclusionOptions& options, double* nodesPerReceiver = nullptr);

// The same through the GPU pass (its program compiled once, outside the timing).
std::vector<float> diskFrameGpu(const OcclusionScene& scene, GpuOcclusion& pass, TreeKind kind,
                                int dirs, const OcclusionOptions& options,
                                double* nodesPerReceiver = nullptr);

// One frame of Embree: the scene build and `raysPerVertex` rays per receiver
// (min(R, 16) cells of R / cells rays). AO per disk.
std::vector<float> embreeFrame(const OcclusionScene& scene, int raysPerVertex, std::uint32_t seed);

// A disk row's params: "lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=adaptive;near=exact"
// (isDefaultRow reads them back).
std::string diskParams(float lod, int dirs, TreeKind tree, CombineMode combine,
                       CoverageKernel kernel, bool nearField);

// The library's defaults as report.md judges them: MeshShadingOptions{} (what shadeMesh,
// `envlight occlusion` and the viewer start from).
DiskDefaults libraryDefaults();

// A torus of about `vertices` vertices (ring : tube = 5 : 3), as bench/occlusion_bench.cpp.
Mesh benchTorus(int vertices);

struct AoError {
  double mean = 0.0, p95 = 0.0;
};
AoError aoError(const std::vector<float>& ao, const std::vector<float>& reference);

// The headless context and the GPU pass, made on first use.
struct GpuState {
  gl::ContextOptions contextOptions;
  std::unique_ptr<gl::GlContext> context;
  std::unique_ptr<GpuOcclusion> pass;
  bool tried = false;
  std::string failure;
};

}  // namespace envlight::bench
