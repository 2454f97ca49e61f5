#include "glfw_context.h"

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#include <GLFW/glfw3.h>

#include "envlight/core/error.h"

namespace envlight::view {

namespace {
std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}
}  // namespace

GlfwContext::GlfwContext(int width, int height, const std::string& title,
                         const gl::ContextOptions& options) {
  if (!glfwInit())
    throwRuntimeError("GLFW", "cannot initialise: " + lastGlfwError() + " (is DISPLAY set?)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, options.major);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, options.minor);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = lastGlfwError();
    glfwTerminate();
    throwRuntimeError("GLFW", "cannot open a window with OpenGL " + std::to_string(options.major) +
                                  "." + std::to_string(options.minor) + " core: " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  try {
    info_ = gl::queryCurrentContext("GLFW window", options.major, options.minor);
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
  gl::installDebugOutput(options);
}

GlfwContext::~GlfwContext() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::makeCurrent() {
  glfwMakeContextCurrent(window_);
}

}  // namespace envlight::view
