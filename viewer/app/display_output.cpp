#include "display_output.h"

#include <algorithm>
#include <cmath>
#include <list>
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
  // Built transforms by display/view/look, most recent first: exposure and gamma are
  // dynamic properties of each (no rebuild), and going back to a view built before
  // takes the one kept.
  struct Built {
    color::ViewSettings names;  // as asked (unresolved), exposure and gamma unused
    color::ViewSettings resolved;
    color::GpuDisplayTransform gpu;
    std::optional<color::CpuDisplayTransform> cpu;  // made for the first PNG
  };
  std::list<Built> built;
  static constexpr std::size_t kKept = 6;
};
#else
struct DisplayOutput::Impl {};
#endif

DisplayOutput::DisplayOutput() : impl_(std::make_unique<Impl>()) {}
DisplayOutput::~DisplayOutput() = default;

#if ENVLIGHT_VIEW_HAS_COLOR

bool DisplayOutput::usesOcio() const {
  return true;
}
std::string DisplayOutput::configSource() const {
  return impl_->config.source();
}
std::vector<std::string> DisplayOutput::displays() const {
  return impl_->config.displays();
}
std::vector<std::string> DisplayOutput::views(const std::string& display) const {
  return impl_->config.views(display.empty() ? impl_->config.defaultDisplay() : display);
}
std::vector<std::string> DisplayOutput::looks() const {
  return impl_->config.looks();
}

void DisplayOutput::configure(const DisplaySettings& s) {
  const color::ViewSettings wanted{s.display, s.view, s.look, s.exposureEv, s.gamma};
  auto& built = impl_->built;
  const auto sameNames = [&](const Impl::Built& b) {
    return b.names.display == wanted.display && b.names.view == wanted.view &&
           b.names.look == wanted.look;
  };
  auto it = std::find_if(built.begin(), built.end(), sameNames);
  if (it == built.end()) {
    const color::ViewSettings resolved = impl_->config.resolve(wanted);  // throws on unknown names
    built.push_front(Impl::Built{
        wanted, resolved, color::GpuDisplayTransform(impl_->config, resolved), std::nullopt});
    ++rebuilds_;
    if (built.size() > Impl::kKept) built.pop_back();
  } else if (it != built.begin()) {
    built.splice(built.begin(), built, it);
  }
  Impl::Built& b = built.front();
  if (b.gpu.settings().exposureEv != wanted.exposureEv) b.gpu.setExposure(wanted.exposureEv);
  if (b.gpu.settings().gamma != wanted.gamma) b.gpu.setGamma(wanted.gamma);
  impl_->settings = wanted;
  resolved_ = {b.resolved.display, b.resolved.view, b.resolved.look, wanted.exposureEv,
               wanted.gamma};
}

void DisplayOutput::present(GLuint texture, int width, int height,
                            const viewer::Compositor&) const {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  impl_->built.front().gpu.draw(texture);
}

ImageRGB DisplayOutput::encode(const ImageRGB& sceneLinear) const {
  Impl::Built& b = impl_->built.front();
  if (!b.cpu) b.cpu.emplace(impl_->config, b.resolved);
  b.cpu->setExposure(impl_->settings.exposureEv);
  b.cpu->setGamma(impl_->settings.gamma);
  return b.cpu->apply(sceneLinear);
}

#else  // the sRGB fallback

bool DisplayOutput::usesOcio() const {
  return false;
}
std::string DisplayOutput::configSource() const {
  return "none (envlight::color not built: sRGB)";
}
std::vector<std::string> DisplayOutput::displays() const {
  return {"sRGB"};
}
std::vector<std::string> DisplayOutput::views(const std::string&) const {
  return {"sRGB transfer"};
}
std::vector<std::string> DisplayOutput::looks() const {
  return {};
}

void DisplayOutput::configure(const DisplaySettings& s) {
  resolved_ = s;
  resolved_.display = "sRGB";
  resolved_.view = "sRGB transfer";
  resolved_.look.clear();
}

void DisplayOutput::present(GLuint texture, int width, int height,
                            const viewer::Compositor& compositor) const {
  compositor.present(texture, width, height, resolved_.exposureEv, true);
}

ImageRGB DisplayOutput::encode(const ImageRGB& sceneLinear) const {
  return viewer::encodeSrgb(sceneLinear, resolved_.exposureEv);
}

#endif

}  // namespace envlight::view
