// The envlight-view application: one window, the state the UI and scripts edit, and the
// rebuild of whatever a state change invalidates (mesh, environment model, lighting,
// shading, display transform), then the frame: scene, comparison, display, UI.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auto_quality_setting.h"
#include "display_output.h"
#include "environment_model.h"
#include "environment_worker.h"
#include "envlight/core/error.h"
#include "envlight/viewer/compositor.h"
#include "envlight/viewer/scene_renderer.h"
#include "glfw_context.h"
#include "imgui_layer.h"
#include "relight_engine.h"
#include "relighter.h"
#include "script.h"
#include "ui_panels.h"
#include "view_state.h"

namespace envlight::view {

struct AppOptions {
  int width = 1280, height = 720;
  std::vector<ScriptLine> script;  // run from the first frame; empty: interactive
  std::string settingsPath;        // written on exit; empty: not written
};

class App {
 public:
  App(const AppOptions& options, ViewState initial);
  ~App();
  // Runs until the window closes, Esc, or a script's `quit`. Errors of a script line are
  // rethrown with its FILE:LINE as subject.
  int run();

 private:
  // One rendered mode (the main view, or the other side of a comparison) and what its
  // radiance was computed from.
  // What a CPU layer's radiance was shaded from: the kept visibility (its request number
  // and stage; 0 before the first arrives) and the lighting.
  struct ShadeKey {
    std::uint64_t sequence = 0;
    bool final = false;
    std::uint64_t lighting = ~std::uint64_t(0);  // lightingGen_
    float albedo = -1.0f;
    std::uint64_t exact = 0;  // Relighter::exactGeneration: moved lights' exact rows taken in
    bool operator==(const ShadeKey&) const = default;
  };
  struct Layer {
    ViewMode mode = ViewMode::None;
    std::uint64_t inputs =
        ~std::uint64_t(0);  // the pipeline's or reference's generation of what it shows
    ShadeKey shaded;        // CPU layers
    OrbitPose camera;       // GPU pipeline with culling: the view it culled for
    int width = 0, height = 0;
    bool pipeline = false;
    bool shown = false;  // has any radiance
    ShadeStats stats;
  };

  void installCallbacks();
  void sync();  // rebuilds what the state invalidates; throws (the caller reports)
  void syncMesh();
  void syncEnvironment();
  void takeEnvironment();  // a build envWorker_ finished: the model, map and lighting
  void syncPose();
  void syncQuality();
  void syncLayer(Layer& layer, viewer::SceneRenderer& renderer, ViewMode mode, bool mainView);
  void syncCpuLayer(Layer& layer, viewer::SceneRenderer& renderer, ViewMode mode, bool mainView);
  // While autoExposurePending_ (a mesh, map or ground was loaded) and auto exposure is on:
  // the exposure for this radiance of the main view; `final` ends the wait.
  void applyAutoExposure(const std::vector<glm::vec3>& radiance, bool final);
  // Asks the visibility worker for the current geometry (when it has not been asked) and
  // takes the newest result it published for this mesh.
  void requestVisibility();
  // Waits for background work (visibility, reference) and shows its result: scripts'
  // `wait`, and their screenshots, which must show the final picture.
  void settle();
  bool referenceAllowed() const;
  std::vector<glm::vec3> poseAt(double frame) const;
  // pose_ at the current frame, posed (and given to the renderers that draw it) if stale.
  const std::vector<glm::vec3>& currentPose();

  void frame();                           // one window frame
  void drawScene(int width, int height);  // the offscreen renders and comparison
  GLuint sceneTexture() const;
  void takeScreenshot(const std::string& path);
  void stepScript();
  void printStats() const;
  void note(const std::string& message);  // shown in the UI and on stderr
  void noteError(const Error& e);         // "error: FILE: what", as note()

  // Input.
  void onKey(int key, int mods);
  void onMouseButton(int button, int action, int mods);
  void onCursor(double x, double y);
  void onScroll(double dy);
  void onDrop(const std::vector<std::string>& paths);

  AppOptions options_;
  GlfwContext context_;
  std::unique_ptr<ImGuiLayer> imgui_;
  viewer::SceneRenderer primary_, secondary_;
  viewer::Compositor compositor_;
  DisplayOutput display_;
  RelightEngine engine_;

  ViewState state_;  // what is asked for
  ViewState built_;  // what the GPU/CPU resources were built from
  ViewState good_;   // the last state that synced without an error (interactive undo)
  bool firstSync_ = true;
  bool autoExposurePending_ = true;
  bool softwareGl_ = true;  // llvmpipe and kin: the CPU path unless the pipeline is asked for

  std::shared_ptr<const Mesh> mesh_;
  Bounds bounds_;                  // of the mesh without its ground (what the camera frames)
  std::size_t meshTriangles_ = 0;  // the mesh's own triangles (auto exposure leaves a ground out)
  std::shared_ptr<const ImageRGB> envMap_;  // the map the model is built from
  std::shared_ptr<const AccuracyReference> accuracyRef_;
  std::optional<EnvironmentModel> envModel_;
  sh::LightingModel lighting_;
  // The CPU pose, made on demand (currentPose): with the GPU pipeline only the pipeline
  // poses the mesh, so an animation does not pose it twice per frame.
  std::vector<glm::vec3> pose_;
  double poseFrame_ = -1.0;    // the frame pose_ holds
  double inputsFrame_ = -1.0;  // the frame inputsGen_ was last bumped for
  Background uploadedBackground_ = Background::Black;
  std::uint64_t envModelGen_ = 0, lightingEnvGen_ = ~std::uint64_t(0);
  std::uint64_t inputsGen_ = 0;  // bumped by every change that alters shading
  // The parts of inputsGen_: the lighting (re-shades only), the geometry the visibility
  // is computed from (mesh, pose, the occlusion settings that change it), and all the
  // options with the mesh but not the pose (what the GPU pipeline is built from).
  std::uint64_t lightingGen_ = 0, visibilityGen_ = 0, staticGen_ = 0;
  VisibilityWorker worker_;
  EnvironmentWorker envWorker_;
  Relighter relighter_;
  Layer main_, other_;
  AutoQualityKey qualityKey_;        // what the "auto" choice was made for
  OcclusionSettings qualityChoice_;  // its lod and directions
  std::string qualityReport_;

  FrameStats stats_;
  std::vector<std::string> messages_;
  std::vector<std::string> envmaps_;
  std::string lastScreenshot_;
  int lastWidth_ = 0, lastHeight_ = 0;  // last non-zero framebuffer size (minimised windows)
  double lastFrameTime_ = 0.0;
  double smoothedFrameInterval_ = 0.0;

  // Mouse gestures.
  enum class Drag { None, Orbit, Pan, Zoom } drag_ = Drag::None;
  double lastX_ = 0.0, lastY_ = 0.0;
  bool screenshotRequested_ = false;
  std::string windowShotPath_;  // script: read the window back after a frame or two
  int windowShotCountdown_ = 0;

  // Script.
  std::size_t scriptCursor_ = 0;
  int pendingFrames_ = 0;
  bool quit_ = false;
};

}  // namespace envlight::view
