// The viewer's "auto" occlusion quality ("model no more than a scene needs"): with a
// tolerance set, the LOD threshold and direction count are the cheapest that
// auto_quality.h's chooseOcclusionQuality finds within it for the mesh shown, chosen
// again when the mesh, tolerance, tree or combine mode change (not per animation frame:
// the choice is made on the pose shown when it is made). Window-free, so tests link it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/occlusion/auto_quality.h"
#include "envlight/occlusion/mesh.h"
#include "view_state.h"

namespace envlight::view {

struct AutoQualityKey {
  std::string meshPath;
  float tolerance = 0.0f;
  std::string tree, combine;
  bool operator==(const AutoQualityKey&) const = default;
};

// When settings.autoTolerance > 0: sets settings.lod and settings.directions to the
// choice and returns it (auto_quality.h's describe words it; it is timed, so two calls
// may choose differently when candidates cost about the same). Otherwise leaves them and
// returns nothing.
std::optional<OcclusionQualityChoice> applyAutoQuality(OcclusionSettings& settings,
                                                       const Mesh& mesh,
                                                       const std::vector<glm::vec3>& pose);

}  // namespace envlight::view
