// The shading half of the viewer's relighting, on the UI thread: the shading sum from a
// kept visibility (mesh_shading.h's shadeFromVisibility) under the current lighting. A
// light keeps its visibility while it casts the same shadows (mesh_shading.h's
// castsSameShadows: colour and intensity only re-shade); a moved light (direction, position, size) is queried again, alone.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "visibility_worker.h"

namespace envlight::view {

struct RelightStats {
  double shadeMs = 0.0, lightQueryMs = 0.0;
  std::size_t lightQueries = 0;  // lights queried by this call
};

class Relighter {
 public:
  // Shades from `kept` from now on (a no-op when it is the one held).
  void take(std::shared_ptr<const KeptVisibility> kept);
  const KeptVisibility* kept() const { return kept_.get(); }

  // Per-vertex radiance of the kept visibility under `lighting` (needs kept()).
  std::vector<glm::vec3> shade(const sh::LightingModel& lighting, ShadingMode mode, float albedo,
                               RelightStats* stats = nullptr);
  std::uint64_t lightQueries() const { return lightQueries_; }

 private:
  std::shared_ptr<const KeptVisibility> kept_;
  MeshShadingResult working_;  // the kept result, its light rows those of the last shade
  std::vector<sh::Light> rowLights_;  // the light of each row of working_.lightVisibility
  std::uint64_t lightQueries_ = 0;
};

// Unshadowed radiance of `pose` (ShadingMode::None on the mesh's disks), with no
// occlusion traversal: what the window shows before a mesh's first visibility arrives.
std::vector<glm::vec3> shadeUnshadowed(const Mesh& mesh, const std::vector<glm::vec3>& pose,
                                       const sh::LightingModel& lighting, float albedo);

}  // namespace envlight::view
