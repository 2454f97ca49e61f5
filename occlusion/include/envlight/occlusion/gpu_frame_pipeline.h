// The per-frame GPU path for a deforming mesh (paper, sec. 2-4), as OpenGL 4.5 compute
// passes on GPU-resident buffers, each inside a GL timer query:
//   deform     keyframe interpolation (animation.h), or linear blend skinning with the
//              joint matrices posed on the CPU (skin.h)
//   disks      disk per welded vertex from the deformed triangles (disks.h), gathered
//              through a CSR vertex-to-triangle adjacency: fixed order, no float atomics
//   refit      the disk tree bottom-up, one dispatch per level (disk_tree.h's refit)
//   cull       image-space culling (sec. 4): depth pre-pass from the caller's camera, a
//              test of every disk against it, a compacted list and an indirect dispatch
//   occlusion  occlusion.comp.glsl on the disks (all, or the visible ones)
//   shade      shading.cpp's shadeReceivers: SH environment plus analytic lights, each
//              with its own cone query (run in the occlusion traversal), per mesh vertex
// The topology (welding, adjacency, tree) is built once on the CPU at construction; a
// static mesh skips deform, disks and refit after its first frame. The per-vertex
// radiance stays on the GPU for the renderer; read-backs are for tests and tools.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "envlight/gl/objects.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/occlusion/shading.h"

namespace envlight {

// occlusion.comp.glsl's resumable traversal: at most this many loop iterations per
// receiver and dispatch, resumed in further dispatches until every receiver has
// finished. llvmpipe ends a SIMD vector's loops after 65535 iterations, and a vector of
// 8 lanes iterates at most the sum of its lanes: 8 x (6144 + one occluder's ~270 past
// the budget + the final loops' 64 + lights) stays below it. The exact near field's loop
// over an occluder's triangles counts into the budget and stops and resumes inside the
// occluder, so a disk of any valence fits.
constexpr unsigned kOcclusionWorkBudget = 6144;

struct GpuFrameOptions {
  int directions = 16;  // at most 64, as GpuOcclusion
  // bruteForce is taken as lod 0. exactNearField: the pipeline builds the disks' regions
  // (disk_regions.h) once and measures them at each frame's pose, cells and lights alike.
  OcclusionOptions occlusion{.exactNearField =
                                 true};  // as MeshShadingOptions: the regions are built here
  std::string tree = "auto";             // "uv", "spatial", "auto" (disk_tree.h's chooseTreeKind)
  ShadingMode mode = ShadingMode::Aniso;
  float albedo = 0.8f;
  // Residual SH plus lights; copied at construction. Null: occlusion only, no shading.
  // Hemisphere lights are Error(Usage), as in shadeMesh.
  const sh::LightingModel* lighting = nullptr;
  // Aniso: light the directions from this radiance cube (shading.h's ShadingInput::
  // radianceCube: the paper's way) instead of the SH; uploaded at construction, sampled
  // bilinearly and seamlessly. Null: the SH.
  const Cubemap* radianceCube = nullptr;
  // Culling keeps a disk whose depth-buffer surface is no more than this fraction of the
  // rest pose's bounding radius in front of it.
  float depthBias = 0.01f;
  // glFinish around each pass and record its CPU wall time (llvmpipe's timer queries
  // read ~0: it runs the work at the next synchronisation).
  bool profile = false;
  // Loop iterations per receiver and occlusion dispatch; tests lower it to make every
  // receiver resume many times (the results must not change).
  unsigned occlusionWorkBudget = kOcclusionWorkBudget;
  // Stop after the refit (pose, disks and tree only: no culling, occlusion or shading).
  bool geometryOnly = false;
};

// The pipeline options that run what shadeMesh would with `shading` (directions,
// occlusion, tree, mode, albedo, radiance cube) and `lighting` (may be null).
GpuFrameOptions frameOptionsFor(const MeshShadingOptions& shading,
                                const sh::LightingModel* lighting);

// Milliseconds per pass; 0 for a pass that did not run this frame.
struct GpuPassTimes {
  double deform = 0.0, disks = 0.0, refit = 0.0, cull = 0.0, occlusion = 0.0, shade = 0.0;
};

struct GpuFrameTimings {
  GpuPassTimes gpu;      // GL_TIME_ELAPSED queries
  GpuPassTimes wall;     // CPU wall time with glFinish between passes (profile only)
  double frameMs = 0.0;  // wall time of runFrame, to its last glFinish (profile) or return
};

class GpuFramePipeline {
 public:
  // Needs a current 4.5 context. Validates the options (Error(Usage)) and builds the
  // welding, adjacency and tree from the rest pose (keyframe 0 when animated).
  GpuFramePipeline(const Mesh& mesh, const GpuFrameOptions& options);
  ~GpuFramePipeline();
  GpuFramePipeline(const GpuFramePipeline&) = delete;
  GpuFramePipeline& operator=(const GpuFramePipeline&) = delete;

  // One frame at `timeSeconds`: `viewProjection` and the viewport size are the camera's
  // (used only when `cull`). Without culling every disk is a receiver. Returns once the
  // GPU has finished the frame: it reads the passes' timer queries (a renderer that
  // wants CPU/GPU overlap would read them a frame late; not done yet). The caller's
  // framebuffer, viewport and depth state are left as they were.
  void runFrame(double timeSeconds, const glm::mat4& viewProjection, int width, int height,
                bool cull);

  // Lighting on a live pipeline (relighting): the residual SH, the lights and the radiance
  // cube of `lighting` (copied; null: no shading) and `radianceCube` (null: the SH), as
  // the options' at construction. Takes effect at the next reshade() or runFrame(). The
  // cells' visibility does not depend on the lighting and is kept; so is each light's cone
  // query while the light keeps its cone: only its colour or intensity changed. A light
  // that moved (any other field: type, direction, position, radius, angular radius, spot),
  // and every light when their number changed, has its cone query re-run by the next
  // reshade() (only those lights' queries, with no cell work; all of the occlusion pass
  // when one of more than 64 lights moved). Hemisphere lights are Error(Usage), and on
  // any error nothing changes.
  void setLighting(const sh::LightingModel* lighting, const Cubemap* radianceCube);
  // The shading mode and albedo (the options' `mode`, `albedo`); take effect as setLighting's.
  void setShading(ShadingMode mode, float albedo);
  // The shade pass alone on the last frame's pose, visibility and receivers (every disk,
  // or the culled list): no deform, disks, refit, culling or occlusion, except the cone
  // queries setLighting left to run. For a new pose or camera, runFrame. timings() then
  // holds this call's passes (occlusion only when cone queries ran). Error(Usage) before
  // the first runFrame, or with geometryOnly.
  void reshade();
  // occlusion.comp.glsl dispatches since construction, a witness of what ran: full passes
  // (runFrame), and apart from them light-only cone queries (reshade after a light moved
  // or came).
  std::uint64_t occlusionDispatches() const;
  std::uint64_t lightQueryDispatches() const;

  const GpuFrameTimings& timings() const { return timings_; }
  std::size_t diskCount() const;
  std::size_t vertexCount() const;
  std::size_t nodeCount() const;
  int treeDepth() const;
  TreeKind treeKind() const;
  const std::vector<std::uint32_t>& diskOfVertex() const;
  // Receivers of the last frame: all disks, or the visible ones (reads one integer back).
  std::size_t receiverCount() const;
  std::uint64_t nodesVisited() const;  // occluders evaluated in the last frame (one read-back)

  // GPU buffers: per mesh vertex vec4 positions (the deformed pose, w = 1) and vec4
  // radiance (rgb, w = 1), ready to bind as vertex buffers; per disk vec4 radiance.
  GLuint positionBuffer() const;
  GLuint radianceBuffer() const;

  // Read-backs (synchronise): per disk.
  std::vector<glm::vec3> readPositions() const;  // per mesh vertex
  DiskSet readDisks() const;                     // position, normal, area, diskOfVertex
  DiskTree readTree() const;                     // all node fields and topology
  std::vector<float> readVisibility() const;     // disks x directions (stale where culled)
  std::vector<float> readAo() const;             // per disk (stale where culled)
  // Per light, per disk: the light's cone query (as MeshShadingResult::lightVisibility).
  std::vector<std::vector<float>> readLightVisibility() const;
  std::vector<std::uint32_t> readVisibleDisks() const;  // the last culled list, sorted
  std::vector<glm::vec3> readDiskRadiance() const;
  std::vector<glm::vec3> readVertexRadiance() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
  GpuFrameTimings timings_;
};

}  // namespace envlight
