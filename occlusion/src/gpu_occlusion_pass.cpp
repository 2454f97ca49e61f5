#include "gpu_occlusion_pass.h"

#include <algorithm>
#include <string>
#include <vector>

#include "envlight/core/error.h"
#include "envlight/gl/program.h"
#include "envlight/occlusion/sub_cells.h"
#include "envlight_occlusion_embedded.h"
#include "gpu_layout.h"
#include "union_occlusion.h"

namespace envlight::gpu {

namespace {

static_assert(kSub * kSub == 25, "occlusion.comp.glsl unrolls 25 sub-cells per cell");

constexpr GLuint kGroup = 64;  // occlusion.comp.glsl's local_size_x
GLuint groups(std::size_t n) {
  return GLuint((n + kGroup - 1) / kGroup);
}

// node_ao.comp.glsl over the tree, deepest level first (children before parents), with
// Nodes (0), LevelNodes (3), Ao (8) and NodeAo (16) bound.
void dispatchNodeAo(GLuint program, const TreeLevels& levels) {
  glUseProgram(program);
  const GLint first = glGetUniformLocation(program, "levelFirst"),
              count = glGetUniformLocation(program, "levelCount");
  for (std::size_t l = levels.levels(); l-- > 0;) {
    const std::uint32_t begin = levels.offset[l], n = levels.offset[l + 1] - begin;
    glUniform1ui(first, begin);
    glUniform1ui(count, n);
    glDispatchCompute(groups(n), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
}

}  // namespace

OcclusionPass::OcclusionPass() {
  program_ = gl::linkProgram(
      {{GL_COMPUTE_SHADER, withIncludes(shaders::occlusion_comp), "occlusion.comp.glsl"}});
  unionProgram_ = gl::linkProgram({{GL_COMPUTE_SHADER, withIncludes(shaders::occlusion_union_comp),
                                    "occlusion_union.comp.glsl"}});
  active_ = program_;
  nodeAoProgram_ = gl::linkProgram(
      {{GL_COMPUTE_SHADER, std::string(shaders::node_ao_comp), "node_ao.comp.glsl"}});
  // The list's header with no receivers: group counts 0, 1, 1, count 0.
  upload(emptyList_, std::vector<std::uint32_t>{0u, 1u, 1u, 0u}, GL_STATIC_DRAW);
}

void OcclusionPass::configure(const HemisphereDirections& dirs, const OcclusionOptions& options,
                              const DiskTree& tree, std::size_t disks, const DiskRegions* regions,
                              std::size_t lightCount, unsigned workBudget) {
  const std::size_t n = std::size_t(dirs.count);
  if (n > 64) throwUsageError("--dirs", "the GPU pass supports at most 64 directions");
  checkNearField(options, regions, disks);
  disks_ = disks;
  combine_ = options.combine;
  workBudget_ = workBudget;
  const bool unionKernel = options.kernel == CoverageKernel::Union;
  if (unionKernel) detail::unionSides(options);  // the CPU's check: sides or sum
  active_ = unionKernel ? GLuint(unionProgram_) : GLuint(program_);
  const CellTables cells = unionKernel ? packSubDirections(dirs) : packCells(dirs);
  upload(subCells_, cells.subCells, GL_STATIC_DRAW);
  upload(subOmega_, cells.subOmega, GL_STATIC_DRAW);
  upload(cellBound_, cells.cellBound, GL_STATIC_DRAW);
  upload(cellCaps_, cells.cellCaps, GL_STATIC_DRAW);
  const float one = 1.0f;
  allocate<float>(visibility_, disks * cellFloats(options, dirs));
  glClearNamedBufferData(visibility_, GL_R32F, GL_RED, GL_FLOAT, &one);
  allocate<float>(ao_, disks);
  glClearNamedBufferData(ao_, GL_R32F, GL_RED, GL_FLOAT, &one);
  upload(stats_, std::vector<std::uint32_t>{0u, 0u});  // nodes visited, unfinished receivers
  allocate<GpuCursor>(cursor_, disks);
  // The near field's pieces; their corners are the receivers' positions (binding 1).
  upload(regions_,
         options.exactNearField ? packRegions(*regions) : std::vector<std::uint32_t>(2, 0u),
         GL_STATIC_DRAW);
  steps_ = tree.nodeCount() + (options.exactNearField ? regions->others.size() : 0);
  levels_ = options.combine == CombineMode::Bunnell ? treeLevels(tree) : TreeLevels{};
  upload(levelNodes_, levels_.node, GL_STATIC_DRAW);
  allocate<float>(nodeAo_, tree.nodeCount());

  setUint(active_, "receiverCount", disks);
  setUint(active_, "nodeCount", tree.nodeCount());
  setUint(active_, "cellCount", n);
  const int q = subDirectionsPerSide(dirs.side);
  setUint(active_, "perCell", std::size_t(q * q));
  setUint(active_, "cellSide", std::size_t(dirs.side));
  setUint(active_, "blendSide", std::size_t(blendCellsPerSide(q)));
  setFloat(active_, "lod",
           options.bruteForce ? 0.0f : options.lod);  // brute force: every node opened
  setFloat(active_, "minCoherence", options.minCoherence);
  setUint(active_, "combineMode", combineCode(options.combine));
  setUint(active_, "coverageKernel", kernelCode(options.kernel));
  setInt(active_, "exactNearField", options.exactNearField ? 1 : 0);
  setInt(active_, "bunnellSolidAngle", options.solidAngle == SolidAngleModel::Bunnell ? 1 : 0);
  setFloat(active_, "nearFieldRadii", options.nearFieldRadii);
  setInt(active_, "weightByAo", 0);
  setInt(active_, "lightsOnly", 0);
  setLightCount(lightCount);
  setUint(active_, "workBudget", std::max(workBudget, 1u));
}

void OcclusionPass::setLightCount(std::size_t lightCount) {
  setUint(active_, "lightCount", lightCount);
}

void OcclusionPass::dispatchReceivers(bool useList, std::size_t receivers) {
  setInt(active_, "useReceiverList", useList ? 1 : 0);
  glUseProgram(active_);
  if (useList) {
    glDispatchComputeIndirect(0);  // the list bound as GL_DISPATCH_INDIRECT_BUFFER by run
  } else {
    glDispatchCompute(groups(receivers), 1, 1);
  }
  ++(lightsOnly_ ? lightDispatches_ : dispatches_);
}

// Runs the pass to the end: clears the receivers' cursors (binding 17) and the stats'
// `unfinished` count (its second uint), dispatches, and dispatches again while any
// receiver stopped at its budget. Each round advances every unfinished receiver by at
// least one node or one triangle of an exact near-field piece, so there are at most
// steps_ rounds (each piece is measured at most once per receiver); one for most scenes,
// each a 4-byte read-back.
void OcclusionPass::runToEnd(bool useList, std::size_t receivers) {
  const GLuint zero = 0;
  glClearNamedBufferData(cursor_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  for (std::size_t round = 0;; ++round) {
    glClearNamedBufferSubData(stats_, GL_R32UI, sizeof(GLuint), sizeof(GLuint), GL_RED_INTEGER,
                              GL_UNSIGNED_INT, &zero);
    dispatchReceivers(useList, receivers);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    GLuint unfinished = 0;
    glGetNamedBufferSubData(stats_, sizeof(GLuint), sizeof(GLuint), &unfinished);
    if (unfinished == 0) return;
    if (round > steps_) throwRuntimeError("OpenGL", "the occlusion traversal made no progress");
  }
}

void OcclusionPass::bind(const OcclusionInputs& in, bool useList) {
  const GLuint list = in.receiverList ? in.receiverList : GLuint(emptyList_);
  const GLuint buffers[] = {in.nodes,   in.positions, in.normals, subCells_, subOmega_,
                            cellBound_, visibility_,  list,       ao_,       stats_};
  for (GLuint b = 0; b < 10; ++b) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, buffers[b]);
  // With no lights (lightCount 0) their bindings are left unread but must be valid.
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 13, in.lights ? in.lights : GLuint(emptyList_));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 14,
                   in.lightVisibility ? in.lightVisibility : GLuint(emptyList_));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 15, cellCaps_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 16, nodeAo_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 17, cursor_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 18, regions_);
  if (useList) glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, list);
}

void OcclusionPass::run(const OcclusionInputs& in, bool useList) {
  const GLuint zero = 0;
  glClearNamedBufferSubData(stats_, GL_R32UI, 0, sizeof(GLuint), GL_RED_INTEGER, GL_UNSIGNED_INT,
                            &zero);
  bind(in, useList);
  if (combine_ == CombineMode::Bunnell) {
    runToEnd(false, disks_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, levelNodes_);
    dispatchNodeAo(nodeAoProgram_, levels_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, subCells_);
    setInt(active_, "weightByAo", 1);
    runToEnd(useList, disks_);
    setInt(active_, "weightByAo", 0);
  } else {
    runToEnd(useList, disks_);
  }
  if (useList) glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  glUseProgram(active_);
}

void OcclusionPass::runLights(const OcclusionInputs& in, bool useList, glm::uvec2 lights) {
  if ((lights.x | lights.y) == 0u) return;
  bind(in, useList);
  // The lights are never weighted by AO: one pass gives what Bunnell's two leave.
  setInt(active_, "lightsOnly", 1);
  glProgramUniform2ui(active_, glGetUniformLocation(active_, "lightQuery"), lights.x, lights.y);
  lightsOnly_ = true;
  runToEnd(useList, disks_);
  lightsOnly_ = false;
  setInt(active_, "lightsOnly", 0);
  if (useList) glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  glUseProgram(active_);
}

std::uint64_t OcclusionPass::nodesVisited() const {
  return gl::readBuffer<std::uint32_t>(stats_, 1)[0];
}

}  // namespace envlight::gpu
