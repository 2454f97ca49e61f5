#include "app.h"

// epoxy before GLFW: epoxy refuses a GL header included ahead of it.
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "envlight/occlusion/animation.h"
#include "envlight/viewer/software_gl.h"
#include "orbit_camera.h"
#include "polygon_lights.h"
#include "scene_source.h"
#include "screenshot.h"
#include "settings.h"

namespace envlight::view {

namespace {

// Ctrl-C or a TERM signal ends the viewer like closing its window (settings are saved).
volatile std::sig_atomic_t gStopRequested = 0;
extern "C" void requestStop(int) {
  gStopRequested = 1;
}

double nowMs() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

App::App(const AppOptions& options, ViewState initial)
    : options_(options),
      context_(options.width, options.height, "envlight-view"),
      state_(std::move(initial)),
      envmaps_(bundledEnvironments()) {
  // Automation renders as fast as it can; a person gets vsync.
  glfwSwapInterval(options_.script.empty() ? 1 : 0);
  installCallbacks();
  imgui_ = std::make_unique<ImGuiLayer>(context_.window());
  lastWidth_ = options.width;
  lastHeight_ = options.height;
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  softwareGl_ = viewer::isSoftwareRenderer(renderer ? renderer : "");
}

App::~App() = default;

void App::note(const std::string& message) {
  std::cerr << "envlight-view: " << message << "\n";
  messages_.push_back(message);
  if (messages_.size() > 32) messages_.erase(messages_.begin());
}

void App::noteError(const Error& e) {
  note("error: " + (e.subject().empty() ? "" : e.subject() + ": ") + e.what());
}

// ---------------------------------------------------------------------------- frame

void App::drawScene(int width, int height) {
  const viewer::Camera camera = cameraFor(state_.camera, bounds_);
  std::vector<viewer::Marker> markers;
  const float reach = 1.25f * std::max(bounds_.radius(), 1e-6f);
  for (const sh::Light& l : state_.lights) {
    const glm::vec3 c(l.color / std::max({l.color.r, l.color.g, l.color.b, 1e-6}));
    const glm::vec3 p =
        l.positioned ? glm::vec3(l.position) : bounds_.centre() + reach * glm::vec3(l.direction);
    if (l.type == sh::LightType::Polygon) {
      // Its corners, and its centre as a light's marker (polygon_lights.h).
      const std::vector<glm::vec3> corners = polygonMarkerPoints(l, bounds_.centre(), reach);
      glm::vec3 mid(0.0f);
      for (const glm::vec3& q : corners) {
        markers.push_back({q, 4.0f * c, 6.0f});
        mid += q / float(corners.size());
      }
      markers.push_back({mid, 4.0f * c, 11.0f});
      continue;
    }
    markers.push_back({p, 4.0f * c, 11.0f});
    if (l.type == sh::LightType::Spot)
      markers.push_back({p + 0.15f * reach * glm::vec3(l.spotAxis), 4.0f * c, 6.0f});
  }
  for (viewer::SceneRenderer* r : {&primary_, &secondary_}) {
    r->setMarkers(markers);
    r->setEnvironmentRotation(float(state_.envRotationDegrees * std::numbers::pi / 180.0));
    r->setEnvironmentIntensity(state_.envIntensity);
    r->setBackgroundVisible(state_.background != Background::Black);
  }
  primary_.draw(camera, width, height);
  if (state_.compare == CompareKind::Split) {
    secondary_.draw(camera, width, height);
    compositor_.split(primary_.colourTexture(), secondary_.colourTexture(), width, height,
                      state_.splitPosition);
  } else if (state_.compare == CompareKind::ErrorMap) {
    secondary_.draw(camera, width, height);
    compositor_.errorMap(primary_.colourTexture(), secondary_.colourTexture(), width, height,
                         state_.errorScale);
  }
}

GLuint App::sceneTexture() const {
  return state_.compare == CompareKind::Off ? primary_.colourTexture() : compositor_.texture();
}

void App::takeScreenshot(const std::string& path) {
  const ScreenshotPaths paths = screenshotPaths(path);
  drawScene(lastWidth_, lastHeight_);
  if (state_.compare == CompareKind::ErrorMap) {
    writeScreenshot(paths, compositor_.readback(), {});  // already display-referred
  } else {
    const ImageRGB linear =
        state_.compare == CompareKind::Split ? compositor_.readback() : primary_.readback();
    writeScreenshot(paths, display_.encode(linear), linear);
  }
  lastScreenshot_ = paths.png;
  std::cout << "wrote " << paths.png
            << (state_.compare == CompareKind::ErrorMap ? "" : " and " + paths.exr) << "\n"
            << std::flush;
}

void App::printStats() const {
  const FrameStats& s = stats_;
  std::printf(
      "stats: mesh %s vertices %zu triangles %zu mode %s backend \"%s\" fps %.1f frame_ms %.3f "
      "shade_ms %.3f "
      "tree_ms %.3f cull_ms %.3f deform_ms %.3f occlusion_ms %.3f light_shade_ms %.3f draw_ms %.3f "
      "display_ms %.3f ui_ms %.3f "
      "receivers %zu nodes_visited %llu occlusion_runs %llu light_queries %llu busy %d "
      "display_builds %zu size %dx%d\n",
      mesh_->name.c_str(), mesh_->vertexCount(), mesh_->triangleCount(),
      viewModeName(state_.mode).c_str(), s.backend.c_str(), s.fps, s.frameMs, s.shadeMs, s.treeMs,
      s.cullMs, s.deformMs, s.occlusionMs, s.lightShadeMs, s.drawMs, s.presentMs, s.uiMs,
      s.receivers, static_cast<unsigned long long>(s.nodesVisited),
      static_cast<unsigned long long>(worker_.occlusionRuns() + engine_.pipelineOcclusionRuns()),
      static_cast<unsigned long long>(worker_.lightQueries() + relighter_.lightQueries()),
      worker_.busy() ? 1 : 0, display_.builds(), lastWidth_, lastHeight_);
  std::fflush(stdout);
}

void App::stepScript() {
  while (pendingFrames_ == 0 && !quit_ && scriptCursor_ < options_.script.size()) {
    const ScriptLine& line = options_.script[scriptCursor_++];
    try {
      const ScriptAction action = applyCommand(line, state_);
      sync();
      switch (action.kind) {
        case ScriptAction::Frames:
          pendingFrames_ = action.count;
          break;
        case ScriptAction::Screenshot:
          settle();  // the final picture, not the coarse cut or the last pose's
          takeScreenshot(action.path);
          break;
        case ScriptAction::WindowShot:
          // Taken at the end of the second frame: ImGui sizes auto-resizing windows (the
          // overlays) in the frame they appear and draws them from the next.
          settle();
          windowShotPath_ = action.path;
          windowShotCountdown_ = 2;
          pendingFrames_ = 2;
          break;
        case ScriptAction::Quit:
          quit_ = true;
          break;
        case ScriptAction::Wait:
          settle();
          break;
        case ScriptAction::PrintStats:
          printStats();
          break;
        case ScriptAction::Resize:
          glfwSetWindowSize(context_.window(), action.count, action.height);
          pendingFrames_ = 2;  // let the resize arrive before anything else runs
          break;
        case ScriptAction::None:
          break;
      }
    } catch (const Error& e) {
      // A request the script made that cannot be met (an unknown OCIO view, the reference
      // on an animated mesh) is the script's fault, like the errors its dry run finds.
      throw Error(e.kind() == ErrorKind::Usage ? ErrorKind::Input : e.kind(), line.location(),
                  e.what());
    }
  }
}

void App::frame() {
  const double start = nowMs();
  const bool scripted = !options_.script.empty();
  if (scripted) {
    stepScript();
    if (quit_) return;
  }
  // Animation: wall-clock time for a person, a fixed 1/60 s per frame for scripts (so a
  // script's frames are reproducible).
  const double dt =
      scripted ? 1.0 / 60.0 : (lastFrameTime_ > 0 ? (start - lastFrameTime_) / 1000.0 : 0.0);
  if (state_.playing && mesh_ && mesh_->animated()) {
    state_.animationFrame += std::min(dt, 0.25) * mesh_->framesPerSecond * state_.animationSpeed;
  }
  try {
    sync();
    good_ = state_;
  } catch (const Error& e) {
    if (scripted) throw;
    // Interactive: say what went wrong and undo the change that failed (a bad file, an
    // option the GPU pipeline refuses), keeping the view; the next sync rebuilds from it.
    noteError(e);
    const OrbitPose camera = state_.camera;
    const bool ui = state_.showUi, stats = state_.showStats, help = state_.showHelp;
    state_ = good_;
    state_.camera = camera;
    state_.showUi = ui;
    state_.showStats = stats;
    state_.showHelp = help;
    try {
      sync();
    } catch (const Error& again) {
      note("error: " + std::string(again.what()));
    }
  }

  int width = 0, height = 0;
  glfwGetFramebufferSize(context_.window(), &width, &height);
  const bool minimised = width <= 0 || height <= 0;
  if (!minimised) {
    lastWidth_ = width;
    lastHeight_ = height;
  }
  const double t0 = nowMs();
  drawScene(lastWidth_, lastHeight_);
  glFinish();  // honest per-pass wall times on any driver (llvmpipe's timer queries read ~0)
  const double t1 = nowMs();
  if (!minimised) {
    if (state_.compare == CompareKind::ErrorMap) {
      compositor_.present(sceneTexture(), width, height, 0.0f, false);
    } else {
      display_.present(sceneTexture(), width, height, compositor_);
    }
  }
  glFinish();
  const double t2 = nowMs();
  if (!minimised) {
    imgui_->beginFrame();
    UiInfo info;
    info.meshName = mesh_->name + " (" + std::to_string(mesh_->vertexCount()) + " vertices)";
    info.keyframes = mesh_->animated() ? frameCount(*mesh_) : 0;
    info.autoQuality = qualityReport_;
    info.keyframeRate = mesh_->framesPerSecond;
    info.envmaps = envmaps_;
    info.env = envModel_ ? &*envModel_ : nullptr;
    info.referenceBusy = engine_.referenceBusy();
    info.visibilityBusy = worker_.busy();
    info.environmentBusy = envWorker_.busy();
    info.referenceSeconds = engine_.referenceSeconds();
    info.referenceAllowed = referenceAllowed();
    info.ocio = display_.usesOcio();
    info.ocioSource = "OCIO config: " + display_.configSource();
    info.displays = display_.displays();
    info.views = display_.views(state_.display.display);
    info.looks = display_.looks();
    info.resolvedDisplay = display_.resolved();
    info.lastScreenshot = lastScreenshot_;
    info.messages = messages_;
    info.stats = stats_;
    if (state_.showUi) {
      const UiRequests req = drawPanels(state_, info);
      if (req.screenshot) screenshotRequested_ = true;
      if (req.frameMesh) frameMesh(state_.camera);
      if (req.resetCamera) state_.camera = OrbitPose{};
    }
    if (state_.showStats) drawStatsOverlay(stats_, state_);
    if (state_.compare == CompareKind::ErrorMap) drawErrorLegend(state_.errorScale);
    if (state_.showHelp) drawHelpOverlay(state_.showHelp);
    imgui_->endFrame();
    glFinish();
  }
  const double t3 = nowMs();
  if (!windowShotPath_.empty() && !minimised && --windowShotCountdown_ <= 0) {
    // The back buffer as the window shows it (display-referred, UI included).
    std::vector<float> rgb(std::size_t(width) * height * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGB, GL_FLOAT, rgb.data());
    ImageRGB shot(width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const float* p = &rgb[(std::size_t(height - 1 - y) * width + x) * 3];
        shot.at(x, y) = glm::vec3(p[0], p[1], p[2]);
      }
    }
    writeDisplayImage(windowShotPath_, shot);
    std::cout << "wrote " << windowShotPath_ << "\n" << std::flush;
    windowShotPath_.clear();
  }
  if (screenshotRequested_) {
    screenshotRequested_ = false;
    try {
      takeScreenshot(defaultScreenshotPath());
      note("saved " + lastScreenshot_);
    } catch (const Error& e) {
      noteError(e);
    }
  }

  // Stats: the layer shown's last shading, this frame's passes.
  const Layer& shown = main_;
  stats_.shadeMs = shown.stats.totalMs;
  stats_.treeMs = shown.stats.treeMs;
  stats_.occlusionMs = shown.stats.occlusionMs;
  stats_.lightShadeMs = shown.stats.shadeMs;
  stats_.receivers = shown.stats.receivers;
  stats_.nodesVisited = shown.stats.nodesVisited;
  stats_.backend = state_.mode == ViewMode::Reference ? "Embree"
                   : shown.pipeline
                       ? (state_.occlusion.culling ? "GPU pipeline, culled" : "GPU pipeline")
                   : state_.occlusion.gpu ? "GPU pass"
                                          : "CPU";
  stats_.cullMs = shown.stats.cullMs;
  stats_.deformMs = shown.stats.deformMs;
  stats_.vertices = mesh_->vertexCount();
  stats_.triangles = mesh_->triangleCount();
  stats_.drawMs = t1 - t0;
  stats_.presentMs = t2 - t1;
  stats_.uiMs = t3 - t2;
  stats_.frameMs = t3 - start;
  if (lastFrameTime_ > 0) {
    const double interval = start - lastFrameTime_;
    smoothedFrameInterval_ =
        smoothedFrameInterval_ > 0 ? 0.9 * smoothedFrameInterval_ + 0.1 * interval : interval;
    stats_.fps = 1000.0 / std::max(smoothedFrameInterval_, 1e-3);
  }
  lastFrameTime_ = start;

  if (!minimised) glfwSwapBuffers(context_.window());
  if (pendingFrames_ > 0) --pendingFrames_;
}

int App::run() {
  sync();  // the first build: errors here are the command line's (bad files)
  good_ = state_;
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  while (!quit_ && !gStopRequested && !glfwWindowShouldClose(context_.window())) {
    int width = 0, height = 0;
    glfwGetFramebufferSize(context_.window(), &width, &height);
    const bool idle = options_.script.empty() && (width <= 0 || height <= 0);
    if (idle) {
      glfwWaitEventsTimeout(0.2);  // minimised: nothing to draw, don't spin
      continue;
    }
    glfwPollEvents();
    frame();
    // A script without `quit` leaves the window open for a person once it has run.
    if (!options_.script.empty() && scriptCursor_ >= options_.script.size() &&
        pendingFrames_ == 0 && !quit_) {
      options_.script.clear();
      glfwSwapInterval(1);
    }
  }
  if (!options_.settingsPath.empty()) {
    try {
      saveSettings(options_.settingsPath, state_);
    } catch (const Error& e) {
      std::cerr << "envlight-view: warning: " << e.subject() << ": " << e.what() << "\n";
    }
  }
  return 0;
}

}  // namespace envlight::view
