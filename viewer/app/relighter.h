// The shading half of the viewer's relighting, on the UI thread: the shading sum from a
// kept visibility (mesh_shading.h's shadeFromVisibility) under the current lighting. A
// light keeps its visibility while it casts the same shadows (mesh_shading.h's
// castsSameShadows: colour and intensity only re-shade). A moved light (direction,
// position, size; the map's own lights when the map turns) is shaded at once from its
// visibility interpolated from the n cells (interpolatedLightVisibility), while its exact
// cone query runs in the background; poll() takes it in when it is done.
#pragma once

#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "visibility_worker.h"

namespace envlight::view {

struct RelightStats {
  double shadeMs = 0.0, lightQueryMs = 0.0;  // lightQueryMs: the interpolations
  std::size_t lightsMoved =
      0;  // lights of this call shaded from an interpolation, exact query pending
};

class Relighter {
 public:
  ~Relighter();
  // Shades from `kept` from now on (a no-op when it is the one held).
  void take(std::shared_ptr<const KeptVisibility> kept);
  const KeptVisibility* kept() const { return kept_.get(); }

  // Per-vertex radiance of the kept visibility under `lighting` (needs kept()).
  std::vector<glm::vec3> shade(const sh::LightingModel& lighting, ShadingMode mode, float albedo,
                               RelightStats* stats = nullptr);

  // Takes finished exact queries in; true when a row became exact (shade again). Starts
  // the queries still owed.
  bool poll();
  bool exact() const;  // every row of the last shade is an exact query
  void waitExact();    // until exact()
  std::uint64_t exactGeneration() const { return exactGeneration_; }  // bumped by poll's takes
  std::uint64_t lightQueries() const { return lightQueries_; }        // exact queries started

 private:
  struct Job {
    std::shared_ptr<const KeptVisibility> kept;
    std::vector<sh::Light> lights;
    std::future<std::vector<std::vector<float>>> rows;
  };
  void startExact();

  std::shared_ptr<const KeptVisibility> kept_;
  MeshShadingResult working_;         // the kept result, its light rows those of the last shade
  std::vector<sh::Light> rowLights_;  // the light of each row of working_.lightVisibility
  std::vector<bool> rowExact_;
  std::optional<Job> job_;
  std::uint64_t lightQueries_ = 0, exactGeneration_ = 0;
};

// Unshadowed radiance of `pose` (ShadingMode::None on the mesh's disks), with no
// occlusion traversal: what the window shows before a mesh's first visibility arrives.
std::vector<glm::vec3> shadeUnshadowed(const Mesh& mesh, const std::vector<glm::vec3>& pose,
                                       const sh::LightingModel& lighting, float albedo);

}  // namespace envlight::view
