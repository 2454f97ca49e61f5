// Comparison and presentation passes over float textures (the offscreen targets of
// SceneRenderer): a split screen of two renders, a false-colour error map of one against
// a reference, and drawing a texture on the window. Needs a current 4.5 context.
#pragma once

#include "envlight/core/image.h"
#include "envlight/gl/objects.h"

namespace envlight::viewer {

class Compositor {
 public:
  Compositor();

  // a left of `splitFraction` of the width, b right of it, a one-pixel white divider:
  // scene-linear, into texture() (width x height).
  void split(GLuint a, GLuint b, int width, int height, float splitFraction);
  // |L(test) - L(reference)| / L(reference) / scale through the false-colour ramp of
  // compare.frag.glsl (red = `scale` and above): display-referred, into texture().
  void errorMap(GLuint test, GLuint reference, int width, int height, float scale);

  GLuint texture() const { return target_; }
  // Reads texture() back (row 0 at the top).
  ImageRGB readback() const;

  // Draws `texture` (RGBA float) on the bound default framebuffer, full window:
  // exposure and sRGB encoding (the fallback display when OCIO is not in use), or, with
  // encode false, the values as they are (already display-referred).
  void present(GLuint texture, int windowWidth, int windowHeight, float exposureEv,
               bool encode) const;

 private:
  void ensureTarget(int width, int height);
  void run(GLuint a, GLuint b, int width, int height, int mode, float split, float scale);

  gl::Program compareProgram_, displayProgram_;
  gl::VertexArray emptyVao_;
  gl::Framebuffer framebuffer_;
  gl::Texture target_{GL_TEXTURE_2D};
  int width_ = 0, height_ = 0;
};

}  // namespace envlight::viewer
