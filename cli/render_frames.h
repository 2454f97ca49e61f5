// The frame loop of `envlight render`, for one backend at a time: what every frame needs
// (pose, camera, outputs) and what the loop reports (--stats).
#pragma once

#include <string>
#include <vector>

#include "envlight/color/color_config.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/viewer/camera.h"
#include "envlight/viewer/scene_renderer.h"

namespace envlight::cli {

// Frames `first`, `first + 1`, ... (keyframes of an animated mesh, looping), written to
// `out` (and `exr`): each one when the name has '#'s, else only the last.
struct FrameSequence {
  int first = 0;
  int count = 1;
  std::string out, exr;
  bool cull = false;     // GPU: image-space culling
  bool profile = false;  // GPU: per-pass wall times (glFinish between passes)
  int shadeEvery = 1;    // CPU: re-shade every k-th frame of an animation (auto quality), reuse in between
};

struct FrameLoop {
  FrameSequence seq;
  const Mesh& mesh;
  std::size_t keyframes;
  int width, height;
  const viewer::Camera& camera;
  const color::ColorConfig& colorConfig;
  const color::ViewSettings& view;
  viewer::SceneRenderer& renderer;

  std::size_t key(int f) const;      // the keyframe of frame f
  double drawAndWrite(int f) const;  // draws frame f, writes it when due; the draw's ms
};

struct LoopReport {
  double loopMs = 0.0, meanAo = 1.0;
  std::size_t disks = 0;
  std::vector<std::string> statLines;  // for --stats
};

// shadeMesh per pose (a static mesh once): the CPU tree, or the Embree reference.
LoopReport renderOnCpu(const FrameLoop& loop, const sh::LightingModel& lighting, const MeshShadingOptions& shading);
// The per-frame GPU pipeline (deform, disks, refit, cull, occlusion, shade).
LoopReport renderOnGpu(const FrameLoop& loop, const sh::LightingModel& lighting, const MeshShadingOptions& shading);

}  // namespace envlight::cli
