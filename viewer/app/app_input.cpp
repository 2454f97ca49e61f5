// envlight-view's input: GLFW callbacks to camera gestures, shortcuts (overlays.cpp
// lists them for the help) and dropped files. ImGui's backend chains to these callbacks;
// whatever ImGui wants (a hovered panel, a text field) is left to it.
// epoxy before GLFW: epoxy refuses a GL header included ahead of it.
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

#include "app.h"
#include "envlight/core/error.h"
#include "orbit_camera.h"
#include "scene_source.h"

namespace envlight::view {

namespace {

App* appOf(GLFWwindow* w) {
  return static_cast<App*>(glfwGetWindowUserPointer(w));
}

}  // namespace

void App::installCallbacks() {
  GLFWwindow* w = context_.window();
  glfwSetWindowUserPointer(w, this);
  glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int mods) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT) appOf(win)->onKey(key, mods);
  });
  glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int mods) {
    appOf(win)->onMouseButton(button, action, mods);
  });
  glfwSetCursorPosCallback(w,
                           [](GLFWwindow* win, double x, double y) { appOf(win)->onCursor(x, y); });
  glfwSetScrollCallback(w, [](GLFWwindow* win, double, double dy) { appOf(win)->onScroll(dy); });
  glfwSetDropCallback(w, [](GLFWwindow* win, int count, const char** paths) {
    appOf(win)->onDrop(std::vector<std::string>(paths, paths + count));
  });
}

void App::onKey(int key, int mods) {
  if (imgui_ && imgui_->wantsKeyboard()) return;
  ViewState& s = state_;
  switch (key) {
    case GLFW_KEY_F1:
    case GLFW_KEY_H:
      s.showHelp = !s.showHelp;
      break;
    case GLFW_KEY_TAB:
      s.showUi = !s.showUi;
      break;
    case GLFW_KEY_S:
      s.showStats = !s.showStats;
      break;
    case GLFW_KEY_F:
      frameMesh(s.camera);
      break;
    case GLFW_KEY_R:
      s.camera = OrbitPose{};
      break;
    case GLFW_KEY_1:
      s.mode = ViewMode::None;
      break;
    case GLFW_KEY_2:
      s.mode = ViewMode::Ao;
      break;
    case GLFW_KEY_3:
      s.mode = ViewMode::Aniso;
      break;
    case GLFW_KEY_4:
      if (referenceAllowed())
        s.mode = ViewMode::Reference;
      else
        note("reference: static meshes only");
      break;
    case GLFW_KEY_LEFT_BRACKET:
      s.envRotationDegrees = std::remainder(s.envRotationDegrees - 15.0f, 360.0f);
      break;
    case GLFW_KEY_RIGHT_BRACKET:
      s.envRotationDegrees = std::remainder(s.envRotationDegrees + 15.0f, 360.0f);
      break;
    case GLFW_KEY_MINUS:
      s.display.exposureEv -= 0.5f;
      s.display.autoExposure = false;
      break;
    case GLFW_KEY_EQUAL:
      s.display.exposureEv += 0.5f;
      s.display.autoExposure = false;
      break;
    case GLFW_KEY_B:
      s.background = Background((int(s.background) + 1) % 3);
      break;
    case GLFW_KEY_C:
      s.compare = CompareKind((int(s.compare) + 1) % 3);
      if (s.compare == CompareKind::ErrorMap && !referenceAllowed()) s.compare = CompareKind::Off;
      break;
    case GLFW_KEY_SPACE:
      s.playing = !s.playing;
      break;
    case GLFW_KEY_COMMA:
      s.animationFrame = std::max(0.0, std::floor(s.animationFrame) - 1.0);
      break;
    case GLFW_KEY_PERIOD:
      s.animationFrame = std::floor(s.animationFrame) + 1.0;
      break;
    case GLFW_KEY_P:
    case GLFW_KEY_F12:
      screenshotRequested_ = true;
      break;
    case GLFW_KEY_ESCAPE:
      quit_ = true;
      break;
    default:
      break;
  }
  (void)mods;
}

void App::onMouseButton(int button, int action, int mods) {
  if (action == GLFW_RELEASE) {
    drag_ = Drag::None;
    return;
  }
  if (imgui_ && imgui_->wantsMouse()) return;
  glfwGetCursorPos(context_.window(), &lastX_, &lastY_);
  if (button == GLFW_MOUSE_BUTTON_LEFT) drag_ = (mods & GLFW_MOD_SHIFT) ? Drag::Pan : Drag::Orbit;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) drag_ = Drag::Pan;
  if (button == GLFW_MOUSE_BUTTON_MIDDLE) drag_ = Drag::Zoom;
}

void App::onCursor(double x, double y) {
  const float dx = float(x - lastX_), dy = float(y - lastY_);
  lastX_ = x;
  lastY_ = y;
  switch (drag_) {
    case Drag::Orbit:
      orbitBy(state_.camera, dx, dy);
      break;
    case Drag::Pan:
      panBy(state_.camera, dx, dy, lastHeight_);
      break;
    case Drag::Zoom:
      zoomBy(state_.camera, -dy * 0.05f);
      break;
    case Drag::None:
      break;
  }
}

void App::onScroll(double dy) {
  if (imgui_ && imgui_->wantsMouse()) return;
  zoomBy(state_.camera, float(dy));
}

void App::onDrop(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    try {
      switch (droppedKind(p)) {
        case DroppedKind::Environment:
          state_.env.path = p;
          break;
        case DroppedKind::Bake:
          state_.env.bake = checkBake(p).path;
          break;
        case DroppedKind::Lights:
          state_.lights = loadLightsFile(p);
          break;
        case DroppedKind::Mesh:
          state_.meshPath = p;  // loaded (or refused, with a note) by the next sync
          break;
      }
    } catch (const Error& e) {  // a bake or lights file that is not one: said, nothing changes
      noteError(e);
    }
  }
}

}  // namespace envlight::view
