// Scene-linear to display-referred through OCIO's CPU processor: what `envlight render`
// writes to PNG, and the reference the GPU path (gpu_display_transform.h) must equal.
#pragma once

#include <memory>

#include "envlight/color/color_config.h"
#include "envlight/core/image.h"

namespace envlight::color {

// Applies exposure, the display/view (and look), then gamma; clamps to [0, 1] so the
// result is ready for 8-bit encoding. Settings are resolved first (Error(Usage) on unknown
// names).
ImageRGB applyDisplayTransform(const ColorConfig& config, const ViewSettings& settings,
                               const ImageRGB& sceneLinear);

// The same transform kept built for a display/view/look: exposure and gamma change through
// OCIO's dynamic properties, without building the processor again (display_processor.h).
class CpuDisplayTransform {
 public:
  CpuDisplayTransform(const ColorConfig& config,
                      const ViewSettings& settings);  // Error(Usage): unknown names
  ~CpuDisplayTransform();
  CpuDisplayTransform(CpuDisplayTransform&&) noexcept;
  CpuDisplayTransform& operator=(CpuDisplayTransform&&) noexcept;

  const ViewSettings& settings() const;  // resolved, with the current exposure and gamma
  void setExposure(float exposureEv);
  void setGamma(float gamma);
  // As applyDisplayTransform: display-referred, clamped to [0, 1].
  ImageRGB apply(const ImageRGB& sceneLinear) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace envlight::color
