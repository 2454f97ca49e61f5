// Headless OpenGL through EGL. Mesa's llvmpipe gives a 4.5 core context on the
// surfaceless platform with no display server; NVIDIA's driver offers EGL devices.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "envlight/core/error.h"
#include "envlight/gl/context.h"

namespace envlight::gl {

namespace {

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(e);
  }
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context, ContextInfo info)
      : display_(display), context_(context), info_(std::move(info)) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  void makeCurrent() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
  }
  const ContextInfo& info() const override { return info_; }

 private:
  EGLDisplay display_;
  EGLContext context_;
  ContextInfo info_;
};

// Tries one display; returns nullptr and appends the reason to `why` on failure.
std::unique_ptr<GlContext> tryDisplay(EGLDisplay display, const std::string& backend,
                                      const ContextOptions& options, std::string& why) {
  if (display == EGL_NO_DISPLAY) {
    why += backend + ": no display (" + eglErrorName(eglGetError()) + "); ";
    return nullptr;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    why += backend + ": eglInitialize failed (" + eglErrorName(eglGetError()) + "); ";
    return nullptr;
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    why += backend + ": no EGL_KHR_surfaceless_context; ";
    eglTerminate(display);
    return nullptr;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why += backend + ": desktop OpenGL API not available; ";
    eglTerminate(display);
    return nullptr;
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                              EGL_PBUFFER_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &count) || count == 0) {
      why += backend + ": no OpenGL config; ";
      eglTerminate(display);
      return nullptr;
    }
  }
  std::vector<EGLint> attribs = {
      EGL_CONTEXT_MAJOR_VERSION,       options.major,
      EGL_CONTEXT_MINOR_VERSION,       options.minor,
      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT};
  if (options.debug) attribs.insert(attribs.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
  attribs.push_back(EGL_NONE);
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs.data());
  if (context == EGL_NO_CONTEXT) {
    why += backend + ": no OpenGL " + std::to_string(options.major) + "." +
           std::to_string(options.minor) + " core context (" + eglErrorName(eglGetError()) + "); ";
    eglTerminate(display);
    return nullptr;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    why += backend + ": eglMakeCurrent failed (" + eglErrorName(eglGetError()) + "); ";
    eglDestroyContext(display, context);
    eglTerminate(display);
    return nullptr;
  }
  try {
    ContextInfo info = queryCurrentContext(backend, options.major, options.minor);
    auto result = std::make_unique<EglContext>(display, context, std::move(info));
    installDebugOutput(options);
    return result;
  } catch (const Error& e) {
    why += backend + ": " + e.what() + "; ";
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    eglTerminate(display);
    return nullptr;
  }
}

}  // namespace

std::unique_ptr<GlContext> createHeadlessContext(const ContextOptions& options) {
  // ENVLIGHT_GL_DISABLE=1 makes every context fail as on a machine without a GL driver,
  // so the no-GL paths (errors, the CPU fallback of `envlight occlusion --backend gpu`)
  // are tested on machines that do have one.
  if (const char* off = std::getenv("ENVLIGHT_GL_DISABLE"); off && std::strcmp(off, "1") == 0) {
    throwRuntimeError("OpenGL", "cannot create a headless OpenGL " + std::to_string(options.major) +
                                    "." + std::to_string(options.minor) +
                                    " context: disabled by ENVLIGHT_GL_DISABLE=1");
  }
  std::string why;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (auto ctx = tryDisplay(display, "EGL surfaceless", options, why)) return ctx;
  } else {
    why += "EGL surfaceless: platform not offered; ";
  }
  if (hasExtension(clientExtensions, "EGL_EXT_platform_device") &&
      hasExtension(clientExtensions, "EGL_EXT_device_enumeration")) {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    eglQueryDevicesEXT(16, devices, &count);
    for (EGLint i = 0; i < count; ++i) {
      EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      if (auto ctx = tryDisplay(display, "EGL device " + std::to_string(i), options, why))
        return ctx;
    }
    if (count == 0) why += "EGL device: none found; ";
  } else {
    why += "EGL device: platform not offered; ";
  }
  if (why.size() >= 2) why.resize(why.size() - 2);
  throwRuntimeError("OpenGL",
                    "cannot create a headless OpenGL " + std::to_string(options.major) + "." +
                        std::to_string(options.minor) + " core context: " + why +
                        " (is Mesa installed? Debian packages libegl-mesa0 and libgl1-mesa-dri)");
}

}  // namespace envlight::gl
