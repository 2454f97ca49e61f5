// The CPU display path: OCIO's CPU processor over packed float RGB.
#include "envlight/color/display_transform.h"

#include <algorithm>

#include <glm/common.hpp>

#include "display_processor.h"

namespace envlight::color {

ImageRGB applyDisplayTransform(const ColorConfig& config, const ViewSettings& settings, const ImageRGB& sceneLinear) {
  const ViewSettings resolved = config.resolve(settings);
  const OCIO::ConstCPUProcessorRcPtr cpu =
      makeDisplayProcessor(config, resolved)->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_DEFAULT);
  ImageRGB out = sceneLinear;
  if (!out.empty()) {
    OCIO::PackedImageDesc desc(&out.pixels[0].x, out.width, out.height, 3);
    cpu->apply(desc);
  }
  for (glm::vec3& p : out.pixels) p = glm::clamp(p, glm::vec3(0.0f), glm::vec3(1.0f));
  return out;
}

}  // namespace envlight::color
