// The OpenColorIO config in use: envlight's own (color/config/envlight.ocio, built from
// OCIO's builtin transforms, since OCIO 2.1 ships no built-in configs) or the file that
// $OCIO names. Scene-linear working space: linear Rec.709 (sRGB primaries).
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace envlight::color {

// What a display-referred image is made with: an OCIO display and view, an optional look,
// and the viewing adjustments (exposure in EV before the view, gamma after it).
struct ViewSettings {
  std::string display{};  // empty: the config's default display
  std::string view{};     // empty: the display's default view
  std::string look{};     // empty: none
  float exposureEv = 0.0f;
  float gamma = 1.0f;
};

class ColorConfig {
 public:
  // envlight's own config (embedded at build time).
  static ColorConfig builtin();
  // An OCIO config file; Error(Input) naming the file when it does not load or validate.
  static ColorConfig fromFile(const std::string& path);
  // $OCIO when set and non-empty, otherwise builtin().
  static ColorConfig fromEnvironment();

  // "envlight builtin" or the file's path.
  const std::string& source() const;
  std::vector<std::string> displays() const;
  std::vector<std::string> views(const std::string& display) const;
  std::vector<std::string> looks() const;
  std::string defaultDisplay() const;
  std::string defaultView(const std::string& display) const;

  // Fills empty display/view with the defaults and checks every name exists; an unknown
  // one is Error(Usage) listing the valid names.
  ViewSettings resolve(ViewSettings settings) const;

  // The config as OCIO YAML (what `envlight info --ocio-config` would write).
  std::string serialize() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  explicit ColorConfig(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

// The config's text, as embedded (color/config/envlight.ocio).
std::string_view builtinConfigText();

}  // namespace envlight::color
