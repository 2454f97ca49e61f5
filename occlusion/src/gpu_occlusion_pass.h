// occlusion.comp.glsl as one pass object, the single host of the occlusion dispatch for
// both GPU paths: GpuOcclusion (a standalone pass on uploaded disks) and GpuFramePipeline
// (per frame, on the disks and tree its own passes left resident). It owns the program,
// the cell tables, the outputs and the traversal's cursors, sets the uniforms, and runs
// the resumable dispatch loop and Bunnell's second pass. Private to the library.
#pragma once

#include <cstddef>
#include <cstdint>

#include <epoxy/gl.h>

#include <glm/vec2.hpp>

#include "envlight/gl/objects.h"
#include "envlight/occlusion/directions.h"
#include "envlight/occlusion/disk_regions.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/frame_topology.h"
#include "envlight/occlusion/occlusion.h"

namespace envlight::gpu {

// The buffers the pass reads that its host owns (occlusion.comp.glsl's bindings).
struct OcclusionInputs {
  GLuint nodes = 0;      // 0: gpu_layout.h's GpuNode per tree node
  GLuint positions = 0;  // 1: vec4 per disk, xyz its centre (also the near field's corners)
  GLuint normals = 0;    // 2: vec4 per disk, xyz its unit normal
  // 7: the culling pass's compacted list (its header is the indirect dispatch), read when
  // run's `useList`; 0: the pass's own empty list.
  GLuint receiverList = 0;
  // 13 and 14: light_cap.glsl's lights and their per-receiver cone visibility (disks x
  // lights x accumulatorSets floats); 0 with no lights (configure's lightCount 0).
  GLuint lights = 0, lightVisibility = 0;
};

class OcclusionPass {
 public:
  // Needs a current 4.5 context; compiles occlusion.comp.glsl and node_ao.comp.glsl.
  OcclusionPass();

  // Sets the pass up for `disks` receivers (receiver r is disk r) over `tree` with the
  // cells of `dirs` (at most 64: Error(Usage, "--dirs")) and `options` (bruteForce runs
  // as lod 0). `regions`: the exact near field's pieces, required with
  // options.exactNearField (gpu_layout.h's checkNearField), else ignored. Visibility and
  // AO start at 1 (what a receiver never dispatched keeps). `workBudget`: loop
  // iterations per receiver and dispatch (gpu_frame_pipeline.h's kOcclusionWorkBudget).
  void configure(const HemisphereDirections& dirs, const OcclusionOptions& options,
                 const DiskTree& tree, std::size_t disks, const DiskRegions* regions,
                 std::size_t lightCount, unsigned workBudget);

  // Every receiver (or with `useList` the list's) to the end of its traversal; with
  // Bunnell's combine the first pass runs on every disk (culled ones occlude too), then
  // each node's AO, then the weighted pass on the receivers (occlusion.h). Resets the
  // nodes-visited count. Leaves the program bound.
  void run(const OcclusionInputs& in, bool useList);

  // Only the cone queries of the lights whose bits are set in `lights` (light l: bit
  // l % 32 of word l / 32; so lights 0 to 63), on the receivers as run's: a light moved
  // and the cells are still valid. The queried lights' visibility comes out bit for bit
  // as run's; the cells, the AO, the others' visibility and nodesVisited are kept.
  void runLights(const OcclusionInputs& in, bool useList, glm::uvec2 lights);

  // The number of lights in the bound buffers (binding 13, 14), as configure's.
  void setLightCount(std::size_t lightCount);

  // Per receiver and cell: visibility (disks x cells, then with the sides combine the
  // occluders facing away), and AO per receiver (bindings 6 and 8).
  GLuint visibility() const { return visibility_; }
  GLuint ao() const { return ao_; }
  std::uint64_t nodesVisited() const;  // of the last run (one read-back)
  // occlusion.comp.glsl dispatches since construction, by run and by runLights (a test's
  // witness that a pass ran or did not).
  std::uint64_t dispatchCount() const { return dispatches_; }
  std::uint64_t lightDispatchCount() const { return lightDispatches_; }

 private:
  void bind(const OcclusionInputs& in, bool useList);
  void dispatchReceivers(bool useList, std::size_t receivers);
  void runToEnd(bool useList, std::size_t receivers);

  gl::Program program_, nodeAoProgram_;
  gl::Program unionProgram_;  // occlusion_union.comp.glsl, for CoverageKernel::Union
  GLuint active_ = 0;         // the program configure chose
  gl::Buffer subCells_, subOmega_, cellBound_, cellCaps_, visibility_, ao_, stats_, cursor_;
  gl::Buffer regions_;              // the exact near field's pieces (gpu_layout.h's packRegions)
  gl::Buffer levelNodes_, nodeAo_;  // Bunnell's second pass: the tree by level, each node's AO
  gl::Buffer emptyList_;            // binding 7 (and the light bindings) when the host has none
  TreeLevels levels_;
  CombineMode combine_ = CombineMode::Multiplicative;
  std::size_t disks_ = 0, steps_ = 0;  // steps: nodes plus the pieces' triangles
  unsigned workBudget_ = 0;
  std::uint64_t dispatches_ = 0, lightDispatches_ = 0;
  bool lightsOnly_ = false;
};

}  // namespace envlight::gpu
