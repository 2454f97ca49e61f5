// The frame loop of `envlight render`: per frame, the shading (CPU tree or the GPU
// pipeline), the draw, and the output of a single image or a numbered sequence.
#include "render_frames.h"

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <utility>

#include <epoxy/gl.h>

#include <glm/vec4.hpp>

#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/viewer/auto_exposure.h"
#include "render_output.h"

namespace envlight::cli {

std::size_t FrameLoop::key(int f) const {
  return (std::size_t(seq.first) + std::size_t(f)) % keyframes;
}

int FrameLoop::number(int f) const {
  return keyframes > 1 ? int(key(f)) : seq.first + f;
}

sh::LightingModel FrameLoop::lightingAt(int f, const sh::LightingModel& lighting) const {
  if (!seq.envRotation) return lighting;
  const double degrees = seq.envRotation->degreesAt(f, seq.count);
  renderer.setEnvironmentRotation(float(degrees * std::numbers::pi / 180.0));
  return turnedLighting(lighting, degrees, seq.envRotation->turnedLights);
}

double FrameLoop::drawAndWrite(int f) const {
  const Stopwatch drawTime;
  const ImageRGB linear = renderer.render(camera, width, height);
  const double ms = drawTime.milliseconds();
  if (seq.count == 1 || isFramePattern(seq.out) || f == seq.count - 1) {
    writeRender(seq.count > 1 ? framePath(seq.out, number(f)) : seq.out, linear, colorConfig, view);
    if (!seq.exr.empty())
      writeRender(seq.count > 1 ? framePath(seq.exr, number(f)) : seq.exr, linear, colorConfig,
                  view);
  }
  return ms;
}

namespace {

double meanOf(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += x;
  return v.empty() ? 1.0 : s / double(v.size());
}

std::string formatLine(const char* fmt, auto... args) {
  char line[512];
  std::snprintf(line, sizeof line, fmt, args...);
  return line;
}

}  // namespace

// The CPU path (and the Embree reference): shadeMesh per pose; a static mesh once. The
// frames of a turntable re-shade the kept visibility (shadeFromVisibility) and re-query
// only the lights that turned; the reference has no tree to query, so it traces again.
LoopReport renderOnCpu(const FrameLoop& loop, const sh::LightingModel& lighting,
                       const MeshShadingOptions& shading) {
  LoopReport report;
  MeshShadingResult shaded;
  std::vector<sh::Light> rowLights;  // the light of each row of shaded.lightVisibility
  double shadeMs = 0.0, drawMs = 0.0;
  int shadedFrames = 0, relitFrames = 0;
  std::size_t lightQueries = 0;
  const bool reference = shading.backend == OcclusionBackend::Reference;
  const Stopwatch frames;
  for (int f = 0; f < loop.seq.count; ++f) {
    const std::vector<glm::vec3> pose =
        poseAtFrame(loop.mesh, loop.mesh.animated() ? loop.key(f) : 0);
    const sh::LightingModel lit = loop.lightingAt(f, lighting);
    // Every frame of an animation moves the mesh; its shading is redone every
    // `shadeEvery` frames (the auto quality's update interval) and reused in between.
    const bool moved =
        f == 0 || (loop.mesh.animated() && f % std::max(loop.seq.shadeEvery, 1) == 0);
    const Stopwatch shadeTime;
    if (moved || (reference && loop.seq.envRotation)) {
      shaded = shadeMesh(loop.mesh, pose, &lit, shading);
      rowLights = lit.lights;
      ++shadedFrames;
      loop.renderer.setMesh(pose, loop.mesh.triangles);
      loop.renderer.setVertexRadiance(shaded.vertexRadiance);
    } else if (loop.seq.envRotation) {
      for (std::size_t l = 0; l < lit.lights.size(); ++l) {
        if (castsSameShadows(rowLights[l], lit.lights[l])) continue;
        shaded.lightVisibility[l] = queryLightVisibility(shaded, lit.lights[l], shading.occlusion);
        ++lightQueries;
      }
      rowLights = lit.lights;
      shadeFromVisibility(loop.mesh, lit, shading, shaded);
      ++relitFrames;
      if (loop.mesh.animated()) loop.renderer.setPositions(pose);
      loop.renderer.setVertexRadiance(shaded.vertexRadiance);
    } else if (loop.mesh.animated()) {
      loop.renderer.setPositions(pose);
    }
    shadeMs += shadeTime.milliseconds();
    if (f == 0 && loop.seq.autoExposure) {
      loop.view.exposureEv = viewer::autoExposureEv(
          pose, loop.mesh.triangles, shaded.vertexRadiance, loop.seq.exposureTriangles);
    }
    drawMs += loop.drawAndWrite(f);
  }
  report.loopMs = frames.milliseconds();
  report.disks = shaded.disks.size();
  report.meanAo = meanOf(shaded.occlusion.ao);
  const double n = double(loop.seq.count);
  report.statLines.push_back(
      formatLine("per shaded frame: %.2f ms (tree %.2f, occlusion %.2f, shading %.2f) on the CPU",
                 shadeMs / double(shadedFrames + relitFrames), shaded.treeMs, shaded.occlusionMs,
                 shaded.shadeMs));
  report.statLines.push_back(formatLine("per frame: draw + read-back %.2f ms", drawMs / n));
  if (loop.mesh.animated()) {
    report.statLines.push_back(formatLine("shaded %d of %d frames (every %d)", shadedFrames,
                                          loop.seq.count, std::max(loop.seq.shadeEvery, 1)));
  }
  if (loop.seq.envRotation) {
    report.statLines.push_back(
        shadedFrames == 1
            ? formatLine(
                  "occlusion: computed once for all %d frames (static mesh); %d frames re-shaded "
                  "from it, %zu light queries for the lights that turned",
                  loop.seq.count, relitFrames, lightQueries)
            : formatLine("occlusion: computed for %d of %d frames; %d re-shaded, %zu light queries",
                         shadedFrames, loop.seq.count, relitFrames, lightQueries));
  }
  if (loop.seq.autoExposure)
    report.statLines.push_back(formatLine("auto exposure: %.3f EV", loop.view.exposureEv));
  report.statLines.push_back(formatLine("receivers: %zu of %zu (the CPU path does not cull)",
                                        shaded.disks.size(), shaded.disks.size()));
  return report;
}

// The GPU path: the per-frame pipeline (deform, disks, refit, cull, occlusion, shade as
// compute passes); the draw reads its pose and radiance buffers directly.
LoopReport renderOnGpu(const FrameLoop& loop, const sh::LightingModel& lighting,
                       const MeshShadingOptions& shading) {
  const sh::LightingModel first = loop.lightingAt(0, lighting);  // turned for a turntable
  GpuFrameOptions g = frameOptionsFor(shading, &first);
  g.profile = loop.seq.profile;
  GpuFramePipeline pipeline(loop.mesh, g);
  int relitFrames = 0;
  const float aspect = float(loop.width) / float(loop.height);
  const glm::mat4 viewProjection = loop.camera.projection(aspect) * loop.camera.view();
  const double fps = loop.mesh.framesPerSecond > 0.0 ? loop.mesh.framesPerSecond : 30.0;
  LoopReport report;
  GpuPassTimes wall, gpu;
  double pipelineMs = 0.0, drawMs = 0.0, meanAo = 1.0;
  std::size_t receivers = 0;
  const Stopwatch frames;
  for (int f = 0; f < loop.seq.count; ++f) {
    const Stopwatch frameTime;
    if (f > 0 && loop.seq.envRotation) {
      // A turntable relights the live pipeline (its visibility kept; the lights that
      // turned re-query); a static mesh needs no new frame.
      const sh::LightingModel lit = loop.lightingAt(f, lighting);
      pipeline.setLighting(&lit, nullptr);
      ++relitFrames;
    }
    if (f == 0 || loop.mesh.animated() || !loop.seq.envRotation) {
      pipeline.runFrame(double(loop.key(f)) / fps, viewProjection, loop.width, loop.height,
                        loop.seq.cull);
    } else {
      pipeline.reshade();
    }
    pipelineMs += frameTime.milliseconds();
    const GpuFrameTimings& t = pipeline.timings();
    for (auto [sum, add] : {std::pair{&wall, &t.wall}, std::pair{&gpu, &t.gpu}}) {
      sum->deform += add->deform, sum->disks += add->disks, sum->refit += add->refit;
      sum->cull += add->cull, sum->occlusion += add->occlusion, sum->shade += add->shade;
    }
    receivers = pipeline.receiverCount();
    // The pipeline's own buffers, drawn as they are: no read-back per frame.
    loop.renderer.useVertexBuffers(pipeline.positionBuffer(), pipeline.radianceBuffer(),
                                   pipeline.vertexCount());
    if (f == 0 && loop.seq.autoExposure) {
      // The first frame's radiance, read back once for the exposure (vec4 per vertex).
      std::vector<glm::vec4> rgba(pipeline.vertexCount());
      glGetNamedBufferSubData(pipeline.radianceBuffer(), 0,
                              GLsizeiptr(rgba.size() * sizeof(glm::vec4)), rgba.data());
      std::vector<glm::vec3> radiance(rgba.begin(), rgba.end());
      loop.view.exposureEv =
          viewer::autoExposureEv(poseAtFrame(loop.mesh, loop.mesh.animated() ? loop.key(0) : 0),
                                 loop.mesh.triangles, radiance, loop.seq.exposureTriangles);
    }
    drawMs += loop.drawAndWrite(f);
    if (f == loop.seq.count - 1) meanAo = meanOf(pipeline.readAo());
  }
  report.loopMs = frames.milliseconds();
  report.disks = pipeline.diskCount();
  report.meanAo = meanAo;
  const double n = double(loop.seq.count);
  report.statLines.push_back(formatLine("per frame: pipeline %.2f ms, draw + read-back %.2f ms",
                                        pipelineMs / n, drawMs / n));
  report.statLines.push_back(
      formatLine("passes, wall ms with glFinish: deform %.2f, disks %.2f, refit %.2f, cull %.2f, "
                 "occlusion %.2f, shade %.2f",
                 wall.deform / n, wall.disks / n, wall.refit / n, wall.cull / n, wall.occlusion / n,
                 wall.shade / n));
  // Some drivers (llvmpipe) implement timer queries that read about 0: say so when these
  // do, not on every driver.
  const double gpuTotal = gpu.deform + gpu.disks + gpu.refit + gpu.cull + gpu.occlusion + gpu.shade;
  const double wallTotal =
      wall.deform + wall.disks + wall.refit + wall.cull + wall.occlusion + wall.shade;
  const char* timerNote = gpuTotal < 1e-3 * wallTotal
                              ? " (this driver's timer queries read ~0: see the wall times)"
                              : "";
  report.statLines.push_back(
      formatLine("passes, GPU timer ms: deform %.3f, disks %.3f, refit %.3f, cull %.3f, "
                 "occlusion %.3f, shade %.3f%s",
                 gpu.deform / n, gpu.disks / n, gpu.refit / n, gpu.cull / n, gpu.occlusion / n,
                 gpu.shade / n, timerNote));
  if (loop.seq.envRotation) {
    report.statLines.push_back(
        formatLine("occlusion: %s; %d frames relit on the live pipeline (setLighting, reshade), "
                   "%llu light-only cone dispatches",
                   loop.mesh.animated() ? "every frame (animated)" : "computed once for all frames",
                   relitFrames, (unsigned long long)pipeline.lightQueryDispatches()));
  }
  report.statLines.push_back(
      formatLine("visible vertices (receivers): %zu of %zu disks%s; nodes visited %llu", receivers,
                 pipeline.diskCount(), loop.seq.cull ? " (image-space culling)" : " (no culling)",
                 (unsigned long long)pipeline.nodesVisited()));
  return report;
}

}  // namespace envlight::cli
