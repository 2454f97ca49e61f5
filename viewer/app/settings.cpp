#include "settings.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "envlight/core/error.h"
#include "envlight/occlusion/light_cone.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/sh/window.h"

namespace envlight::view {

namespace fs = std::filesystem;
using nlohmann::json;

std::string settingsPath() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return std::string(xdg) + "/envlight/view.json";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.config/envlight/view.json";
  return {};
}

namespace {

// Floats as the shortest decimal that reads back to the same float ("0.8", not
// "0.800000011920929"): the file is for people too.
double tidy(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", double(v));
  return std::strtod(text, nullptr);
}

json vec(const glm::dvec3& v) {
  return json::array({v.x, v.y, v.z});
}
glm::dvec3 vec(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

json lightToJson(const sh::Light& l) {
  json j = {{"type", sh::lightTypeName(l.type)}, {"color", vec(l.color)},
            {"intensity", l.intensity},          {"direction", vec(l.direction)},
            {"angular_radius", l.angularRadius}, {"positioned", l.positioned},
            {"position", vec(l.position)},       {"radius", l.radius},
            {"spot_axis", vec(l.spotAxis)},      {"cone_angle", l.coneAngle}};
  if (l.type == sh::LightType::Polygon) {
    json corners = json::array();
    for (const glm::dvec3& v : l.vertices) corners.push_back(vec(v));
    j["vertices"] = corners;
    j["rect"] = l.rect;
    j["rect_axes"] = json::array({vec(l.rectAxes[0]), vec(l.rectAxes[1])});
  }
  return j;
}

sh::Light lightFromJson(const json& j) {
  sh::Light l;
  const std::string type = j.at("type").get<std::string>();
  if (type == "directional")
    l.type = sh::LightType::Directional;
  else if (type == "sphere")
    l.type = sh::LightType::Sphere;
  else if (type == "point")
    l.type = sh::LightType::Point;
  else if (type == "spot")
    l.type = sh::LightType::Spot;
  else if (type == "polygon")
    l.type = sh::LightType::Polygon;
  else
    throw std::runtime_error("unknown light type " + type);
  l.color = vec(j.at("color"));
  l.intensity = j.at("intensity").get<double>();
  l.direction = vec(j.at("direction"));
  l.angularRadius = j.at("angular_radius").get<double>();
  l.positioned = j.at("positioned").get<bool>();
  l.position = vec(j.at("position"));
  l.radius = j.at("radius").get<double>();
  l.spotAxis = vec(j.at("spot_axis"));
  l.coneAngle = j.at("cone_angle").get<double>();
  if (l.type == sh::LightType::Polygon) {
    for (const json& v : j.at("vertices")) l.vertices.push_back(vec(v));
    if (l.vertices.size() < 3) throw std::runtime_error("a polygon light needs 3 corners or more");
    // The viewer's GPU pipeline packs at most kGpuPolygonCorners (light_cone.h).
    if (const std::string limit = gpuLightLimit(l); !limit.empty()) throw std::runtime_error(limit);
    l.rect = j.at("rect").get<bool>();
    for (int a = 0; a < 2; ++a) l.rectAxes[a] = vec(j.at("rect_axes").at(a));
  }
  return l;
}

// Reads one field if present; a wrong type or value is a warning, not a failure.
template <typename T, typename F>
void field(const json& j, const char* key, std::vector<std::string>& warnings,
           const std::string& path, F&& apply) {
  if (!j.contains(key)) return;
  try {
    apply(j.at(key).get<T>());
  } catch (const std::exception& e) {
    warnings.push_back(path + ": setting '" + key + "' ignored: " + e.what());
  }
}

}  // namespace

void loadSettings(const std::string& path, ViewState& s, std::vector<std::string>& warnings) {
  std::error_code ec;
  if (path.empty() || !fs::exists(path, ec)) return;
  std::ifstream in(path);
  json j;
  try {
    j = json::parse(in);
    if (!j.is_object()) throw std::runtime_error("not a JSON object");
  } catch (const std::exception& e) {
    warnings.push_back(path + ": settings not read (" + std::string(e.what()) +
                       "); using the defaults");
    return;
  }
  field<std::string>(j, "mode", warnings, path,
                     [&](const std::string& v) { s.mode = parseViewMode(v); });
  field<float>(j, "env_rotation", warnings, path, [&](float v) { s.envRotationDegrees = v; });
  field<float>(j, "env_intensity", warnings, path,
               [&](float v) { s.envIntensity = std::max(v, 0.0f); });
  field<std::string>(j, "background", warnings, path,
                     [&](const std::string& v) { s.background = parseBackground(v); });
  field<int>(j, "order", warnings, path, [&](int v) { s.env.order = std::clamp(v, 0, 8); });
  field<std::string>(j, "window", warnings, path, [&](const std::string& v) {
    sh::parseWindowKind(v);
    s.env.window = v;
  });
  field<int>(j, "extract_lights", warnings, path,
             [&](int v) { s.env.extractLights = std::clamp(v, 0, 4); });
  field<bool>(j, "lighting_auto", warnings, path, [&](bool v) { s.env.automatic = v; });
  field<int>(j, "directions", warnings, path,
             [&](int v) { s.occlusion.directions = std::clamp(v, 1, 256); });
  field<float>(j, "lod", warnings, path,
               [&](float v) { s.occlusion.lod = std::clamp(v, 0.0f, 4.0f); });
  field<float>(j, "auto_tolerance", warnings, path,
               [&](float v) { s.occlusion.autoTolerance = v > 0.0f && v < 1.0f ? v : 0.0f; });
  field<std::string>(j, "combine", warnings, path, [&](const std::string& v) {
    parseCombineMode(v);
    s.occlusion.combine = v;
  });
  field<std::string>(j, "tree", warnings, path, [&](const std::string& v) {
    if (v != "auto" && v != "uv" && v != "spatial") throw std::runtime_error("unknown tree " + v);
    s.occlusion.tree = v;
  });
  field<bool>(j, "culling", warnings, path, [&](bool v) { s.occlusion.culling = v; });
  field<bool>(j, "gpu", warnings, path, [&](bool v) { s.occlusion.gpu = v; });
  field<bool>(j, "pipeline", warnings, path, [&](bool v) { s.occlusion.pipeline = v; });
  field<bool>(j, "pipeline_auto", warnings, path, [&](bool v) { s.occlusion.pipelineAuto = v; });
  field<int>(j, "rays", warnings, path, [&](int v) { s.occlusion.rays = std::clamp(v, 1, 4096); });
  field<float>(j, "albedo", warnings, path,
               [&](float v) { s.occlusion.albedo = std::clamp(v, 0.0f, 1.0f); });
  field<std::string>(j, "display", warnings, path,
                     [&](const std::string& v) { s.display.display = v; });
  field<std::string>(j, "view", warnings, path, [&](const std::string& v) { s.display.view = v; });
  field<std::string>(j, "look", warnings, path, [&](const std::string& v) { s.display.look = v; });
  field<float>(j, "exposure", warnings, path,
               [&](float v) { s.display.exposureEv = std::clamp(v, -64.0f, 64.0f); });
  field<float>(j, "gamma", warnings, path,
               [&](float v) { s.display.gamma = std::clamp(v, 0.1f, 10.0f); });
  field<bool>(j, "auto_exposure", warnings, path, [&](bool v) { s.display.autoExposure = v; });
  field<bool>(j, "ground", warnings, path, [&](bool v) { s.ground = v; });
  field<float>(j, "animation_speed", warnings, path,
               [&](float v) { s.animationSpeed = std::clamp(v, 0.0f, 16.0f); });
  field<float>(j, "error_scale", warnings, path,
               [&](float v) { s.errorScale = std::clamp(v, 1e-6f, 100.0f); });
  field<bool>(j, "show_ui", warnings, path, [&](bool v) { s.showUi = v; });
  field<bool>(j, "show_stats", warnings, path, [&](bool v) { s.showStats = v; });
  field<json>(j, "camera", warnings, path, [&](const json& c) {
    OrbitPose p;
    p.azimuth = c.at("azimuth").get<float>();
    p.elevation = std::clamp(c.at("elevation").get<float>(), -89.0f, 89.0f);
    p.distanceScale = std::clamp(c.at("distance_scale").get<float>(), 0.05f, 20.0f);
    p.panX = c.at("pan_x").get<float>();
    p.panY = c.at("pan_y").get<float>();
    s.camera = p;
  });
  field<json>(j, "lights", warnings, path, [&](const json& arr) {
    std::vector<sh::Light> lights;
    for (const json& l : arr) lights.push_back(lightFromJson(l));
    s.lights = std::move(lights);
  });
}

void saveSettings(const std::string& path, const ViewState& s) {
  json lights = json::array();
  for (const sh::Light& l : s.lights) lights.push_back(lightToJson(l));
  const json j = {{"mode", viewModeName(s.mode)},
                  {"env_rotation", tidy(s.envRotationDegrees)},
                  {"env_intensity", tidy(s.envIntensity)},
                  {"background", backgroundName(s.background)},
                  {"order", s.env.order},
                  {"window", s.env.window},
                  {"extract_lights", s.env.extractLights},
                  {"lighting_auto", s.env.automatic},
                  {"directions", s.occlusion.directions},
                  {"lod", tidy(s.occlusion.lod)},
                  {"auto_tolerance", tidy(s.occlusion.autoTolerance)},
                  {"combine", s.occlusion.combine},
                  {"tree", s.occlusion.tree},
                  {"culling", s.occlusion.culling},
                  {"gpu", s.occlusion.gpu},
                  {"pipeline", s.occlusion.pipeline},
                  {"pipeline_auto", s.occlusion.pipelineAuto},
                  {"rays", s.occlusion.rays},
                  {"albedo", tidy(s.occlusion.albedo)},
                  {"display", s.display.display},
                  {"view", s.display.view},
                  {"look", s.display.look},
                  {"exposure", tidy(s.display.exposureEv)},
                  {"gamma", tidy(s.display.gamma)},
                  {"auto_exposure", s.display.autoExposure},
                  {"ground", s.ground},
                  {"animation_speed", tidy(s.animationSpeed)},
                  {"error_scale", tidy(s.errorScale)},
                  {"show_ui", s.showUi},
                  {"show_stats", s.showStats},
                  {"camera",
                   {{"azimuth", tidy(s.camera.azimuth)},
                    {"elevation", tidy(s.camera.elevation)},
                    {"distance_scale", tidy(s.camera.distanceScale)},
                    {"pan_x", tidy(s.camera.panX)},
                    {"pan_y", tidy(s.camera.panY)}}},
                  {"lights", lights}};
  const fs::path target(path);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  const fs::path temp = target.string() + ".tmp";
  {
    std::ofstream out(temp);
    out << j.dump(2) << "\n";
    if (!out) throwRuntimeError(temp.string(), "cannot write the settings");
  }
  fs::rename(temp, target, ec);
  if (ec) throwRuntimeError(path, "cannot save the settings: " + ec.message());
}

}  // namespace envlight::view
