// Dear ImGui on the viewer's GLFW window (its GLFW and OpenGL 3 backends, compiled from
// Debian's libimgui-dev sources). Install the app's own GLFW callbacks before creating
// this: ImGui's backend chains to them.
#pragma once

struct GLFWwindow;

namespace envlight::view {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(GLFWwindow* window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void beginFrame();
  // Draws the frame's UI on the bound default framebuffer.
  void endFrame();
  // Whether ImGui wants the mouse / keyboard (a widget is hovered or active), so the
  // viewport's own gestures and shortcuts stay out of its way.
  bool wantsMouse() const;
  bool wantsKeyboard() const;
};

}  // namespace envlight::view
