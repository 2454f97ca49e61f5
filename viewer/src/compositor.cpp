#include "envlight/viewer/compositor.h"

#include <cmath>
#include <vector>

#include <glm/vec4.hpp>

#include "envlight/core/error.h"
#include "envlight/gl/program.h"
#include "envlight_viewer_embedded.h"

namespace envlight::viewer {

Compositor::Compositor() {
  compareProgram_ =
      gl::linkProgram({{GL_VERTEX_SHADER, shaders::background_vert, "background.vert.glsl"},
                       {GL_FRAGMENT_SHADER, shaders::compare_frag, "compare.frag.glsl"}});
  displayProgram_ =
      gl::linkProgram({{GL_VERTEX_SHADER, shaders::background_vert, "background.vert.glsl"},
                       {GL_FRAGMENT_SHADER, shaders::display_frag, "display.frag.glsl"}});
}

void Compositor::ensureTarget(int width, int height) {
  if (width == width_ && height == height_) return;
  target_ = gl::Texture(GL_TEXTURE_2D);
  framebuffer_ = gl::Framebuffer();
  glTextureStorage2D(target_, 1, GL_RGBA32F, width, height);
  glTextureParameteri(target_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(target_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, target_, 0);
  if (glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throwRuntimeError("OpenGL", "comparison framebuffer " + std::to_string(width) + "x" +
                                    std::to_string(height) + " is incomplete");
  }
  width_ = width;
  height_ = height;
}

void Compositor::run(GLuint a, GLuint b, int width, int height, int mode, float split,
                     float scale) {
  ensureTarget(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(compareProgram_);
  glBindTextureUnit(0, a);
  glBindTextureUnit(1, b);
  glUniform1i(glGetUniformLocation(compareProgram_, "a"), 0);
  glUniform1i(glGetUniformLocation(compareProgram_, "b"), 1);
  glUniform1i(glGetUniformLocation(compareProgram_, "mode"), mode);
  glUniform1f(glGetUniformLocation(compareProgram_, "split"), split);
  glUniform1f(glGetUniformLocation(compareProgram_, "scale"), scale);
  glUniform2f(glGetUniformLocation(compareProgram_, "size"), float(width), float(height));
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Compositor::split(GLuint a, GLuint b, int width, int height, float splitFraction) {
  run(a, b, width, height, 0, splitFraction, 1.0f);
}

void Compositor::errorMap(GLuint test, GLuint reference, int width, int height, float scale) {
  run(test, reference, width, height, 1, 0.5f, scale);
}

ImageRGB Compositor::readback() const {
  std::vector<glm::vec4> rgba(std::size_t(width_) * height_);
  glGetTextureImage(target_, 0, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * sizeof(glm::vec4)),
                    rgba.data());
  ImageRGB image(width_, height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x)
      image.at(x, y) = glm::vec3(rgba[std::size_t(height_ - 1 - y) * width_ + x]);
  }
  return image;
}

void Compositor::present(GLuint texture, int windowWidth, int windowHeight, float exposureEv,
                         bool encode) const {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, windowWidth, windowHeight);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(displayProgram_);
  glBindTextureUnit(0, texture);
  glUniform1i(glGetUniformLocation(displayProgram_, "sceneLinear"), 0);
  glUniform1f(glGetUniformLocation(displayProgram_, "exposureScale"), std::exp2(exposureEv));
  glUniform1i(glGetUniformLocation(displayProgram_, "encode"), encode ? 1 : 0);
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace envlight::viewer
