// The same display transform on the GPU: OCIO's generated GLSL 4.0 (GpuShaderDesc) in a
// full-screen pass, with its LUT textures and uniforms uploaded by this small builder
// (Debian's OCIO ships no GL helper library). Needs a current 4.5 context.
#pragma once

#include <epoxy/gl.h>

#include <memory>

#include "envlight/color/color_config.h"
#include "envlight/core/image.h"

namespace envlight::color {

class GpuDisplayTransform {
 public:
  GpuDisplayTransform(const ColorConfig& config, const ViewSettings& settings);
  ~GpuDisplayTransform();
  GpuDisplayTransform(GpuDisplayTransform&&) noexcept;
  GpuDisplayTransform& operator=(GpuDisplayTransform&&) noexcept;

  // The settings it was built for (resolved), with the current exposure and gamma.
  const ViewSettings& settings() const;
  // Exposure and gamma are OCIO dynamic properties (uniforms of the shader): a change
  // needs no new shader.
  void setExposure(float exposureEv);
  void setGamma(float gamma);

  // Draws a full-screen triangle into the bound framebuffer and viewport, reading the
  // scene-linear texture (RGBA float, sampled at texel centres, no flip).
  void draw(GLuint sceneLinearTexture) const;

  // Uploads `sceneLinear`, draws into an offscreen RGBA32F target and reads it back (row 0
  // at the top): for tests and headless display output.
  ImageRGB apply(const ImageRGB& sceneLinear) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace envlight::color
