// `envlight occlusion --backend gpu`: one frame of the per-frame GPU pipeline
// (GpuFramePipeline: deform, disks, refit, occlusion, shade; paper, sec. 2-4) for the
// pose `--frame` names, read back into shadeMesh's result form so that the command has
// one JSON writer for every backend. No culling: there is no camera, every disk is a
// receiver, as on the CPU.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/occlusion/mesh_shading.h"

namespace envlight::cli {

struct GpuOcclusionFrame {
  MeshShadingResult
      result;  // as shadeMesh fills it; occlusionMs and shadeMs are the passes' wall ms
  GpuFrameTimings
      timings;  // per pass: wall ms with glFinish between passes, and the GL timer queries
  double setupMs =
      0.0;  // the pipeline's construction: welding, adjacency, rest tree, programs, uploads
  double readBackMs = 0.0;  // the read-backs into `result`
  std::size_t receivers = 0;
  // Receivers whose AO is not the mean of their visibilities: the pass stopped before its
  // last loop (llvmpipe ends every loop of an invocation past 65535 iterations in all,
  // docs/design.md, "The GPU on llvmpipe"), so their values are truncated. 0 on a correct run.
  std::size_t truncatedReceivers = 0;
};

// The time at which the pipeline's deform pass poses `mesh` exactly at `keyframe`
// (posePhase gives that keyframe with weight 0, so the interpolation is the keyframe
// itself, bit for bit). 0 for a static mesh.
double keyframeTime(const Mesh& mesh, int keyframe);

// Needs a current OpenGL 4.5 context. `keyframe` is the pose (MeshInput::frame): the
// same positions the CPU backend shades. Options the pipeline does not support (over 64
// directions, hemisphere lights) are Error(Usage) naming the option.
GpuOcclusionFrame runGpuOcclusionFrame(const Mesh& mesh, int keyframe,
                                       const sh::LightingModel* lighting,
                                       const MeshShadingOptions& options);

// What the user should know about the run, one line each after "envlight: " (the
// library prints nothing): truncated receivers.
std::vector<std::string> gpuFrameMessages(const GpuOcclusionFrame& frame);

// The gpu run's own stats: the pipeline, its receivers, the renderer, the timer queries.
void addGpuFrameStats(const GpuOcclusionFrame& frame, const MeshShadingResult& result,
                      const std::string& renderer, nlohmann::json& stats);

// timing_ms of a gpu run: wall ms, glFinish after each pass. `occlusion` and `shading`
// mean what they do for the CPU backend (`shading` is the shade pass); the tree is built
// once, in `setup`, and refitted per frame (`refit`).
nlohmann::json gpuFrameTimings(const GpuOcclusionFrame& frame, double totalMs, double loadMs,
                               double contextMs);

}  // namespace envlight::cli
