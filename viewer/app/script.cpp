#include "script.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/occlusion/auto_quality.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/sh/window.h"
#include "polygon_lights.h"
#include "scene_source.h"

namespace envlight::view {

namespace {

double parseNumber(const std::string& text, const std::string& what) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throwUsageError(what, "'" + text + "' is not a number");
  }
  return value;
}

double parseRange(const std::string& text, const std::string& what, double lo, double hi) {
  const double v = parseNumber(text, what);
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << what << " " << text << " is outside [" << lo << ", " << hi << "]";
    throwUsageError(what, s.str());
  }
  return v;
}

int parseInt(const std::string& text, const std::string& what, int lo, int hi) {
  const double v = parseRange(text, what, lo, hi);
  if (v != std::floor(v)) throwUsageError(what, "'" + text + "' is not a whole number");
  return int(v);
}

bool parseOnOff(const std::string& text, const std::string& what) {
  if (text == "on" || text == "1" || text == "true") return true;
  if (text == "off" || text == "0" || text == "false") return false;
  throwUsageError(what, "expected on or off, not '" + text + "'");
}

void expectArgs(const ScriptLine& l, std::size_t lo, std::size_t hi, const char* usage) {
  const std::size_t n = l.words.size() - 1;
  if (n < lo || n > hi) throwUsageError(l.words[0], std::string("usage: ") + usage);
}

glm::dvec3 parseDirection(const std::string& text, const std::string& what) {
  const glm::dvec3 d = parseVector(text, what);
  const double len = glm::length(d);
  if (len < 1e-9) throwUsageError(what, "direction " + text + " has zero length");
  return d / len;
}

glm::dvec3 parseColour(const std::string& text, const std::string& what) {
  const glm::dvec3 c = parseVector(text, what);
  if (c.r < 0 || c.g < 0 || c.b < 0) throwUsageError(what, "colour " + text + " is negative");
  return c;
}

// key=value fields of `light` and `light-edit` applied to `light`.
void applyLightFields(const ScriptLine& l, std::size_t first, sh::Light& light) {
  for (std::size_t i = first; i < l.words.size(); ++i) {
    const std::string& w = l.words[i];
    const auto eq = w.find('=');
    if (eq == std::string::npos) throwUsageError("light", "expected key=value, not '" + w + "'");
    const std::string key = w.substr(0, eq), value = w.substr(eq + 1);
    if (key == "dir") {
      const glm::dvec3 d = parseDirection(value, "dir");
      if (light.type == sh::LightType::Spot) {
        light.spotAxis = d;
      } else {
        light.direction = d;
        if (light.rect) light.positioned = false;  // a rect on the sky, centred on d
      }
    } else if ((key == "u" || key == "v") && light.rect) {
      light.rectAxes[key == "u" ? 0 : 1] = parseVector(value, key);
    } else if (key == "pos" && light.type == sh::LightType::Polygon && !light.rect) {
      if (!light.positioned) throwUsageError("light", "a distant polygon has no position");
      placePolygon(light, parseVector(value, "pos"));  // moved, centre to pos
    } else if (key == "pos") {
      light.position = parseVector(value, "pos");
      light.positioned = true;
    } else if (key == "color" || key == "colour") {
      light.color = parseColour(value, key);
    } else if (key == "intensity") {
      light.intensity = parseRange(value, "intensity", 0.0, 1e9);
    } else if (key == "radius") {
      light.radius = parseRange(value, "radius", 0.0, 1e6);
    } else if (key == "angle") {
      // Distant sphere: angular radius; spot: cone half angle (degrees).
      const double a = parseRange(value, "angle", 0.0, 90.0) * std::numbers::pi / 180.0;
      if (light.type == sh::LightType::Spot)
        light.coneAngle = a;
      else
        light.angularRadius = a;
    } else if (key == "name") {
      light.name = value;
    } else {
      throwUsageError("light",
                      "unknown field '" + key +
                          "' (dir, pos, color, intensity, radius, angle, name; rect: u, v)");
    }
  }
  if (light.rect) {
    // A rect's corners from its centre and half axes (a distant one's centre a direction).
    if (!(glm::length(glm::cross(light.rectAxes[0], light.rectAxes[1])) > 0.0))
      throwUsageError("light", "a rect light needs half axes u and v that are not parallel");
    placePolygon(light, light.positioned ? light.position : light.direction);
  }
  if (light.type == sh::LightType::Directional) light.positioned = false;
  if ((light.type == sh::LightType::Point || light.type == sh::LightType::Spot) &&
      !light.positioned) {
    throwUsageError("light", lightTypeName(light.type) + " light needs pos=x,y,z");
  }
}

sh::Light newLight(const std::string& type) {
  sh::Light light;
  if (type == "directional") {
    light.type = sh::LightType::Directional;
  } else if (type == "point") {
    light.type = sh::LightType::Point;
    light.positioned = true;
    light.position = glm::dvec3(0.0, 2.0, 1.0);
  } else if (type == "sphere") {
    light.type = sh::LightType::Sphere;
    light.angularRadius = 0.05;
  } else if (type == "spot") {
    light.type = sh::LightType::Spot;
    light.positioned = true;
    light.position = glm::dvec3(0.0, 3.0, 0.0);
    light.coneAngle = std::numbers::pi / 6.0;
  } else if (type == "rect") {
    light = defaultRect();
  } else {
    throwUsageError("light",
                    "unknown light type '" + type + "' (directional, point, sphere, spot, rect)");
  }
  return light;
}

}  // namespace

glm::dvec3 parseVector(const std::string& text, const std::string& what) {
  glm::dvec3 v(0.0);
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos))
      throwUsageError(what, "expected x,y,z, not '" + text + "'");
    v[i] = parseNumber(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), what);
    start = comma + 1;
  }
  return v;
}

ScriptAction applyCommand(const ScriptLine& l, ViewState& s) {
  const std::string& c = l.words.at(0);
  auto arg = [&](std::size_t i) -> const std::string& { return l.words.at(i); };
  ScriptAction action;
  if (c == "mode") {
    expectArgs(l, 1, 1, "mode none|ao|aniso|reference");
    s.mode = parseViewMode(arg(1));
  } else if (c == "env") {
    expectArgs(l, 1, 1, "env PATH|NAME (a bundled map: city, furnace, park, sky, studio)");
    s.env.path = resolveEnvironmentArgument(arg(1));
  } else if (c == "mesh") {
    expectArgs(l, 1, 1, "mesh PATH|torus|shapes|twisting-torus");
    s.meshPath = arg(1);
  } else if (c == "env-rotate") {
    expectArgs(l, 1, 1, "env-rotate DEGREES");
    s.envRotationDegrees =
        float(std::remainder(parseRange(arg(1), "env-rotate", -1e6, 1e6), 360.0));
  } else if (c == "exposure") {
    expectArgs(l, 1, 1, "exposure EV|auto  (auto: the lit mesh's log-average at mid-grey)");
    s.display.autoExposure = arg(1) == "auto";
    if (!s.display.autoExposure)
      s.display.exposureEv = float(parseRange(arg(1), "exposure", -64, 64));
  } else if (c == "ground") {
    expectArgs(l, 1, 1, "ground on|off  (a plane under the mesh that catches its shadows)");
    s.ground = parseOnOff(arg(1), "ground");
  } else if (c == "gamma") {
    expectArgs(l, 1, 1, "gamma G");
    s.display.gamma = float(parseRange(arg(1), "gamma", 0.1, 10));
  } else if (c == "display" || c == "view" || c == "look") {
    // OCIO names may hold blanks ("Standard (sRGB)"): the rest of the line is the name.
    expectArgs(l, 1, 64,
               "display NAME | view NAME | look NAME|none (OCIO names; checked when applied)");
    std::string name = arg(1);
    for (std::size_t i = 2; i < l.words.size(); ++i) name += " " + l.words[i];
    std::string& field = c == "display" ? s.display.display
                         : c == "view"  ? s.display.view
                                        : s.display.look;
    field = (c == "look" && name == "none") ? "" : name;
  } else if (c == "intensity") {
    expectArgs(l, 1, 1, "intensity X");
    s.envIntensity = float(parseRange(arg(1), "intensity", 0, 1e6));
  } else if (c == "background") {
    expectArgs(l, 1, 1, "background map|sh|black");
    s.background = parseBackground(arg(1));
  } else if (c == "order") {
    expectArgs(l, 1, 1, "order N|auto (0..8; auto: the bake's choice of order, window, lights)");
    s.env.automatic = arg(1) == "auto";
    if (!s.env.automatic) s.env.order = parseInt(arg(1), "order", 0, 8);
  } else if (c == "window") {
    expectArgs(l, 1, 1, "window none|hann|lanczos|gauss|auto");
    sh::parseWindowKind(arg(1));
    s.env.window = arg(1);
    s.env.automatic = false;  // a window by hand: the panel's settings, not the bake's
  } else if (c == "extract") {
    expectArgs(l, 1, 1, "extract N (0..4)");
    s.env.extractLights = parseInt(arg(1), "extract", 0, 4);
    s.env.automatic = false;
  } else if (c == "sh") {
    expectArgs(l, 1, 1,
               "sh DIR|sh.json|none (a bake's lighting instead of order, window, extract)");
    s.env.bake = arg(1) == "none" ? "" : checkBake(arg(1)).path;
  } else if (c == "lights") {
    expectArgs(l, 1, 1, "lights lights.json (its lights replace the user lights)");
    s.lights = loadLightsFile(arg(1));
  } else if (c == "light") {
    expectArgs(l, 1, 64,
               "light directional|point|sphere|spot|rect key=value... (dir, pos, color, "
               "intensity, radius, angle; rect: u, v, its half axes)");
    sh::Light light = newLight(arg(1));
    applyLightFields(l, 2, light);
    s.lights.push_back(light);
  } else if (c == "light-edit") {
    expectArgs(l, 2, 64, "light-edit INDEX key=value...");
    const int k = parseInt(arg(1), "light-edit", 0, int(s.lights.size()) - 1);
    applyLightFields(l, 2, s.lights[std::size_t(k)]);
  } else if (c == "light-remove") {
    expectArgs(l, 1, 1, "light-remove INDEX");
    const int k = parseInt(arg(1), "light-remove", 0, int(s.lights.size()) - 1);
    s.lights.erase(s.lights.begin() + k);
  } else if (c == "light-clear") {
    expectArgs(l, 0, 0, "light-clear");
    s.lights.clear();
  } else if (c == "dirs") {
    expectArgs(l, 1, 1, "dirs N (1..256)");
    s.occlusion.directions = parseInt(arg(1), "dirs", 1, 256);
  } else if (c == "lod") {
    expectArgs(l, 1, 1, "lod T (0..4)");
    s.occlusion.lod = float(parseRange(arg(1), "lod", 0, 4));
  } else if (c == "quality") {
    expectArgs(l, 1, 1, "quality TOLERANCE|off (e.g. 2%)");
    s.occlusion.autoTolerance =
        arg(1) == "off" ? 0.0f : float(parseQualityTolerance(arg(1), "quality"));
  } else if (c == "combine") {
    expectArgs(l, 1, 1, "combine sides|multiply|sum|exp|bunnell");
    parseCombineMode(arg(1));
    s.occlusion.combine = arg(1);
  } else if (c == "tree") {
    expectArgs(l, 1, 1, "tree auto|uv|spatial");
    if (arg(1) != "auto" && arg(1) != "uv" && arg(1) != "spatial") {
      throwUsageError("tree", "unknown tree '" + arg(1) + "' (auto, uv, spatial)");
    }
    s.occlusion.tree = arg(1);
  } else if (c == "culling") {
    expectArgs(l, 1, 1, "culling on|off");
    s.occlusion.culling = parseOnOff(arg(1), "culling");
  } else if (c == "pipeline") {
    expectArgs(l, 1, 1,
               "pipeline on|off|auto  (the per-frame GPU pipeline; auto: on a hardware GPU)");
    s.occlusion.pipelineAuto = arg(1) == "auto";
    if (!s.occlusion.pipelineAuto) s.occlusion.pipeline = parseOnOff(arg(1), "pipeline");
  } else if (c == "backend") {
    expectArgs(l, 1, 1, "backend cpu|gpu");
    if (arg(1) != "cpu" && arg(1) != "gpu")
      throwUsageError("backend", "expected cpu or gpu, not '" + arg(1) + "'");
    s.occlusion.gpu = arg(1) == "gpu";
  } else if (c == "rays") {
    expectArgs(l, 1, 1, "rays N (1..4096)");
    s.occlusion.rays = parseInt(arg(1), "rays", 1, 4096);
  } else if (c == "albedo") {
    expectArgs(l, 1, 1, "albedo A (0..1)");
    s.occlusion.albedo = float(parseRange(arg(1), "albedo", 0, 1));
  } else if (c == "camera") {
    expectArgs(l, 1, 3, "camera orbit AZ EL | zoom F | pan X Y | frame | reset");
    const std::string& sub = arg(1);
    if (sub == "orbit" && l.words.size() == 4) {
      s.camera.azimuth = float(parseRange(arg(2), "camera orbit", -1e6, 1e6));
      s.camera.elevation = float(parseRange(arg(3), "camera orbit", -89, 89));
    } else if (sub == "zoom" && l.words.size() == 3) {
      s.camera.distanceScale = float(parseRange(arg(2), "camera zoom", 0.05, 20));
    } else if (sub == "pan" && l.words.size() == 4) {
      s.camera.panX = float(parseRange(arg(2), "camera pan", -100, 100));
      s.camera.panY = float(parseRange(arg(3), "camera pan", -100, 100));
    } else if (sub == "frame" && l.words.size() == 2) {
      s.camera.distanceScale = 1.0f;
      s.camera.panX = s.camera.panY = 0.0f;
    } else if (sub == "reset" && l.words.size() == 2) {
      s.camera = OrbitPose{};
    } else {
      throwUsageError("camera", "usage: camera orbit AZ EL | zoom F | pan X Y | frame | reset");
    }
  } else if (c == "split") {
    expectArgs(l, 1, 2, "split MODE [POSITION 0..1]  (the current mode left, MODE right)");
    s.compare = CompareKind::Split;
    s.compareMode = parseViewMode(arg(1));
    if (l.words.size() == 3) s.splitPosition = float(parseRange(arg(2), "split", 0, 1));
  } else if (c == "error-map") {
    expectArgs(l, 0, 1, "error-map [SCALE]  (the current mode against the reference)");
    s.compare = CompareKind::ErrorMap;
    if (l.words.size() == 2) s.errorScale = float(parseRange(arg(1), "error-map", 1e-6, 100));
  } else if (c == "compare") {
    expectArgs(l, 1, 1, "compare off");
    if (arg(1) != "off")
      throwUsageError("compare", "use split MODE or error-map to compare; compare off ends it");
    s.compare = CompareKind::Off;
  } else if (c == "play" || c == "pause") {
    expectArgs(l, 0, 0, "play | pause");
    s.playing = c == "play";
  } else if (c == "frame") {
    expectArgs(l, 1, 1, "frame K (keyframe, fractions blend)");
    s.animationFrame = parseRange(arg(1), "frame", 0, 1e6);
  } else if (c == "speed") {
    expectArgs(l, 1, 1, "speed S (0..16)");
    s.animationSpeed = float(parseRange(arg(1), "speed", 0, 16));
  } else if (c == "ui" || c == "stats" || c == "help") {
    expectArgs(l, 1, 1, "ui on|off | stats on|off | help on|off");
    bool& flag = c == "ui" ? s.showUi : c == "stats" ? s.showStats : s.showHelp;
    flag = parseOnOff(arg(1), c);
  } else if (c == "frames") {
    expectArgs(l, 1, 1, "frames N");
    action = {ScriptAction::Frames, parseInt(arg(1), "frames", 1, 100000), 0, ""};
  } else if (c == "screenshot") {
    expectArgs(l, 1, 1, "screenshot PATH.png (an .exr beside it holds the scene-linear image)");
    action = {ScriptAction::Screenshot, 0, 0, arg(1)};
  } else if (c == "window-shot") {
    expectArgs(l, 1, 1,
               "window-shot PATH.png  (the next frame as the window shows it, UI included)");
    action = {ScriptAction::WindowShot, 0, 0, arg(1)};
  } else if (c == "resize") {
    expectArgs(l, 2, 2, "resize W H");
    action = {ScriptAction::Resize, parseInt(arg(1), "resize", 1, 8192),
              parseInt(arg(2), "resize", 1, 8192), ""};
  } else if (c == "wait") {
    expectArgs(l, 0, 0, "wait");
    action.kind = ScriptAction::Wait;
  } else if (c == "print-stats") {
    expectArgs(l, 0, 0, "print-stats");
    action.kind = ScriptAction::PrintStats;
  } else if (c == "quit") {
    expectArgs(l, 0, 0, "quit");
    action.kind = ScriptAction::Quit;
  } else {
    throwUsageError(c, "unknown command '" + c + "' (see envlight-view --help-script)");
  }
  return action;
}

std::vector<ScriptLine> loadScript(const std::string& path, const ViewState& initial) {
  std::ifstream in(path);
  if (!in) throwInputError(path, "cannot read the script");
  std::vector<ScriptLine> lines;
  std::string text;
  int number = 0;
  ViewState dryRun = initial;
  while (std::getline(in, text)) {
    ++number;
    if (const auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
    std::istringstream words(text);
    ScriptLine line{path, number, {}};
    for (std::string w; words >> w;) line.words.push_back(w);
    if (line.words.empty()) continue;
    try {
      applyCommand(line, dryRun);
    } catch (const Error& e) {
      throwInputError(line.location(), e.what());
    }
    lines.push_back(std::move(line));
  }
  if (in.bad()) throwInputError(path, "read failed");
  return lines;
}

const std::vector<std::string>& scriptCommandHelp() {
  static const std::vector<std::string> help = {
      "mode none|ao|aniso|reference",
      "env PATH|NAME",
      "mesh PATH|torus|shapes|twisting-torus",
      "env-rotate DEGREES",
      "exposure EV|auto",
      "ground on|off",
      "gamma G",
      "display NAME",
      "view NAME",
      "look NAME|none",
      "intensity X",
      "background map|sh|black",
      "order N|auto",
      "window none|hann|lanczos|gauss|auto",
      "extract N",
      "sh DIR|sh.json|none",
      "lights lights.json",
      "light directional|point|sphere|spot|rect dir=X,Y,Z pos=X,Y,Z color=R,G,B intensity=I "
      "radius=R angle=DEG u=X,Y,Z v=X,Y,Z (a rect's half axes: it lights the side u x v points "
      "to)",
      "light-edit INDEX key=value...",
      "light-remove INDEX",
      "light-clear",
      "dirs N",
      "lod T",
      "quality TOL|off",
      "combine sides|multiply|sum|exp|bunnell",
      "tree auto|uv|spatial",
      "culling on|off",
      "pipeline on|off|auto",
      "backend cpu|gpu",
      "rays N",
      "albedo A",
      "camera orbit AZ EL | camera zoom F | camera pan X Y | camera frame | camera reset",
      "split MODE [POSITION]",
      "error-map [SCALE]",
      "compare off",
      "play",
      "pause",
      "frame K",
      "speed S",
      "ui on|off",
      "stats on|off",
      "help on|off",
      "frames N",
      "screenshot PATH.png (waits for background work)",
      "window-shot PATH.png",
      "resize W H",
      "wait (until background work is done)",
      "print-stats",
      "quit"};
  return help;
}

}  // namespace envlight::view
