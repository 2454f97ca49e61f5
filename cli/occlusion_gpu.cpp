#include "occlusion_gpu.h"

#include <cmath>
#include <limits>
#include <optional>

#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/disks.h"

namespace envlight::cli {

double keyframeTime(const Mesh& mesh, int keyframe) {
  if (!mesh.animated() || keyframe == 0) return 0.0;
  if (mesh.skin) return double(keyframe) / mesh.framesPerSecond;  // poseAtFrame's time exactly
  // K / fps can land an ulp short of K once multiplied back (posePhase's frame = time *
  // fps); posePhase snaps a weight that rounds to 1 onto the next keyframe, but nudging
  // the time up until the phase is exactly (K, weight 0) does not lean on that.
  double time = double(keyframe) / mesh.framesPerSecond;
  for (int nudge = 0; nudge < 8; ++nudge) {
    const PosePhase phase = posePhase(mesh, time);
    if (phase.first == std::size_t(keyframe) && phase.t == 0.0f) return time;
    time = std::nextafter(time, std::numeric_limits<double>::infinity());
  }
  throwRuntimeError(mesh.name, "no time poses keyframe " + std::to_string(keyframe) + " exactly");
}

namespace {

// The pass sums each receiver's AO from its cells in order, in float, as its very last
// loop; the same sum here differs only where that loop did not run to the end.
std::size_t countTruncated(const std::vector<float>& visibility, const std::vector<float>& ao,
                           std::size_t cells) {
  std::size_t count = 0;
  for (std::size_t r = 0; r < ao.size(); ++r) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < cells; ++k) sum += visibility[r * cells + k];
    if (!(std::abs(sum / float(cells) - ao[r]) <= 1e-5f)) ++count;
  }
  return count;
}

}  // namespace

GpuOcclusionFrame runGpuOcclusionFrame(const Mesh& mesh, int keyframe,
                                       const sh::LightingModel* lighting,
                                       const MeshShadingOptions& options) {
  // The pipeline takes its pose from a time; an animated mesh without a keyframe rate
  // would stay at its rest pose, so such a mesh is played at one keyframe per second.
  std::optional<Mesh> timed;
  if (mesh.animated() && !(mesh.framesPerSecond > 0.0)) {
    timed = mesh;
    timed->framesPerSecond = 1.0;
  }
  const Mesh& m = timed ? *timed : mesh;

  GpuFrameOptions g = frameOptionsFor(options, lighting);
  g.profile = true;  // glFinish between passes: llvmpipe's timer queries read ~0, wall times do not

  GpuOcclusionFrame f;
  const Stopwatch setupTime;
  GpuFramePipeline pipeline(m, g);
  f.setupMs = setupTime.milliseconds();
  pipeline.runFrame(keyframeTime(m, keyframe), glm::mat4(1.0f), 0, 0, /*cull=*/false);
  f.timings = pipeline.timings();
  f.receivers = pipeline.receiverCount();

  const Stopwatch readTime;
  MeshShadingResult& r = f.result;
  r.dirs = makeHemisphereDirections(options.directions);
  r.disks = pipeline.readDisks();
  // The disks pass skips zero-area triangles without counting them: count them in the
  // pipeline's own pose by buildDisks' criterion, for the same stat as the CPU backend.
  r.disks.degenerateTriangles =
      buildDisks(pipeline.readPositions(), m.triangles, r.disks.diskOfVertex, r.disks.size())
          .degenerateTriangles;
  r.occlusion.visibility = pipeline.readVisibility();
  r.occlusion.ao = pipeline.readAo();
  r.occlusion.nodesVisited = pipeline.nodesVisited();
  if (lighting) {
    r.lightVisibility = pipeline.readLightVisibility();
    r.diskRadiance = pipeline.readDiskRadiance();
    r.vertexRadiance = pipeline.readVertexRadiance();
  }
  r.treeKind = pipeline.treeKind();
  r.treeDepth = pipeline.treeDepth();
  r.treeNodes = pipeline.nodeCount();
  f.readBackMs = readTime.milliseconds();
  f.truncatedReceivers =
      countTruncated(r.occlusion.visibility, r.occlusion.ao, std::size_t(r.dirs.count));

  const GpuPassTimes& wall = f.timings.wall;
  const GpuPassTimes& timer = f.timings.gpu;
  // No treeMs: the tree is built once in setup and only refitted per frame (wall.refit).
  r.occlusionMs = wall.occlusion;
  r.shadeMs = wall.shade;
  r.gpuMs = timer.deform + timer.disks + timer.refit + timer.occlusion + timer.shade;
  return f;
}

std::vector<std::string> gpuFrameMessages(const GpuOcclusionFrame& frame) {
  std::vector<std::string> lines;
  if (frame.truncatedReceivers > 0) {
    lines.push_back("warning: " + std::to_string(frame.truncatedReceivers) + " of " +
                    std::to_string(frame.receivers) +
                    " receivers ran past the GL driver's loop limit (llvmpipe stops an "
                    "invocation's loops after "
                    "65535 iterations): their values are truncated; --backend cpu, a larger --lod "
                    "or another --tree "
                    "may avoid it");
  }
  return lines;
}

void addGpuFrameStats(const GpuOcclusionFrame& frame, const MeshShadingResult& result,
                      const std::string& renderer, nlohmann::json& stats) {
  const GpuPassTimes& t = frame.timings.gpu;
  stats["pipeline"] = "frame";
  stats["receivers"] = frame.receivers;  // every disk: no camera, no culling
  stats["truncated_receivers"] = frame.truncatedReceivers;
  stats["gpu"] = renderer;
  stats["gpu_ms"] = result.gpuMs;  // the passes' timer queries: ~0 on llvmpipe, see timing_ms
  stats["gpu_timer_ms"] = {{"deform", t.deform},
                           {"disks", t.disks},
                           {"refit", t.refit},
                           {"occlusion", t.occlusion},
                           {"shade", t.shade}};
}

nlohmann::json gpuFrameTimings(const GpuOcclusionFrame& frame, double totalMs, double loadMs,
                               double contextMs) {
  const GpuFrameTimings& t = frame.timings;
  return {{"total", totalMs},       {"load", loadMs},          {"context", contextMs},
          {"setup", frame.setupMs}, {"frame", t.frameMs},      {"deform", t.wall.deform},
          {"disks", t.wall.disks},  {"refit", t.wall.refit},   {"occlusion", t.wall.occlusion},
          {"shade", t.wall.shade},  {"shading", t.wall.shade}, {"read_back", frame.readBackMs}};
}

}  // namespace envlight::cli
