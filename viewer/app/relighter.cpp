#include "relighter.h"

#include <chrono>

#include "envlight/occlusion/disks.h"

namespace envlight::view {

namespace {
double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

void Relighter::take(std::shared_ptr<const KeptVisibility> kept) {
  if (kept == kept_) return;
  kept_ = std::move(kept);
  working_ = kept_->result;
  rowLights_ = kept_->lights;
}

std::vector<glm::vec3> Relighter::shade(const sh::LightingModel& lighting, ShadingMode mode, float albedo,
                                        RelightStats* stats) {
  RelightStats s;
  const auto queryStart = std::chrono::steady_clock::now();
  // Rows for the lights asked for: a kept row when its light casts the same shadows,
  // otherwise a new query for that light alone.
  std::vector<std::vector<float>> rows;
  rows.reserve(lighting.lights.size());
  for (const sh::Light& l : lighting.lights) {
    std::size_t found = rowLights_.size();
    for (std::size_t i = 0; i < rowLights_.size() && found == rowLights_.size(); ++i) {
      if (castsSameShadows(rowLights_[i], l) && !working_.lightVisibility[i].empty()) found = i;
    }
    if (found < rowLights_.size()) {
      rows.push_back(std::move(working_.lightVisibility[found]));
      working_.lightVisibility[found].clear();  // taken: a second identical light queries anew
    } else {
      rows.push_back(queryLightVisibility(working_, l, kept_->options.occlusion));
      ++s.lightQueries;
    }
  }
  working_.lightVisibility = std::move(rows);
  rowLights_ = lighting.lights;
  s.lightQueryMs = msSince(queryStart);
  lightQueries_ += s.lightQueries;

  MeshShadingOptions options = kept_->options;
  options.mode = mode;
  options.albedo = albedo;
  shadeFromVisibility(*kept_->mesh, lighting, options, working_);
  s.shadeMs = working_.shadeMs;
  if (stats) *stats = s;
  return std::move(working_.vertexRadiance);
}

std::vector<glm::vec3> shadeUnshadowed(const Mesh& mesh, const std::vector<glm::vec3>& pose,
                                       const sh::LightingModel& lighting, float albedo) {
  MeshShadingResult r;
  r.dirs = makeHemisphereDirections(1);
  std::size_t diskCount = 0;
  const std::vector<std::uint32_t> weld = weldByPosition(mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0], &diskCount);
  r.disks = buildDisks(pose, mesh.triangles, weld, diskCount);
  r.lightVisibility.resize(lighting.lights.size());  // unread by ShadingMode::None
  MeshShadingOptions options;
  options.mode = ShadingMode::None;
  options.albedo = albedo;
  shadeFromVisibility(mesh, lighting, options, r);
  return std::move(r.vertexRadiance);
}

}  // namespace envlight::view
