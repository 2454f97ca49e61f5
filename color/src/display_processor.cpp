// Builds the display processor from OCIO transforms only (no hand-written colour math).
#include "display_processor.h"

#include "envlight/core/error.h"

namespace envlight::color {

double exposureContrastGamma(float gamma) {
  return 1.0 / double(gamma);
}

OCIO::ConstProcessorRcPtr makeDisplayProcessor(const ColorConfig& config, const ViewSettings& s,
                                               bool dynamic) {
  try {
    const OCIO::ConstConfigRcPtr& ocio = config.impl().config;
    auto displayView = OCIO::DisplayViewTransform::Create();
    displayView->setSrc(OCIO::ROLE_SCENE_LINEAR);
    displayView->setDisplay(s.display.c_str());
    displayView->setView(s.view.c_str());

    auto pipeline = OCIO::LegacyViewingPipeline::Create();
    pipeline->setDisplayViewTransform(displayView);
    if (!s.look.empty()) {
      pipeline->setLooksOverrideEnabled(true);
      pipeline->setLooksOverride(s.look.c_str());
    }
    if (dynamic) {
      // OCIO 2.1's dynamic properties: one exposure and one gamma per processor, each
      // read at apply (CPU) or as a uniform (GPU).
      auto exposure = OCIO::ExposureContrastTransform::Create();
      exposure->setStyle(OCIO::EXPOSURE_CONTRAST_LINEAR);
      exposure->setExposure(s.exposureEv);
      exposure->makeExposureDynamic();
      pipeline->setLinearCC(exposure);
      auto gamma = OCIO::ExposureContrastTransform::Create();
      gamma->setStyle(OCIO::EXPOSURE_CONTRAST_LINEAR);
      gamma->setPivot(1.0);
      gamma->setGamma(exposureContrastGamma(s.gamma));
      gamma->makeGammaDynamic();
      pipeline->setDisplayCC(gamma);
      return pipeline->getProcessor(ocio);
    }
    if (s.exposureEv != 0.0f) {
      auto exposure = OCIO::ExposureContrastTransform::Create();
      exposure->setStyle(OCIO::EXPOSURE_CONTRAST_LINEAR);
      exposure->setExposure(s.exposureEv);  // x 2^EV in scene-linear
      pipeline->setLinearCC(exposure);
    }
    if (s.gamma != 1.0f) {
      // Display gamma as viewers (tev, ociodisplay) apply it: out = in^(1/gamma).
      auto gamma = OCIO::ExponentTransform::Create();
      const double g = 1.0 / double(s.gamma);
      const double value[4] = {g, g, g, 1.0};
      gamma->setValue(value);
      pipeline->setDisplayCC(gamma);
    }
    return pipeline->getProcessor(ocio);
  } catch (const OCIO::Exception& e) {
    throw Error(
        ErrorKind::Input, config.source(),
        "cannot build the display transform '" + s.display + "' / '" + s.view + "': " + e.what());
  }
}

}  // namespace envlight::color
