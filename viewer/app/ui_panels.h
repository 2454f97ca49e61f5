// The Dear ImGui panels (they edit the ViewState; the App rebuilds what changed) and the
// overlays: stats, help with every shortcut, the error map's scale.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "environment_model.h"
#include "view_state.h"

namespace envlight::view {

struct FrameStats {
  double fps = 0.0, frameMs = 0.0;
  double shadeMs = 0.0, treeMs = 0.0, occlusionMs = 0.0, lightShadeMs = 0.0;  // last shading
  double cullMs = 0.0, deformMs = 0.0;                                        // GPU pipeline
  double drawMs = 0.0, presentMs = 0.0, uiMs = 0.0;
  std::size_t vertices = 0, triangles = 0, receivers = 0;
  std::uint64_t nodesVisited = 0;
  std::string backend;  // what shaded the last frame
};

struct UiInfo {
  std::string meshName;
  std::size_t keyframes = 0;
  double keyframeRate = 0.0;
  std::vector<std::string> envmaps;  // bundled maps
  const EnvironmentModel* env = nullptr;
  bool referenceBusy = false;
  bool visibilityBusy = false;   // the visibility worker has a job
  bool environmentBusy = false;  // the lighting is being rebuilt (environment_worker.h)
  double referenceSeconds = 0.0;
  bool referenceAllowed = true;  // static meshes only
  bool ocio = false;
  std::string ocioSource;
  std::vector<std::string> displays, views, looks;
  DisplaySettings resolvedDisplay;
  std::string lastScreenshot;
  std::vector<std::string> messages;  // newest last
  std::string autoQuality;            // the "auto" occlusion choice, described; empty when off
  FrameStats stats;
};

struct UiRequests {
  bool screenshot = false;
  bool frameMesh = false;
  bool resetCamera = false;
};

UiRequests drawPanels(ViewState& state, const UiInfo& info);
void drawStatsOverlay(const FrameStats& stats, const ViewState& state);
void drawHelpOverlay(bool& open);
void drawErrorLegend(float scale);

// Every shortcut: key, what it does (the help overlay and docs/viewer.md).
const std::vector<std::pair<std::string, std::string>>& shortcuts();

}  // namespace envlight::view
