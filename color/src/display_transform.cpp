// The CPU display path: OCIO's CPU processor over packed float RGB.
#include "envlight/color/display_transform.h"

#include <algorithm>

#include <glm/common.hpp>

#include "display_processor.h"

namespace envlight::color {

ImageRGB applyDisplayTransform(const ColorConfig& config, const ViewSettings& settings,
                               const ImageRGB& sceneLinear) {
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

struct CpuDisplayTransform::State {
  ViewSettings settings;
  OCIO::ConstCPUProcessorRcPtr cpu;
  OCIO::DynamicPropertyDoubleRcPtr exposure, gamma;
};

CpuDisplayTransform::CpuDisplayTransform(const ColorConfig& config, const ViewSettings& settings)
    : state_(std::make_unique<State>()) {
  state_->settings = config.resolve(settings);
  state_->cpu = makeDisplayProcessor(config, state_->settings, true)
                    ->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_DEFAULT);
  OCIO::DynamicPropertyRcPtr exposure =
      state_->cpu->getDynamicProperty(OCIO::DYNAMIC_PROPERTY_EXPOSURE);
  OCIO::DynamicPropertyRcPtr gamma = state_->cpu->getDynamicProperty(OCIO::DYNAMIC_PROPERTY_GAMMA);
  state_->exposure = OCIO::DynamicPropertyValue::AsDouble(exposure);
  state_->gamma = OCIO::DynamicPropertyValue::AsDouble(gamma);
  setExposure(state_->settings.exposureEv);  // as the GPU path must (gpu_display_transform.cpp)
  setGamma(state_->settings.gamma);
}

CpuDisplayTransform::~CpuDisplayTransform() = default;
CpuDisplayTransform::CpuDisplayTransform(CpuDisplayTransform&&) noexcept = default;
CpuDisplayTransform& CpuDisplayTransform::operator=(CpuDisplayTransform&&) noexcept = default;

const ViewSettings& CpuDisplayTransform::settings() const {
  return state_->settings;
}

void CpuDisplayTransform::setExposure(float exposureEv) {
  state_->exposure->setValue(double(exposureEv));
  state_->settings.exposureEv = exposureEv;
}

void CpuDisplayTransform::setGamma(float gamma) {
  state_->gamma->setValue(exposureContrastGamma(gamma));
  state_->settings.gamma = gamma;
}

ImageRGB CpuDisplayTransform::apply(const ImageRGB& sceneLinear) const {
  ImageRGB out = sceneLinear;
  if (!out.empty()) {
    OCIO::PackedImageDesc desc(&out.pixels[0].x, out.width, out.height, 3);
    state_->cpu->apply(desc);
  }
  for (glm::vec3& p : out.pixels) p = glm::clamp(p, glm::vec3(0.0f), glm::vec3(1.0f));
  return out;
}

}  // namespace envlight::color
