// The side panel: one collapsing section per concern. Widgets edit the ViewState in
// place; nothing here rebuilds anything (the App compares states after the frame).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include <glm/geometric.hpp>

#include "polygon_lights.h"
#include "ui_panels.h"

namespace envlight::view {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// A combo over `items`; an empty entry is shown as `emptyLabel`.
bool comboOf(const char* label, std::string& value, const std::vector<std::string>& items,
             const char* emptyLabel = nullptr) {
  bool changed = false;
  const std::string shown = value.empty() && emptyLabel ? emptyLabel : value;
  if (ImGui::BeginCombo(label, shown.c_str())) {
    if (emptyLabel && ImGui::Selectable(emptyLabel, value.empty())) {
      value.clear();
      changed = true;
    }
    for (const std::string& item : items) {
      if (ImGui::Selectable(item.c_str(), item == value)) {
        value = item;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

bool modeCombo(const char* label, ViewMode& mode, bool referenceAllowed) {
  int m = int(mode);
  const char* names = "none\0ao\0aniso\0reference (Embree)\0";
  if (!ImGui::Combo(label, &m, names)) return false;
  if (ViewMode(m) == ViewMode::Reference && !referenceAllowed) return false;
  mode = ViewMode(m);
  return true;
}

bool editVec(const char* label, glm::dvec3& v, float speed, bool normalise) {
  float f[3] = {float(v.x), float(v.y), float(v.z)};
  if (!ImGui::DragFloat3(label, f, speed)) return false;
  glm::dvec3 n(f[0], f[1], f[2]);
  if (normalise) {
    if (glm::length(n) < 1e-6) return false;
    n = glm::normalize(n);
  }
  v = n;
  return true;
}

// A polygon light: a rect by its centre and half axes (its corners rebuilt from them), any
// other polygon moved by its centre (positioned) or shown by its corner count.
void polygonEditor(sh::Light& l) {
  glm::dvec3 centre = polygonCentre(l);
  bool changed = false;
  if (l.positioned) {
    changed |= editVec("centre", centre, 0.02f, false);
  } else if (l.rect) {
    changed |= editVec("centre direction", centre, 0.01f, true);
  }
  if (l.rect) {
    changed |= editVec("half axis u", l.rectAxes[0], 0.01f, false);
    changed |= editVec("half axis v", l.rectAxes[1], 0.01f, false);
    ImGui::TextDisabled("lights the side u x v points to");
  } else {
    ImGui::TextDisabled("%zu corners", l.vertices.size());
  }
  if (changed && glm::length(glm::cross(l.rectAxes[0], l.rectAxes[1])) > 0.0)
    placePolygon(l, centre);
}

void lightEditor(sh::Light& l) {
  if (l.type == sh::LightType::Polygon) polygonEditor(l);
  if (l.type == sh::LightType::Directional || (l.type == sh::LightType::Sphere && !l.positioned)) {
    // Direction as azimuth/elevation sliders: easier to aim than a raw vector.
    float el = float(std::asin(std::clamp(l.direction.y, -1.0, 1.0)) * kDeg);
    float az = float(std::atan2(l.direction.x, l.direction.z) * kDeg);
    bool changed = ImGui::SliderFloat("azimuth", &az, -180.0f, 180.0f, "%.1f deg");
    changed |= ImGui::SliderFloat("elevation", &el, -90.0f, 90.0f, "%.1f deg");
    if (changed) {
      const double a = az / kDeg, e = el / kDeg;
      l.direction = {std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
    }
  }
  if (l.positioned && l.type != sh::LightType::Polygon)
    editVec("position", l.position, 0.02f, false);
  if (l.type == sh::LightType::Sphere) {
    bool positioned = l.positioned;
    if (ImGui::Checkbox("positioned", &positioned)) l.positioned = positioned;
    if (l.positioned) {
      float r = float(l.radius);
      if (ImGui::SliderFloat("radius", &r, 0.0f, 2.0f)) l.radius = r;
    } else {
      float a = float(l.angularRadius * kDeg);
      if (ImGui::SliderFloat("angular radius", &a, 0.0f, 45.0f, "%.2f deg"))
        l.angularRadius = a / kDeg;
    }
  }
  if (l.type == sh::LightType::Spot) {
    editVec("shines towards", l.spotAxis, 0.01f, true);
    float a = float(l.coneAngle * kDeg);
    if (ImGui::SliderFloat("cone half angle", &a, 1.0f, 89.0f, "%.1f deg")) l.coneAngle = a / kDeg;
  }
  float c[3] = {float(l.color.r), float(l.color.g), float(l.color.b)};
  if (ImGui::ColorEdit3("colour", c)) l.color = {c[0], c[1], c[2]};
  float i = float(l.intensity);
  if (ImGui::SliderFloat("intensity", &i, 0.0f, 100.0f, "%.2f", ImGuiSliderFlags_Logarithmic))
    l.intensity = i;
}

}  // namespace

UiRequests drawPanels(ViewState& s, const UiInfo& info) {
  UiRequests req;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(340, 600), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("envlight-view")) {
    ImGui::End();
    return req;
  }

  if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextWrapped("mesh: %s", info.meshName.c_str());
    ImGui::TextDisabled("drop a mesh, a map, a bake or a lights.json on the window");
    std::string env = s.env.path;
    if (ImGui::BeginCombo("environment", std::filesystem::path(env).filename().string().c_str())) {
      for (const std::string& path : info.envmaps) {
        if (ImGui::Selectable(std::filesystem::path(path).filename().string().c_str(),
                              path == s.env.path)) {
          s.env.path = path;
        }
      }
      ImGui::EndCombo();
    }
    modeCombo("mode", s.mode, info.referenceAllowed);
    if (!info.referenceAllowed) ImGui::TextDisabled("reference: static meshes only");
  }

  if (ImGui::CollapsingHeader("Camera")) {
    ImGui::SliderFloat("azimuth##cam", &s.camera.azimuth, -180.0f, 180.0f, "%.1f deg");
    ImGui::SliderFloat("elevation##cam", &s.camera.elevation, -89.0f, 89.0f, "%.1f deg");
    ImGui::SliderFloat("zoom", &s.camera.distanceScale, 0.05f, 20.0f, "%.2f",
                       ImGuiSliderFlags_Logarithmic);
    if (ImGui::Button("frame mesh (F)")) req.frameMesh = true;
    ImGui::SameLine();
    if (ImGui::Button("reset (R)")) req.resetCamera = true;
  }

  if (ImGui::CollapsingHeader("Environment", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SliderFloat("rotation", &s.envRotationDegrees, -180.0f, 180.0f, "%.1f deg");
    ImGui::SliderFloat("intensity##env", &s.envIntensity, 0.0f, 16.0f, "%.3f",
                       ImGuiSliderFlags_Logarithmic);
    int bg = int(s.background);
    if (ImGui::Combo("background", &bg, "map\0SH reconstruction\0black\0"))
      s.background = Background(bg);
    // A bake (--sh, the script's `sh`) decided its order, window and lights itself.
    const bool baked = !s.env.bake.empty();
    if (baked) {
      ImGui::TextWrapped("lighting: the bake %s", s.env.bake.c_str());
      if (info.env && !info.env->bakeSource.empty())
        ImGui::TextDisabled("(baked from %s)", info.env->bakeSource.c_str());
      if (ImGui::Button("project the map here instead")) s.env.bake.clear();
    }
    ImGui::BeginDisabled(baked);
    ImGui::Checkbox("auto (as envlight bake)", &s.env.automatic);
    ImGui::BeginDisabled(s.env.automatic);
    ImGui::SliderInt("SH order", &s.env.order, 0, 8);
    static const std::vector<std::string> windows = {"none", "hann", "lanczos", "gauss", "auto"};
    comboOf("window", s.env.window, windows);
    ImGui::SliderInt("extract lights", &s.env.extractLights, 0, 4);
    ImGui::EndDisabled();
    ImGui::EndDisabled();
    if (info.environmentBusy) ImGui::TextDisabled("building the lighting...");
    if (!baked && s.env.automatic && info.env && !info.env->choice.empty())
      ImGui::TextWrapped("%s", info.env->choice.c_str());
    if (info.env) {
      const EnvironmentModel& m = *info.env;
      ImGui::Text("irradiance error: %.2f%% mean, %.2f%% worst", 100.0 * m.accuracy.meanRelative,
                  100.0 * m.accuracy.maxOfMean);
      ImGui::TextDisabled("(%d normals, against the brute-force integral of the map at <= 128x64)",
                          m.accuracyNormals);
      ImGui::Text("order %d, %zu %s lights, built in %.0f ms", m.settings.order, m.extracted.size(),
                  baked ? "baked" : "extracted", m.buildMs);
    }
  }

  if (ImGui::CollapsingHeader("Lights")) {
    static int addType = 0;
    ImGui::Combo("##type", &addType, "directional\0point\0sphere\0spot\0rect\0");
    ImGui::SameLine();
    if (ImGui::Button("add")) {
      sh::Light l;
      l.type = addType == 0   ? sh::LightType::Directional
               : addType == 1 ? sh::LightType::Point
               : addType == 2 ? sh::LightType::Sphere
                              : sh::LightType::Spot;
      l.intensity = 3.0;
      l.direction = glm::normalize(glm::dvec3(0.3, 1.0, 0.4));
      if (addType == 1 || addType == 3) {
        l.positioned = true;
        l.position = {0.0, 2.0, 1.0};
        l.intensity = 10.0;
      }
      if (addType == 2) l.angularRadius = 0.05;
      if (addType == 3) l.coneAngle = std::numbers::pi / 6.0;
      if (addType == 4) l = defaultRect();
      s.lights.push_back(l);
    }
    int remove = -1;
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
      ImGui::PushID(int(i));
      // (snprintf, not "#" + std::string: GCC 12's -Wrestrict false positive on it.)
      char title[64];
      std::snprintf(title, sizeof title, "#%zu %s", i, sh::lightTypeName(s.lights[i].type).c_str());
      if (ImGui::TreeNode(title)) {
        lightEditor(s.lights[i]);
        if (ImGui::Button("remove")) remove = int(i);
        ImGui::TreePop();
      }
      ImGui::PopID();
    }
    if (remove >= 0) s.lights.erase(s.lights.begin() + remove);
  }

  if (ImGui::CollapsingHeader("Occlusion", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool autoQuality = s.occlusion.autoTolerance > 0.0f;
    if (ImGui::Checkbox("auto (cheapest within a tolerance)", &autoQuality)) {
      s.occlusion.autoTolerance = autoQuality ? 0.02f : 0.0f;
    }
    if (autoQuality) {
      float percent = s.occlusion.autoTolerance * 100.0f;
      if (ImGui::SliderFloat("AO tolerance", &percent, 0.5f, 10.0f, "%.1f %%"))
        s.occlusion.autoTolerance = percent / 100.0f;
      ImGui::TextWrapped("chose %s", info.autoQuality.c_str());
    }
    ImGui::BeginDisabled(autoQuality);
    ImGui::SliderInt("directions", &s.occlusion.directions, 1, 64);
    ImGui::SliderFloat("LOD threshold", &s.occlusion.lod, 0.0f, 1.0f, "%.3f");
    ImGui::EndDisabled();
    static const std::vector<std::string> combines = {"sides", "multiply", "sum", "exp", "bunnell"};
    comboOf("combine", s.occlusion.combine, combines);
    static const std::vector<std::string> trees = {"auto", "uv", "spatial"};
    comboOf("tree", s.occlusion.tree, trees);
    ImGui::Checkbox("ground (catches the shadows)", &s.ground);
    if (info.visibilityBusy) ImGui::TextDisabled("occlusion: computing in the background...");
    if (ImGui::Checkbox("per-frame GPU pipeline", &s.occlusion.pipeline))
      s.occlusion.pipelineAuto = false;
    ImGui::BeginDisabled(!s.occlusion.pipeline);
    ImGui::Checkbox("image-space culling", &s.occlusion.culling);
    ImGui::EndDisabled();
    ImGui::BeginDisabled(s.occlusion.pipeline);
    ImGui::Checkbox("GPU occlusion pass (shadeMesh)", &s.occlusion.gpu);
    ImGui::EndDisabled();
    ImGui::SliderInt("reference rays", &s.occlusion.rays, 1, 256);
    ImGui::SliderFloat("albedo", &s.occlusion.albedo, 0.0f, 1.0f);
    if (info.referenceBusy) {
      // Embree reports no progress: an indeterminate bar with the elapsed time.
      const float t = float(std::fmod(info.referenceSeconds, 2.0) / 2.0);
      char label[64];
      std::snprintf(label, sizeof label, "reference: %.0f s", info.referenceSeconds);
      ImGui::ProgressBar(t, ImVec2(-1, 0), label);
    }
  }

  if (info.keyframes > 0 && ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::Button(s.playing ? "pause" : "play")) s.playing = !s.playing;
    ImGui::SameLine();
    ImGui::Text("%zu frames at %.0f fps", info.keyframes, info.keyframeRate);
    float f = float(s.animationFrame);
    if (ImGui::SliderFloat("frame", &f, 0.0f, float(info.keyframes), "%.2f")) s.animationFrame = f;
    ImGui::SliderFloat("speed", &s.animationSpeed, 0.0f, 4.0f, "%.2fx");
  }

  if (ImGui::CollapsingHeader("Display")) {
    ImGui::TextDisabled("%s", info.ocioSource.c_str());
    if (info.ocio) {
      comboOf("display", s.display.display, info.displays, "(default)");
      comboOf("view", s.display.view, info.views, "(default)");
      comboOf("look", s.display.look, info.looks, "(none)");
      ImGui::TextDisabled("in use: %s / %s", info.resolvedDisplay.display.c_str(),
                          info.resolvedDisplay.view.c_str());
    }
    if (ImGui::SliderFloat("exposure", &s.display.exposureEv, -10.0f, 10.0f, "%.2f EV"))
      s.display.autoExposure = false;
    ImGui::SameLine();
    ImGui::Checkbox("auto##exposure", &s.display.autoExposure);
    ImGui::SliderFloat("gamma", &s.display.gamma, 0.2f, 5.0f, "%.2f");
  }

  if (ImGui::CollapsingHeader("Compare")) {
    int c = int(s.compare);
    if (ImGui::Combo("compare", &c, "off\0split screen\0error map vs reference\0")) {
      if (CompareKind(c) != CompareKind::ErrorMap || info.referenceAllowed)
        s.compare = CompareKind(c);
    }
    if (s.compare == CompareKind::Split) {
      modeCombo("right half", s.compareMode, info.referenceAllowed);
      ImGui::SliderFloat("split", &s.splitPosition, 0.0f, 1.0f);
    }
    if (s.compare == CompareKind::ErrorMap) {
      ImGui::SliderFloat("scale", &s.errorScale, 0.001f, 1.0f, "%.3f",
                         ImGuiSliderFlags_Logarithmic);
    }
  }

  if (ImGui::CollapsingHeader("Output", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::Button("screenshot (P)")) req.screenshot = true;
    if (!info.lastScreenshot.empty()) ImGui::TextWrapped("saved %s", info.lastScreenshot.c_str());
    ImGui::Checkbox("stats (S)", &s.showStats);
    ImGui::SameLine();
    ImGui::Checkbox("help (F1)", &s.showHelp);
    for (std::size_t i = info.messages.size() > 4 ? info.messages.size() - 4 : 0;
         i < info.messages.size(); ++i) {
      ImGui::TextWrapped("%s", info.messages[i].c_str());
    }
  }
  ImGui::End();
  return req;
}

}  // namespace envlight::view
