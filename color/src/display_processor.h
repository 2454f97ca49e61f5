// The one OCIO processor both display paths run (CPU and GPU), so they cannot drift.
#pragma once

#include "color_config_impl.h"

namespace envlight::color {

// OCIO's viewing pipeline (LegacyViewingPipeline): exposure in the scene-linear space
// (linear CC), the display/view with the optional look, gamma on the display values
// (display CC). `settings` must be resolved.
OCIO::ConstProcessorRcPtr makeDisplayProcessor(const ColorConfig& config, const ViewSettings& settings);

}  // namespace envlight::color
