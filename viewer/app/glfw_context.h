// The GlContext of a GLFW window: the viewer's backend of envlight::gl's interface.
#pragma once

#include <memory>
#include <string>

#include "envlight/gl/context.h"

struct GLFWwindow;

namespace envlight::view {

class GlfwContext final : public gl::GlContext {
 public:
  // Opens a window with a 4.5 core context, current on return. Throws Error(Runtime)
  // with GLFW's reason (no display, no 4.5 support).
  GlfwContext(int width, int height, const std::string& title,
              const gl::ContextOptions& options = {});
  ~GlfwContext() override;

  void makeCurrent() override;
  const gl::ContextInfo& info() const override { return info_; }
  GLFWwindow* window() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
  gl::ContextInfo info_;
};

}  // namespace envlight::view
