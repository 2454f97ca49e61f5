#include "relighter.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>

#include "envlight/occlusion/disks.h"

namespace envlight::view {

namespace {
double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}
}  // namespace

Relighter::~Relighter() {
  if (job_ && job_->rows.valid()) job_->rows.wait();
}

void Relighter::take(std::shared_ptr<const KeptVisibility> kept) {
  if (kept == kept_) return;
  kept_ = std::move(kept);
  working_ = kept_->result;
  rowLights_ = kept_->lights;
  rowExact_.assign(rowLights_.size(), true);
}

std::vector<glm::vec3> Relighter::shade(const sh::LightingModel& lighting, ShadingMode mode,
                                        float albedo, RelightStats* stats) {
  RelightStats s;
  const auto queryStart = std::chrono::steady_clock::now();
  // Rows for the lights asked for: a kept row when its light casts the same shadows,
  // otherwise the interpolation from the n cells until the exact query arrives.
  std::vector<std::vector<float>> rows;
  std::vector<bool> exact;
  rows.reserve(lighting.lights.size());
  for (const sh::Light& l : lighting.lights) {
    std::size_t found = rowLights_.size();
    for (std::size_t i = 0; i < rowLights_.size() && found == rowLights_.size(); ++i) {
      if (castsSameShadows(rowLights_[i], l) && !working_.lightVisibility[i].empty()) found = i;
    }
    if (found < rowLights_.size()) {
      rows.push_back(std::move(working_.lightVisibility[found]));
      exact.push_back(rowExact_[found]);
      working_.lightVisibility[found].clear();  // taken: a second identical light has its own
    } else {
      rows.push_back(interpolatedLightVisibility(working_, l));
      exact.push_back(false);
      ++s.lightsMoved;
    }
  }
  working_.lightVisibility = std::move(rows);
  rowLights_ = lighting.lights;
  rowExact_ = std::move(exact);
  s.lightQueryMs = msSince(queryStart);
  startExact();

  MeshShadingOptions options = kept_->options;
  options.mode = mode;
  options.albedo = albedo;
  shadeFromVisibility(*kept_->mesh, lighting, options, working_);
  s.shadeMs = working_.shadeMs;
  if (stats) *stats = s;
  return std::move(working_.vertexRadiance);
}

void Relighter::startExact() {
  if (job_ || !kept_) return;
  Job job;
  job.kept = kept_;
  for (std::size_t i = 0; i < rowLights_.size(); ++i) {
    if (!rowExact_[i]) job.lights.push_back(rowLights_[i]);
  }
  if (job.lights.empty()) return;
  lightQueries_ += job.lights.size();
  job.rows = std::async(std::launch::async, [kept = job.kept, lights = job.lights] {
    tbb::task_arena arena = enterBackground();
    std::vector<std::vector<float>> out;
    arena.execute([&] {
      for (const sh::Light& l : lights)
        out.push_back(queryLightVisibility(kept->result, l, kept->options.occlusion));
    });
    return out;
  });
  job_ = std::move(job);
}

bool Relighter::poll() {
  if (!job_ || job_->rows.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return false;
  Job job = std::move(*job_);
  job_.reset();
  std::vector<std::vector<float>> rows = job.rows.get();  // rethrows a query's error
  bool changed = false;
  if (job.kept == kept_) {
    for (std::size_t j = 0; j < job.lights.size(); ++j) {
      for (std::size_t i = 0; i < rowLights_.size(); ++i) {
        if (!rowExact_[i] && castsSameShadows(rowLights_[i], job.lights[j])) {
          working_.lightVisibility[i] = std::move(rows[j]);
          rowExact_[i] = true;
          changed = true;
          break;
        }
      }
    }
  }
  if (changed) ++exactGeneration_;
  startExact();  // what moved while it ran
  return changed;
}

bool Relighter::exact() const {
  return std::all_of(rowExact_.begin(), rowExact_.end(), [](bool e) { return e; });
}

void Relighter::waitExact() {
  while (job_) {
    job_->rows.wait();
    poll();
  }
}

std::vector<glm::vec3> shadeUnshadowed(const Mesh& mesh, const std::vector<glm::vec3>& pose,
                                       const sh::LightingModel& lighting, float albedo) {
  MeshShadingResult r;
  r.dirs = makeHemisphereDirections(1);
  std::size_t diskCount = 0;
  const std::vector<std::uint32_t> weld =
      weldByPosition(mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0], &diskCount);
  r.disks = buildDisks(pose, mesh.triangles, weld, diskCount);
  r.lightVisibility.resize(lighting.lights.size());  // unread by ShadingMode::None
  MeshShadingOptions options;
  options.mode = ShadingMode::None;
  options.albedo = albedo;
  shadeFromVisibility(mesh, lighting, options, r);
  return std::move(r.vertexRadiance);
}

}  // namespace envlight::view
