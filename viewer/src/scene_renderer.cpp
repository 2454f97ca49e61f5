#include "envlight/viewer/scene_renderer.h"

#include <cmath>
#include <cstddef>

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "envlight/core/error.h"
#include "envlight/gl/program.h"
#include "envlight_viewer_embedded.h"

namespace envlight::viewer {

SceneRenderer::SceneRenderer() {
  meshProgram_ = gl::linkProgram({{GL_VERTEX_SHADER, shaders::mesh_vert, "mesh.vert.glsl"},
                                  {GL_FRAGMENT_SHADER, shaders::mesh_frag, "mesh.frag.glsl"}});
  backgroundProgram_ =
      gl::linkProgram({{GL_VERTEX_SHADER, shaders::background_vert, "background.vert.glsl"},
                       {GL_FRAGMENT_SHADER, shaders::background_frag, "background.frag.glsl"}});
  displayProgram_ =
      gl::linkProgram({{GL_VERTEX_SHADER, shaders::background_vert, "background.vert.glsl"},
                       {GL_FRAGMENT_SHADER, shaders::display_frag, "display.frag.glsl"}});
  markerProgram_ =
      gl::linkProgram({{GL_VERTEX_SHADER, shaders::marker_vert, "marker.vert.glsl"},
                       {GL_FRAGMENT_SHADER, shaders::marker_frag, "marker.frag.glsl"}});
  glVertexArrayVertexBuffer(meshVao_, 0, positions_, 0, sizeof(glm::vec3));
  glVertexArrayVertexBuffer(meshVao_, 1, radiance_, 0, sizeof(glm::vec3));
  for (GLuint a = 0; a < 2; ++a) {
    glEnableVertexArrayAttrib(meshVao_, a);
    glVertexArrayAttribFormat(meshVao_, a, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(meshVao_, a, a);
  }
  glVertexArrayElementBuffer(meshVao_, indices_);
  // Markers: position (vec3), colour (vec3), size (float), interleaved.
  glVertexArrayVertexBuffer(markerVao_, 0, markers_, 0, sizeof(Marker));
  const GLuint offsets[3] = {offsetof(Marker, position), offsetof(Marker, colour),
                             offsetof(Marker, sizePixels)};
  const GLint sizes[3] = {3, 3, 1};
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexArrayAttrib(markerVao_, a);
    glVertexArrayAttribFormat(markerVao_, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
    glVertexArrayAttribBinding(markerVao_, a, 0);
  }
}

void SceneRenderer::setPositions(std::span<const glm::vec3> positions) {
  if (positions.size() != vertexCount_) {
    throwRuntimeError("SceneRenderer", "pose has " + std::to_string(positions.size()) +
                                           " positions, the mesh " + std::to_string(vertexCount_));
  }
  glNamedBufferSubData(positions_, 0, GLsizeiptr(positions.size_bytes()), positions.data());
  glVertexArrayVertexBuffer(meshVao_, 0, positions_, 0, sizeof(glm::vec3));
  externalPositions_ = false;
}

void SceneRenderer::useVertexBuffers(GLuint positions, GLuint radiance, std::size_t vertexCount) {
  if (vertexCount != vertexCount_) {
    throwRuntimeError("SceneRenderer", "buffers hold " + std::to_string(vertexCount) +
                                           " vertices, the mesh " + std::to_string(vertexCount_));
  }
  // The attributes read three floats each; a vec4 stride skips the fourth.
  glVertexArrayVertexBuffer(meshVao_, 0, positions, 0, 4 * sizeof(float));
  glVertexArrayVertexBuffer(meshVao_, 1, radiance, 0, 4 * sizeof(float));
  externalPositions_ = true;
}

void SceneRenderer::setMarkers(std::span<const Marker> markers) {
  markerCount_ = GLsizei(markers.size());
  if (!markers.empty()) {
    glNamedBufferData(markers_, GLsizeiptr(markers.size_bytes()), markers.data(), GL_DYNAMIC_DRAW);
  }
}

void SceneRenderer::setMesh(std::span<const glm::vec3> positions,
                            std::span<const glm::uvec3> triangles) {
  // Buffers are re-specified (not resized in place) so a new mesh of any size fits.
  glNamedBufferData(positions_, GLsizeiptr(positions.size_bytes()), positions.data(),
                    GL_DYNAMIC_DRAW);
  glNamedBufferData(indices_, GLsizeiptr(triangles.size_bytes()), triangles.data(), GL_STATIC_DRAW);
  std::vector<glm::vec3> grey(positions.size(), glm::vec3(0.5f));
  glNamedBufferData(radiance_, GLsizeiptr(grey.size() * sizeof(glm::vec3)), grey.data(),
                    GL_DYNAMIC_DRAW);
  indexCount_ = GLsizei(triangles.size() * 3);
  vertexCount_ = positions.size();
  glVertexArrayVertexBuffer(meshVao_, 0, positions_, 0, sizeof(glm::vec3));
  glVertexArrayVertexBuffer(meshVao_, 1, radiance_, 0, sizeof(glm::vec3));
  externalPositions_ = false;
}

void SceneRenderer::setVertexRadiance(std::span<const glm::vec3> radiance) {
  if (radiance.size() != vertexCount_) {
    throwRuntimeError("SceneRenderer", "radiance count " + std::to_string(radiance.size()) +
                                           " does not match vertex count " +
                                           std::to_string(vertexCount_));
  }
  glNamedBufferSubData(radiance_, 0, GLsizeiptr(radiance.size_bytes()), radiance.data());
  glVertexArrayVertexBuffer(meshVao_, 1, radiance_, 0, sizeof(glm::vec3));
}

void SceneRenderer::setEnvironment(const ImageRGB& latlong, float intensity) {
  environment_ = gl::Texture(GL_TEXTURE_2D);
  glTextureStorage2D(environment_, 1, GL_RGB32F, latlong.width, latlong.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(environment_, 0, 0, 0, latlong.width, latlong.height, GL_RGB, GL_FLOAT,
                      latlong.pixels.data());
  glTextureParameteri(environment_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(environment_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(environment_, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(environment_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  envIntensity_ = intensity;
  hasEnvironment_ = true;
}

void SceneRenderer::ensureTarget(int width, int height) {
  if (width == targetWidth_ && height == targetHeight_) return;
  colour_ = gl::Texture(GL_TEXTURE_2D);
  depth_ = gl::Renderbuffer();
  framebuffer_ = gl::Framebuffer();
  glTextureStorage2D(colour_, 1, GL_RGBA32F, width, height);
  glTextureParameteri(colour_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);  // one level: no mipmaps
  glTextureParameteri(colour_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT32F, width, height);
  glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, colour_, 0);
  glNamedFramebufferRenderbuffer(framebuffer_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throwRuntimeError("OpenGL", "offscreen framebuffer " + std::to_string(width) + "x" +
                                    std::to_string(height) + " is incomplete");
  }
  targetWidth_ = width;
  targetHeight_ = height;
}

void SceneRenderer::draw(const Camera& camera, int width, int height) {
  ensureTarget(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width, height);
  const float clear[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glClearNamedFramebufferfv(framebuffer_, GL_COLOR, 0, clear);
  glClearNamedFramebufferfi(framebuffer_, GL_DEPTH_STENCIL, 0, 1.0f, 0);

  const glm::mat4 viewProjection = camera.projection(float(width) / float(height)) * camera.view();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  if (indexCount_ > 0) {
    glUseProgram(meshProgram_);
    glUniformMatrix4fv(glGetUniformLocation(meshProgram_, "viewProjection"), 1, GL_FALSE,
                       glm::value_ptr(viewProjection));
    glBindVertexArray(meshVao_);
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
  }
  if (markerCount_ > 0) {
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUseProgram(markerProgram_);
    glUniformMatrix4fv(glGetUniformLocation(markerProgram_, "viewProjection"), 1, GL_FALSE,
                       glm::value_ptr(viewProjection));
    glBindVertexArray(markerVao_);
    glDrawArrays(GL_POINTS, 0, markerCount_);
    glDisable(GL_PROGRAM_POINT_SIZE);
  }
  if (hasEnvironment_ && backgroundVisible_) {
    glUseProgram(backgroundProgram_);
    const glm::mat4 inverse = glm::inverse(viewProjection);
    glUniformMatrix4fv(glGetUniformLocation(backgroundProgram_, "inverseViewProjection"), 1,
                       GL_FALSE, glm::value_ptr(inverse));
    glUniform1f(glGetUniformLocation(backgroundProgram_, "intensity"), envIntensity_);
    glUniform1f(glGetUniformLocation(backgroundProgram_, "rotation"), envRotation_);
    glBindTextureUnit(0, environment_);
    glUniform1i(glGetUniformLocation(backgroundProgram_, "environment"), 0);
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

ImageRGB SceneRenderer::readback() const {
  const int width = targetWidth_, height = targetHeight_;
  std::vector<glm::vec4> rgba(std::size_t(width) * height);
  glGetTextureImage(colour_, 0, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * sizeof(glm::vec4)),
                    rgba.data());
  ImageRGB image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.at(x, y) =
          glm::vec3(rgba[std::size_t(height - 1 - y) * width + x]);  // GL rows are bottom-up
    }
  }
  return image;
}

}  // namespace envlight::viewer

namespace envlight::viewer {

ImageRGB SceneRenderer::render(const Camera& camera, int width, int height) {
  draw(camera, width, height);
  return readback();
}

void SceneRenderer::present(int windowWidth, int windowHeight, float exposureEv) const {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, windowWidth, windowHeight);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(displayProgram_);
  glBindTextureUnit(0, colour_);
  glUniform1i(glGetUniformLocation(displayProgram_, "sceneLinear"), 0);
  glUniform1f(glGetUniformLocation(displayProgram_, "exposureScale"), std::exp2(exposureEv));
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace envlight::viewer
