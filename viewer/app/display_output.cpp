#include "display_output.h"

#include <cmath>
#include <optional>

#include "envlight/viewer/display.h"

#if ENVLIGHT_VIEW_HAS_COLOR
#include "envlight/color/color_config.h"
#include "envlight/color/display_transform.h"
#include "envlight/color/gpu_display_transform.h"
#endif

namespace envlight::view {

#if ENVLIGHT_VIEW_HAS_COLOR
struct DisplayOutput::Impl {
  color::ColorConfig config = color::ColorConfig::fromEnvironment();
  color::ViewSettings settings;
  std::optional<color::GpuDisplayTransform> gpu;
};
#else
struct DisplayOutput::Impl {};
#endif

DisplayOutput::DisplayOutput() : impl_(std::make_unique<Impl>()) {}
DisplayOutput::~DisplayOutput() = default;

#if ENVLIGHT_VIEW_HAS_COLOR

bool DisplayOutput::usesOcio() const { return true; }
std::string DisplayOutput::configSource() const { return impl_->config.source(); }
std::vector<std::string> DisplayOutput::displays() const { return impl_->config.displays(); }
std::vector<std::string> DisplayOutput::views(const std::string& display) const {
  return impl_->config.views(display.empty() ? impl_->config.defaultDisplay() : display);
}
std::vector<std::string> DisplayOutput::looks() const { return impl_->config.looks(); }

void DisplayOutput::configure(const DisplaySettings& s) {
  color::ViewSettings wanted{s.display, s.view, s.look, s.exposureEv, s.gamma};
  if (impl_->gpu && wanted.display == impl_->settings.display && wanted.view == impl_->settings.view &&
      wanted.look == impl_->settings.look && wanted.exposureEv == impl_->settings.exposureEv &&
      wanted.gamma == impl_->settings.gamma) {
    return;
  }
  const color::ViewSettings resolved = impl_->config.resolve(wanted);  // throws on unknown names
  impl_->gpu.emplace(impl_->config, resolved);
  impl_->settings = wanted;
  resolved_ = {resolved.display, resolved.view, resolved.look, resolved.exposureEv, resolved.gamma};
}

void DisplayOutput::present(GLuint texture, int width, int height, const viewer::Compositor&) const {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  impl_->gpu->draw(texture);
}

ImageRGB DisplayOutput::encode(const ImageRGB& sceneLinear) const {
  return color::applyDisplayTransform(impl_->config, impl_->settings, sceneLinear);
}

#else  // the sRGB fallback

bool DisplayOutput::usesOcio() const { return false; }
std::string DisplayOutput::configSource() const { return "none (envlight::color not built: sRGB)"; }
std::vector<std::string> DisplayOutput::displays() const { return {"sRGB"}; }
std::vector<std::string> DisplayOutput::views(const std::string&) const { return {"sRGB transfer"}; }
std::vector<std::string> DisplayOutput::looks() const { return {}; }

void DisplayOutput::configure(const DisplaySettings& s) {
  resolved_ = s;
  resolved_.display = "sRGB";
  resolved_.view = "sRGB transfer";
  resolved_.look.clear();
}

void DisplayOutput::present(GLuint texture, int width, int height, const viewer::Compositor& compositor) const {
  compositor.present(texture, width, height, resolved_.exposureEv, true);
}

ImageRGB DisplayOutput::encode(const ImageRGB& sceneLinear) const {
  return viewer::encodeSrgb(sceneLinear, resolved_.exposureEv);
}

#endif

}  // namespace envlight::view
