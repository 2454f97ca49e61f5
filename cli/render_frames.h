// The frame loop of `envlight render`, for one backend at a time: what every frame needs
// (pose, camera, outputs) and what the loop reports (--stats).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "envlight/color/color_config.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/viewer/camera.h"
#include "envlight/viewer/scene_renderer.h"
#include "render_turntable.h"

namespace envlight::cli {

// Frames `first`, `first + 1`, ... (keyframes of an animated mesh, looping), written to
// `out` (and `exr`): each one when the name has '#'s, else only the last.
struct FrameSequence {
  int first = 0;
  int count = 1;
  std::string out, exr;
  bool cull = false;     // GPU: image-space culling
  bool profile = false;  // GPU: per-pass wall times (glFinish between passes)
  int shadeEvery =
      1;  // CPU: re-shade every k-th frame of an animation (auto quality), reuse in between
  std::optional<EnvRotation> envRotation;  // a lighting turntable (render_turntable.h)
  // The exposure from the first frame's shading (viewer/auto_exposure.h) instead of
  // view.exposureEv, for every frame.
  bool autoExposure = false;
  std::size_t exposureTriangles = SIZE_MAX;  // the mesh's own (not a ground's)
};

struct FrameLoop {
  FrameSequence seq;
  const Mesh& mesh;
  std::size_t keyframes;
  int width, height;
  const viewer::Camera& camera;
  const color::ColorConfig& colorConfig;
  color::ViewSettings& view;  // autoExposure sets its exposureEv
  viewer::SceneRenderer& renderer;

  std::size_t key(int f) const;  // the keyframe of frame f
  int number(int f) const;  // frame f's number in a sequence's names: its keyframe, or first + f
  // The lighting of frame f (turned for a turntable; the background turned with it).
  sh::LightingModel lightingAt(int f, const sh::LightingModel& lighting) const;
  double drawAndWrite(int f) const;  // draws frame f, writes it when due; the draw's ms
};

struct LoopReport {
  double loopMs = 0.0, meanAo = 1.0;
  std::size_t disks = 0;
  std::vector<std::string> statLines;  // for --stats
};

// shadeMesh per pose (a static mesh once, for every frame of a turntable too: the frames
// re-shade the kept visibility, and re-query only the lights that turned): the CPU tree,
// or the Embree reference.
LoopReport renderOnCpu(const FrameLoop& loop, const sh::LightingModel& lighting,
                       const MeshShadingOptions& shading);
// The per-frame GPU pipeline (deform, disks, refit, cull, occlusion, shade).
LoopReport renderOnGpu(const FrameLoop& loop, const sh::LightingModel& lighting,
                       const MeshShadingOptions& shading);

}  // namespace envlight::cli
