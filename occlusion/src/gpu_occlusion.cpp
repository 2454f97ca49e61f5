#include "envlight/occlusion/gpu_occlusion.h"

#include <glm/vec4.hpp>

#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/gl/program.h"
#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "gpu_layout.h"
#include "gpu_occlusion_pass.h"

namespace envlight {

GpuOcclusion::GpuOcclusion() : pass_(std::make_unique<gpu::OcclusionPass>()) {}
GpuOcclusion::~GpuOcclusion() = default;

OcclusionResult GpuOcclusion::compute(const DiskSet& disks, const DiskTree& tree,
                                      const HemisphereDirections& dirs,
                                      const OcclusionOptions& options, const DiskRegions* regions) {
  const Stopwatch time;
  const std::size_t n = std::size_t(dirs.count);
  pass_->configure(dirs, options, tree, disks.size(), regions, 0, kOcclusionWorkBudget);
  std::vector<glm::vec4> receivers(disks.size()), normals(disks.size());
  for (std::size_t r = 0; r < disks.size(); ++r) {
    receivers[r] = glm::vec4(disks.position[r], disks.area[r]);
    normals[r] = glm::vec4(disks.normal[r], 0.0f);
  }
  gpu::upload(nodes_, gpu::packNodes(tree));
  gpu::upload(receivers_, receivers);
  gpu::upload(normals_, normals);

  glBeginQuery(GL_TIME_ELAPSED, timer_);
  pass_->run({.nodes = nodes_, .positions = receivers_, .normals = normals_}, false);
  glEndQuery(GL_TIME_ELAPSED);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);

  OcclusionResult result;
  result.visibility = gl::readBuffer<float>(pass_->visibility(), disks.size() * n);
  result.nodesVisited = pass_->nodesVisited();
  GLuint64 ns = 0;
  glGetQueryObjectui64v(timer_, GL_QUERY_RESULT, &ns);
  gpuMs_ = double(ns) * 1e-6;
  glUseProgram(0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throwRuntimeError("OpenGL", "occlusion pass failed with GL error " + std::to_string(e) +
                                    (e == GL_OUT_OF_MEMORY ? " (out of memory)" : ""));
  }
  // AO as occlusion.cpp sums it: the cells in order, in float.
  result.ao.assign(disks.size(), 1.0f);
  for (std::size_t r = 0; r < disks.size(); ++r) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < n; ++k) sum += result.visibility[r * n + k];
    result.ao[r] = sum / float(n);
  }
  result.milliseconds = time.milliseconds();
  return result;
}

}  // namespace envlight
