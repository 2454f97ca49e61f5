// SceneRenderer owns all the GL state of one draw (after tev): a mesh with per-vertex
// exit radiance in front of a lat-long environment, into an offscreen float target,
// read back as a scene-linear image. Needs a current 4.5 context (any backend).
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/core/image.h"
#include "envlight/gl/objects.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/viewer/camera.h"

namespace envlight::viewer {

// A point drawn in the scene (a light's position or direction): a screen-space square of
// `sizePixels`, depth-tested against the mesh, in scene-linear `colour`.
struct Marker {
  glm::vec3 position{0.0f};
  glm::vec3 colour{1.0f};
  float sizePixels = 9.0f;
};

class SceneRenderer {
 public:
  SceneRenderer();

  // Uploads triangle geometry; `radiance` has one scene-linear RGB per position.
  void setMesh(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles);
  // A new pose of the same mesh (an animation frame): same vertex count as setMesh.
  void setPositions(std::span<const glm::vec3> positions);
  void setVertexRadiance(std::span<const glm::vec3> radiance);
  // Draws from another pass's GPU buffers, a vec4 per vertex (position xyz; radiance
  // rgb), such as GpuFramePipeline's positionBuffer and radianceBuffer: no read-back. The
  // buffers must outlive the draws that use them; setPositions goes back to the
  // renderer's own positions, setVertexRadiance to its own radiance, setMesh to both.
  void useVertexBuffers(GLuint positions, GLuint radiance, std::size_t vertexCount);
  bool drawsExternalPositions() const { return externalPositions_; }
  // The background environment (lat-long, scene-linear), scaled by `intensity`.
  void setEnvironment(const ImageRGB& latlong, float intensity = 1.0f);
  void setEnvironmentIntensity(float intensity) { envIntensity_ = intensity; }
  // Turns the background about world +Y by `radians` (right-handed), the way
  // sh::rotateAboutY turns the lighting: the background shows f(R^T d).
  void setEnvironmentRotation(float radians) { envRotation_ = radians; }
  // Hides the background (black) without dropping the texture.
  void setBackgroundVisible(bool visible) { backgroundVisible_ = visible; }
  void setMarkers(std::span<const Marker> markers);

  // Draws into the offscreen scene-linear target of the given size.
  void draw(const Camera& camera, int width, int height);
  // Reads the last draw back (row 0 at the top).
  ImageRGB readback() const;
  // draw() then readback().
  ImageRGB render(const Camera& camera, int width, int height);
  // Shows the last draw on the default framebuffer (a window), display-encoded.
  void present(int windowWidth, int windowHeight, float exposureEv) const;

  // The offscreen target of the last draw (RGBA32F, GL orientation) and its size, for
  // passes that read it (comparison, the OCIO display transform).
  GLuint colourTexture() const { return colour_; }
  int targetWidth() const { return targetWidth_; }
  int targetHeight() const { return targetHeight_; }
  std::size_t vertexCount() const { return vertexCount_; }

 private:
  void ensureTarget(int width, int height);

  gl::Program meshProgram_, backgroundProgram_, displayProgram_, markerProgram_;
  gl::VertexArray meshVao_, emptyVao_, markerVao_;
  gl::Buffer positions_, radiance_, indices_, markers_;
  gl::Texture environment_{GL_TEXTURE_2D};
  gl::Framebuffer framebuffer_;
  gl::Texture colour_{GL_TEXTURE_2D};
  gl::Renderbuffer depth_;
  int targetWidth_ = 0, targetHeight_ = 0;
  GLsizei indexCount_ = 0;
  std::size_t vertexCount_ = 0;
  GLsizei markerCount_ = 0;
  float envIntensity_ = 1.0f;
  float envRotation_ = 0.0f;
  bool hasEnvironment_ = false;
  bool backgroundVisible_ = true;
  bool externalPositions_ = false;
};

}  // namespace envlight::viewer
