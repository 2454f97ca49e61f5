// The one OCIO processor both display paths run (CPU and GPU), so they cannot drift.
#pragma once

#include "color_config_impl.h"

namespace envlight::color {

// OCIO's viewing pipeline (LegacyViewingPipeline): exposure in the scene-linear space
// (linear CC), the display/view with the optional look, gamma on the display values
// (display CC). `settings` must be resolved. `dynamic`: exposure and gamma are OCIO
// dynamic properties (an ExposureContrastTransform each, made dynamic), so the CPU and GPU
// processors made from it change them without a rebuild (setDynamicExposure/Gamma);
// otherwise they are fixed (and left out when neutral).
OCIO::ConstProcessorRcPtr makeDisplayProcessor(const ColorConfig& config,
                                               const ViewSettings& settings, bool dynamic = false);

// The display gamma as the gamma of an ExposureContrastTransform pivoted at white:
// out = in^(1/gamma), as the fixed ExponentTransform applies it.
double exposureContrastGamma(float gamma);

}  // namespace envlight::color
