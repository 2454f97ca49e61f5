// Scene-linear to display-referred through OCIO's CPU processor: what `envlight render`
// writes to PNG, and the reference the GPU path (gpu_display_transform.h) must equal.
#pragma once

#include "envlight/color/color_config.h"
#include "envlight/core/image.h"

namespace envlight::color {

// Applies exposure, the display/view (and look), then gamma; clamps to [0, 1] so the
// result is ready for 8-bit encoding. Settings are resolved first (Error(Usage) on unknown
// names).
ImageRGB applyDisplayTransform(const ColorConfig& config, const ViewSettings& settings, const ImageRGB& sceneLinear);

}  // namespace envlight::color
