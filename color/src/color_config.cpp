// Loading and querying the OCIO config (envlight's own, a file, or $OCIO).
#include "envlight/color/color_config.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "color_config_impl.h"
#include "envlight/core/error.h"
#include "envlight_color_embedded.h"

namespace envlight::color {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out.empty() ? "none" : out;
}

}  // namespace

std::string_view builtinConfigText() {
  return embedded::envlight_ocio;
}

ColorConfig ColorConfig::builtin() {
  auto impl = std::make_shared<Impl>();
  std::istringstream stream{std::string(builtinConfigText())};
  try {
    OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromStream(stream);
    config->validate();
    impl->config = config;
  } catch (const OCIO::Exception& e) {
    // The embedded config is part of the build: failing here is a build defect.
    throw Error(ErrorKind::Runtime, "envlight's OCIO config", e.what());
  }
  impl->source = "envlight builtin";
  return ColorConfig(std::move(impl));
}

ColorConfig ColorConfig::fromFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throwInputError(path, "no such OCIO config file");
  auto impl = std::make_shared<Impl>();
  try {
    OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(path.c_str());
    config->validate();
    impl->config = config;
  } catch (const OCIO::Exception& e) {
    throwInputError(path, std::string("not a valid OCIO config: ") + e.what());
  }
  impl->source = path;
  return ColorConfig(std::move(impl));
}

ColorConfig ColorConfig::fromEnvironment() {
  const char* ocio = std::getenv("OCIO");
  if (ocio != nullptr && *ocio != '\0') return fromFile(ocio);
  return builtin();
}

const std::string& ColorConfig::source() const {
  return impl_->source;
}

std::vector<std::string> ColorConfig::displays() const {
  std::vector<std::string> out;
  for (int i = 0; i < impl_->config->getNumDisplays(); ++i)
    out.emplace_back(impl_->config->getDisplay(i));
  return out;
}

std::vector<std::string> ColorConfig::views(const std::string& display) const {
  std::vector<std::string> out;
  for (int i = 0; i < impl_->config->getNumViews(display.c_str()); ++i) {
    out.emplace_back(impl_->config->getView(display.c_str(), i));
  }
  return out;
}

std::vector<std::string> ColorConfig::looks() const {
  std::vector<std::string> out;
  for (int i = 0; i < impl_->config->getNumLooks(); ++i)
    out.emplace_back(impl_->config->getLookNameByIndex(i));
  return out;
}

std::string ColorConfig::defaultDisplay() const {
  return impl_->config->getDefaultDisplay();
}

std::string ColorConfig::defaultView(const std::string& display) const {
  return impl_->config->getDefaultView(display.c_str());
}

ViewSettings ColorConfig::resolve(ViewSettings s) const {
  const std::vector<std::string> allDisplays = displays();
  if (s.display.empty()) s.display = defaultDisplay();
  if (std::find(allDisplays.begin(), allDisplays.end(), s.display) == allDisplays.end()) {
    throwUsageError("--display", "unknown OCIO display '" + s.display + "' in " + source() +
                                     " (valid: " + joined(allDisplays) + ")");
  }
  const std::vector<std::string> displayViews = views(s.display);
  if (s.view.empty()) s.view = defaultView(s.display);
  if (std::find(displayViews.begin(), displayViews.end(), s.view) == displayViews.end()) {
    throwUsageError("--view", "unknown OCIO view '" + s.view + "' for display '" + s.display +
                                  "' in " + source() + " (valid: " + joined(displayViews) + ")");
  }
  const std::vector<std::string> allLooks = looks();
  if (!s.look.empty() && std::find(allLooks.begin(), allLooks.end(), s.look) == allLooks.end()) {
    throwUsageError("--look", "unknown OCIO look '" + s.look + "' in " + source() +
                                  " (valid: " + joined(allLooks) + ")");
  }
  if (!std::isfinite(s.exposureEv) || std::abs(s.exposureEv) > 64.0f) {
    throwUsageError("--exposure", "must be a finite EV in [-64, 64]");
  }
  if (!(s.gamma >= 0.01f && s.gamma <= 100.0f))
    throwUsageError("--gamma", "must be in [0.01, 100]");
  return s;
}

std::string ColorConfig::serialize() const {
  std::ostringstream out;
  impl_->config->serialize(out);
  return out.str();
}

}  // namespace envlight::color
