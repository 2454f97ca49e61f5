// Everything a user (or a script) can change in envlight-view, as plain data: the UI
// panels, the keyboard, the script runner and the settings file all edit this one struct,
// and the App rebuilds what a change invalidates by comparing it with the last state it
// built from.
#pragma once

#include <string>
#include <vector>

#include "envlight/occlusion/occlusion.h"
#include "envlight/sh/lights.h"

namespace envlight::view {

// Shading modes of the viewer: the three of ShadingMode plus the Embree reference.
enum class ViewMode { None, Ao, Aniso, Reference };
ViewMode parseViewMode(const std::string& name);  // Error(Usage) listing the names
std::string viewModeName(ViewMode mode);

enum class Background { Map, Sh, Black };
Background parseBackground(const std::string& name);
std::string backgroundName(Background background);

enum class CompareKind { Off, Split, ErrorMap };
CompareKind parseCompareKind(const std::string& name);
std::string compareKindName(CompareKind kind);

struct OrbitPose {
  float azimuth = 30.0f;           // degrees, 0 = from +Z
  float elevation = 20.0f;         // degrees
  float distanceScale = 1.0f;      // of the framing distance (zoom)
  float panX = 0.0f, panY = 0.0f;  // in units of the mesh radius, camera right/up
  bool operator==(const OrbitPose&) const = default;
};

// What the lighting is built from (a change re-projects or re-extracts).
struct EnvironmentSettings {
  std::string path;  // lat-long map
  int order = 4;
  std::string window = "none";  // none|hann|lanczos|gauss|auto
  int extractLights = 3;        // bright sources fitted as sphere lights, 0 = none
  // The bake's own choice instead of the three settings above: the smallest order, then
  // the fewest lights (rects for windows and softboxes), within 1 % (sh::chooseQuality, as
  // `envlight bake` at its defaults), so the viewer shows what a bake of the map gives.
  // On by default, as in the bake; setting the order, window or extract by hand leaves it.
  bool automatic = true;
  // A bake's sh.json (`envlight bake`'s output): its residual, window and lights stand for
  // the map's, instead of the three settings above; empty: the map projected here. The map
  // stays the background and what the accuracy is measured against.
  std::string bake;
  bool operator==(const EnvironmentSettings&) const = default;
};

struct OcclusionSettings {
  int directions = 16;
  float lod = 0.25f;
  // > 0: "auto" -- lod and directions are chosen for the mesh within this AO tolerance
  // (auto_quality_setting.h); 0: as set.
  float autoTolerance = 0.0f;
  std::string combine =
      combineModeName(OcclusionOptions{}.combine);  // sides|multiply|sum|exp|bunnell
  std::string tree = "auto";                        // auto|uv|spatial
  bool gpu = false;       // shadeMesh's occlusion as the OpenGL compute pass instead of the CPU
  bool pipeline = false;  // the per-frame GPU pipeline (gpu_frame_pipeline.h) instead of shadeMesh
  // The pipeline on a hardware GPU, not on software GL (as `render --backend auto`); off
  // once the pipeline is switched by hand.
  bool pipelineAuto = true;
  bool culling = true;  // the pipeline's image-space culling (receivers: visible disks only)
  int rays = 32;        // reference: rays per direction cell
  float albedo = 0.8f;
  bool operator==(const OcclusionSettings&) const = default;
};

struct DisplaySettings {
  std::string display, view, look;  // OCIO names; empty = the config's defaults
  float exposureEv = 0.0f;
  float gamma = 1.0f;
  // On load of a mesh, map or ground: exposureEv is chosen to put the lit mesh's
  // log-average luminance at mid-grey (envlight/viewer/auto_exposure.h). Off once an
  // exposure is given (--exposure, the slider, keys, a script's `exposure EV`).
  bool autoExposure = true;
  bool operator==(const DisplaySettings&) const = default;
};

struct ViewState {
  std::string meshPath;  // a file, or a builtin scene name (torus, shapes, room, twisting-torus,
                         // bending-tube)
  bool ground = false;   // a shadow-catching ground under the mesh (occlusion/ground.h)
  EnvironmentSettings env;
  float envRotationDegrees = 0.0f;
  float envIntensity = 1.0f;  // scales the whole environment: lighting and background
  Background background = Background::Map;
  std::vector<sh::Light> lights;  // user lights (world frame; not rotated with the map)

  ViewMode mode = ViewMode::Aniso;
  OcclusionSettings occlusion;

  bool playing = false;
  float animationSpeed = 1.0f;
  double animationFrame = 0.0;  // keyframe position; fractions blend neighbouring keyframes

  DisplaySettings display;

  CompareKind compare = CompareKind::Off;
  ViewMode compareMode = ViewMode::None;  // the right half of a split
  float splitPosition = 0.5f;
  float errorScale = 0.25f;  // relative error shown as full red

  OrbitPose camera;

  bool showUi = true, showStats = true, showHelp = false;
};

}  // namespace envlight::view
