// Anisotropic occlusion as an OpenGL 4.5 compute pass (paper, sec. 4: the method is a GPU
// method): the disk tree in shader storage buffers, one invocation per receiver,
// stackless traversal by skip pointers, the kernel of kernel.h in GLSL
// (occlusion/shaders/occlusion.comp.glsl). Tests hold it equal to computeOcclusion.
#pragma once

#include <memory>

#include "envlight/gl/objects.h"
#include "envlight/occlusion/occlusion.h"

namespace envlight {

namespace gpu {
class OcclusionPass;  // occlusion/src/gpu_occlusion_pass.h: the dispatch GpuFramePipeline shares
}

class GpuOcclusion {
 public:
  // Needs a current 4.5 context; compiles the pass (Error(Runtime) with the log).
  GpuOcclusion();
  ~GpuOcclusion();
  GpuOcclusion(const GpuOcclusion&) = delete;
  GpuOcclusion& operator=(const GpuOcclusion&) = delete;

  // Uploads the tree and receivers, dispatches, reads the visibility back. `gpuMs` in
  // the result is the pass's GPU time from a timer query. bruteForce is not offered on the
  // GPU (lod 0 gives the same answer). `regions` as computeOcclusion's: required with
  // options.exactNearField (Error(Usage, "--near-field") when missing or of other disks),
  // uploaded with the disks' positions as the pieces' corners; ignored otherwise.
  OcclusionResult compute(const DiskSet& disks, const DiskTree& tree,
                          const HemisphereDirections& dirs, const OcclusionOptions& options,
                          const DiskRegions* regions = nullptr);

  // The timer query around the dispatch. llvmpipe answers ~0 for it (measured 1e-6 ms:
  // it runs the work later, at the read-back), so there the result's wall-clock
  // `milliseconds` is the figure to report.
  double lastGpuMilliseconds() const { return gpuMs_; }

 private:
  std::unique_ptr<gpu::OcclusionPass> pass_;
  gl::Buffer nodes_, receivers_, normals_;  // the pass's inputs, uploaded by compute
  gl::Query timer_{GL_TIME_ELAPSED};
  double gpuMs_ = 0.0;
};

}  // namespace envlight
