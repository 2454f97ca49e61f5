#include "relight_engine.h"

#include <chrono>

#include "envlight/core/error.h"
#include "envlight/occlusion/occlusion.h"

namespace envlight::view {

MeshShadingOptions shadingOptionsFor(ViewMode mode, const OcclusionSettings& settings) {
  MeshShadingOptions o;
  o.directions = settings.directions;
  o.occlusion.lod = settings.lod;
  o.occlusion.combine = parseCombineMode(settings.combine);
  o.tree = settings.tree;
  o.albedo = settings.albedo;
  o.rays = settings.rays;
  switch (mode) {
    case ViewMode::None:
      o.mode = ShadingMode::None;
      break;
    case ViewMode::Ao:
      o.mode = ShadingMode::Ao;
      break;
    case ViewMode::Aniso:
      o.mode = ShadingMode::Aniso;
      break;
    case ViewMode::Reference:
      o.mode = ShadingMode::Aniso;
      o.backend = OcclusionBackend::Reference;
      return o;
  }
  o.backend = settings.gpu ? OcclusionBackend::Gpu : OcclusionBackend::Cpu;
  return o;
}

namespace {
ShadeOutput run(const Mesh& mesh, const std::vector<glm::vec3>& pose,
                const sh::LightingModel& lighting, const MeshShadingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  MeshShadingResult r = shadeMesh(mesh, pose, &lighting, options);
  ShadeOutput out;
  out.vertexRadiance = std::move(r.vertexRadiance);
  out.stats.treeMs = r.treeMs;
  out.stats.occlusionMs = r.occlusionMs;
  out.stats.shadeMs = r.shadeMs;
  out.stats.gpuMs = r.gpuMs;
  out.stats.nodesVisited = r.occlusion.nodesVisited;
  out.stats.receivers = r.disks.size();
  out.stats.treeNodes = r.treeNodes;
  out.stats.totalMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}
}  // namespace

RelightEngine::~RelightEngine() {
  // Jobs hold their own copies of the inputs, but must end before the process tears
  // down the libraries they run in.
  if (job_ && job_->future.valid()) job_->future.wait();
  for (auto& j : abandoned_) j->future.wait();
}

// Full occlusion passes only: the pipeline counts its light-only cone queries (a moved
// light's) apart.
void RelightEngine::dropPipeline() {
  if (pipeline_) pastPipelineRuns_ += pipeline_->occlusionDispatches();
  pipeline_.reset();
}

std::uint64_t RelightEngine::pipelineOcclusionRuns() const {
  return pastPipelineRuns_ + (pipeline_ ? pipeline_->occlusionDispatches() : 0);
}

ShadeOutput RelightEngine::runPipeline(const Mesh& mesh, const sh::LightingModel& lighting,
                                       ViewMode mode, const OcclusionSettings& settings,
                                       const PipelineRequest& request) {
  if (mode == ViewMode::Reference)
    throwUsageError("mode", "the reference does not run in the GPU pipeline");
  const auto start = std::chrono::steady_clock::now();
  bool frame = request.frame;
  const MeshShadingOptions o = shadingOptionsFor(mode, settings);
  if (!pipeline_ || pipelineKey_ != request.buildKey) {
    dropPipeline();
    GpuFrameOptions options = frameOptionsFor(o, &lighting);
    options.profile = true;  // per-pass wall times for the stats (llvmpipe's timer queries read ~0)
    pipeline_ = std::make_unique<GpuFramePipeline>(mesh, options);
    // Given through setLighting too, so that the first change compares against it.
    pipeline_->setLighting(&lighting, nullptr);
    pipelineKey_ = request.buildKey;
    lightingKey_ = request.lightingKey;
    albedo_ = settings.albedo;
    frame = true;
  } else if (lightingKey_ != request.lightingKey || albedo_ != settings.albedo || mode_ != mode) {
    // Relighting the live pipeline: its cells' visibility is kept, moved lights re-query.
    pipeline_->setLighting(&lighting, nullptr);
    pipeline_->setShading(o.mode, settings.albedo);
    lightingKey_ = request.lightingKey;
    albedo_ = settings.albedo;
  }
  mode_ = mode;
  if (frame) {
    pipeline_->runFrame(request.timeSeconds, request.viewProjection, request.width, request.height,
                        settings.culling);
  } else {
    pipeline_->reshade();
  }
  ShadeOutput out;
  out.positionBuffer = pipeline_->positionBuffer();
  out.radianceBuffer = pipeline_->radianceBuffer();
  out.vertexCount = pipeline_->vertexCount();
  const GpuFrameTimings& t = pipeline_->timings();
  out.stats.treeMs = t.wall.refit;
  out.stats.occlusionMs = t.wall.occlusion;
  out.stats.shadeMs = t.wall.shade;
  out.stats.gpuMs =
      t.gpu.deform + t.gpu.disks + t.gpu.refit + t.gpu.cull + t.gpu.occlusion + t.gpu.shade;
  out.stats.cullMs = t.wall.cull;
  out.stats.deformMs = t.wall.deform + t.wall.disks;
  out.stats.receivers = pipeline_->receiverCount();
  out.stats.nodesVisited = pipeline_->nodesVisited();
  out.stats.treeNodes = pipeline_->nodeCount();
  out.stats.totalMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

void RelightEngine::collect() {
  std::erase_if(abandoned_, [](const std::unique_ptr<Job>& j) {
    return j->future.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  });
}

void RelightEngine::startReference(std::shared_ptr<const Mesh> mesh, std::vector<glm::vec3> pose,
                                   sh::LightingModel lighting, const OcclusionSettings& settings,
                                   std::uint64_t key) {
  collect();
  if (job_ && job_->key == key) return;
  if (job_ && job_->future.valid()) abandoned_.push_back(std::move(job_));
  job_ = std::make_unique<Job>();
  job_->key = key;
  job_->started = std::chrono::steady_clock::now();
  const MeshShadingOptions options = shadingOptionsFor(ViewMode::Reference, settings);
  job_->future =
      std::async(std::launch::async, [mesh, pose = std::move(pose), lighting = std::move(lighting),
                                      options] { return run(*mesh, pose, lighting, options); });
}

bool RelightEngine::referenceBusy() const {
  return job_ && job_->future.valid() &&
         job_->future.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
}

double RelightEngine::referenceSeconds() const {
  if (!job_) return 0.0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - job_->started).count();
}

const ShadeOutput* RelightEngine::reference(std::uint64_t key) {
  if (!job_ || job_->key != key) return nullptr;
  if (job_->result) return &*job_->result;
  if (referenceBusy() || !job_->future.valid()) return nullptr;
  job_->result = job_->future.get();  // rethrows the job's error, once
  return &*job_->result;
}

void RelightEngine::waitReference() {
  if (job_ && job_->future.valid()) job_->future.wait();
}

}  // namespace envlight::view
