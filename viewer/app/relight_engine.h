// The viewer's GPU pipeline and reference (the CPU path is visibility_worker.h, geometry
// in the background, and relighter.h, the shading from kept visibility): the per-frame
// GPU pipeline (occlusion/gpu_frame_pipeline.h: deform, disks, refit,
// culling, occlusion, shading as compute passes), run per frame; and the Embree
// reference, which takes seconds, in a background thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/occlusion/mesh_shading.h"
#include "view_state.h"

namespace envlight::view {

struct ShadeStats {
  double treeMs = 0.0, occlusionMs = 0.0, shadeMs = 0.0, gpuMs = 0.0, totalMs = 0.0;
  double cullMs = 0.0, deformMs = 0.0;  // GPU pipeline only
  std::uint64_t nodesVisited = 0;
  std::size_t receivers = 0;  // disks shaded
  std::size_t treeNodes = 0;
};

struct ShadeOutput {
  std::vector<glm::vec3> vertexRadiance;  // empty from the GPU pipeline: see the buffers
  ShadeStats stats;
  // runPipeline: the pipeline's vec4 position and radiance buffers, valid until the
  // next runPipeline or dropPipeline (SceneRenderer::useVertexBuffers draws them).
  GLuint positionBuffer = 0, radianceBuffer = 0;
  std::size_t vertexCount = 0;
};

// What a GPU pipeline frame is asked for: the pipeline is rebuilt when `buildKey`
// changes (mesh, options), given new lighting (setLighting, setShading) when
// `lightingKey` or the albedo does, and runs a frame (runFrame) when `frame`, else only
// re-shades (reshade).
struct PipelineRequest {
  std::uint64_t buildKey = 0, lightingKey = 0;
  bool frame = true;
  double timeSeconds = 0.0;  // of the animation
  glm::mat4 viewProjection{1.0f};
  int width = 1, height = 1;  // the viewport (culling)
};

// The shadeMesh options of a view mode and the occlusion settings.
MeshShadingOptions shadingOptionsFor(ViewMode mode, const OcclusionSettings& settings);

class RelightEngine {
 public:
  ~RelightEngine();

  // The GPU pipeline for `request` (see PipelineRequest). Its radiance stays in its own
  // buffers (drawn as they are).
  ShadeOutput runPipeline(const Mesh& mesh, const sh::LightingModel& lighting, ViewMode mode,
                          const OcclusionSettings& settings, const PipelineRequest& request);
  // Full occlusion passes the pipelines ran since the window opened (print-stats).
  std::uint64_t pipelineOcclusionRuns() const;
  void dropPipeline();

  // Starts the Embree reference for these inputs in the background, unless the one
  // running or finished was started with the same `key`. A new key abandons the
  // previous job's result (it still runs to its end: Embree has no cancellation).
  void startReference(std::shared_ptr<const Mesh> mesh, std::vector<glm::vec3> pose,
                      sh::LightingModel lighting, const OcclusionSettings& settings,
                      std::uint64_t key);
  bool referenceBusy() const;
  double referenceSeconds() const;  // since the running job started
  // The result for `key`, when it is done (errors are rethrown from here once).
  const ShadeOutput* reference(std::uint64_t key);
  void waitReference();

 private:
  struct Job {
    std::uint64_t key = 0;
    std::future<ShadeOutput> future;
    std::optional<ShadeOutput> result;
    std::chrono::steady_clock::time_point started;
  };
  void collect();
  std::unique_ptr<Job> job_;
  std::unique_ptr<GpuFramePipeline> pipeline_;
  std::uint64_t pipelineKey_ = ~std::uint64_t(0), lightingKey_ = ~std::uint64_t(0);
  float albedo_ = -1.0f;
  ViewMode mode_ = ViewMode::None;
  std::uint64_t pastPipelineRuns_ = 0;           // of the pipelines dropped
  std::vector<std::unique_ptr<Job>> abandoned_;  // still running; joined before exit
};

}  // namespace envlight::view
