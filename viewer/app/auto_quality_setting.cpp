#include "auto_quality_setting.h"

#include "envlight/occlusion/occlusion.h"

namespace envlight::view {

std::optional<OcclusionQualityChoice> applyAutoQuality(OcclusionSettings& settings,
                                                       const Mesh& mesh,
                                                       const std::vector<glm::vec3>& pose) {
  if (!(settings.autoTolerance > 0.0f)) return std::nullopt;
  OcclusionQualityOptions options;
  options.tree = settings.tree;
  options.combine = parseCombineMode(settings.combine);
  const OcclusionQualityChoice choice =
      chooseOcclusionQuality(mesh, pose, settings.autoTolerance, options);
  settings.lod = choice.lod;
  settings.directions = choice.directions;
  return choice;
}

}  // namespace envlight::view
