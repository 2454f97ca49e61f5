// The display transform of the window and of screenshots: OCIO's display/view/look with
// exposure and gamma (envlight::color: the GPU transform on screen, the CPU processor for
// PNGs) when that module is built; until then, exposure and the sRGB transfer function
// (envlight::viewer's fallback), with display/view/look ignored.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <epoxy/gl.h>

#include "envlight/core/image.h"
#include "envlight/viewer/compositor.h"
#include "view_state.h"

namespace envlight::view {

class DisplayOutput {
 public:
  DisplayOutput();  // loads the OCIO config ($OCIO or envlight's builtin)
  ~DisplayOutput();

  bool usesOcio() const;
  std::string configSource() const;
  std::vector<std::string> displays() const;
  std::vector<std::string> views(const std::string& display) const;
  std::vector<std::string> looks() const;

  // Builds the transform when the display, view or look is one not built lately (a few
  // are kept); exposure and gamma are set on the built one (OCIO dynamic properties, no
  // rebuild). Unknown names are Error(Usage) listing the valid ones; the previous
  // transform stays in use.
  void configure(const DisplaySettings& settings);
  // Transforms built since the window opened (print-stats' display_builds).
  std::size_t builds() const { return rebuilds_; }
  // What configure resolved (defaults filled in).
  const DisplaySettings& resolved() const { return resolved_; }

  // Draws scene-linear `texture` on the bound default framebuffer, full window.
  void present(GLuint texture, int width, int height, const viewer::Compositor& compositor) const;
  // The same transform on the CPU, for PNGs: display-referred, [0, 1].
  ImageRGB encode(const ImageRGB& sceneLinear) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  DisplaySettings resolved_;
  std::size_t rebuilds_ = 0;
};

}  // namespace envlight::view
