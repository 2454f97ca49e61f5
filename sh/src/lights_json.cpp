// lights.json: parsing with errors that name the file, the field and (for syntax) the line.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstring>
#include <set>
#include <vector>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/sh/lights.h"
#include "lights_json_internal.h"

namespace envlight::sh {

namespace {

using Json = nlohmann::json;

class Reader {
 public:
  Reader(std::string source, const detail::JsonLines* lines) : source_(std::move(source)), lines_(lines) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throwInputError(source_, detail::fieldMessage(lines_, field, what));
  }

  double number(const Json& j, const std::string& field, double lo, double hi) const {
    if (!j.is_number()) fail(field, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail(field, "must be in [" + format(lo) + ", " + format(hi) + "], got " + format(v));
    }
    return v;
  }

  glm::dvec3 vec3(const Json& j, const std::string& field, double lo, double hi) const {
    if (!j.is_array() || j.size() != 3) fail(field, "must be an array of 3 numbers");
    return {number(j[0], field + "[0]", lo, hi), number(j[1], field + "[1]", lo, hi),
            number(j[2], field + "[2]", lo, hi)};
  }

  glm::dvec3 direction(const Json& j, const std::string& field) const {
    const glm::dvec3 d = vec3(j, field, -1e30, 1e30);
    const double len = glm::length(d);
    if (!(len > 1e-12) || !std::isfinite(len)) fail(field, "must be a non-zero direction");
    return d / len;
  }

 private:
  static std::string format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  std::string source_;
  const detail::JsonLines* lines_;
};

constexpr double kHuge = 1e30;  // bound on positions and powers: finite and sane
constexpr double kDeg = std::numbers::pi / 180.0;

Light parseLight(const Json& j, const std::string& at, const Reader& r) {
  if (!j.is_object()) r.fail(at, "must be an object");
  if (!j.contains("type")) r.fail(at + ".type", "is missing");
  if (!j["type"].is_string()) r.fail(at + ".type", "must be a string");
  const std::string type = j["type"].get<std::string>();
  Light light;
  std::set<std::string> allowed = {"type", "color", "intensity", "name"};
  auto need = [&](const char* key) -> const Json& {
    if (!j.contains(key)) r.fail(at + "." + key, "is missing (needed by a " + type + " light)");
    return j[key];
  };
  if (type == "directional") {
    light.type = LightType::Directional;
    light.direction = r.direction(need("direction"), at + ".direction");
    allowed.insert("direction");
  } else if (type == "sphere") {
    light.type = LightType::Sphere;
    if (j.contains("position")) {
      light.positioned = true;
      light.position = r.vec3(j["position"], at + ".position", -kHuge, kHuge);
      light.radius = r.number(need("radius"), at + ".radius", 0.0, kHuge);
      if (light.radius <= 0.0) r.fail(at + ".radius", "must be > 0 (use a point light for radius 0)");
      allowed.insert({"position", "radius"});
    } else {
      light.direction = r.direction(need("direction"), at + ".direction");
      light.angularRadius = r.number(need("angular_radius_deg"), at + ".angular_radius_deg", 0.0, 90.0) * kDeg;
      if (light.angularRadius <= 0.0) r.fail(at + ".angular_radius_deg", "must be > 0 (use a directional light)");
      allowed.insert({"direction", "angular_radius_deg"});
    }
  } else if (type == "point" || type == "spot") {
    light.type = type == "point" ? LightType::Point : LightType::Spot;
    light.positioned = true;
    light.position = r.vec3(need("position"), at + ".position", -kHuge, kHuge);
    allowed.insert("position");
    if (light.type == LightType::Spot) {
      light.spotAxis = r.direction(need("direction"), at + ".direction");
      light.coneAngle = r.number(need("cone_angle_deg"), at + ".cone_angle_deg", 0.0, 180.0) * kDeg;
      if (light.coneAngle <= 0.0) r.fail(at + ".cone_angle_deg", "must be > 0");
      allowed.insert({"direction", "cone_angle_deg"});
    }
  } else if (type == "hemisphere") {
    light.type = LightType::Hemisphere;
    if (j.contains("up")) light.up = r.direction(j["up"], at + ".up");
    if (j.contains("ground")) light.ground = r.vec3(j["ground"], at + ".ground", 0.0, kHuge);
    allowed.insert({"up", "ground"});
  } else {
    r.fail(at + ".type", "unknown light type '" + type + "' (directional, sphere, point, spot, hemisphere)");
  }
  if (j.contains("color")) light.color = r.vec3(j["color"], at + ".color", 0.0, kHuge);
  if (j.contains("intensity")) light.intensity = r.number(j["intensity"], at + ".intensity", 0.0, kHuge);
  if (j.contains("name")) {
    if (!j["name"].is_string()) r.fail(at + ".name", "must be a string");
    light.name = j["name"].get<std::string>();
  }
  for (const auto& [key, value] : j.items()) {
    if (!allowed.count(key)) r.fail(at + "." + key, "is not a field of a " + type + " light");
  }
  return light;
}

}  // namespace

namespace detail {

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
  auto lineAt = [&](std::size_t byte) {
    const std::size_t upto = std::min<std::size_t>(byte, text.size());
    return std::to_string(1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(upto), '\n'));
  };
  // nlohmann::json stops at a NUL byte as at the end of the text: what follows it would
  // be silently ignored.
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    throwInputError(source, "line " + lineAt(nul) + ": malformed JSON (a NUL byte at offset " + std::to_string(nul) + ")");
  }
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.byte is the offset of the error: turn it into a line number for the message.
    throwInputError(source, "line " + lineAt(e.byte) + ": malformed JSON (" + e.what() + ")");
  } catch (const Json::exception& e) {
    // A number too large for a double (1e999) is out_of_range, with no offset: the
    // message quotes the token, so find it for the line.
    const std::string what = e.what();
    const std::size_t open = what.find('\''), close = what.rfind('\'');
    const std::size_t at = open < close ? text.find(what.substr(open + 1, close - open - 1)) : std::string::npos;
    throwInputError(source, (at == std::string::npos ? "" : "line " + lineAt(at) + ": ") + "invalid JSON (" + what + ")");
  }
}

JsonLines::JsonLines(const std::string& text) {
  // A scan of text that nlohmann::json has already accepted: track the container path,
  // note the line where each value starts.
  struct Frame {
    bool object;
    std::string key;
    int index;
  };
  std::vector<Frame> stack;
  bool expectKey = false;
  int line = 1;
  auto pointer = [&] {
    std::string p;
    for (const Frame& f : stack) p += "/" + (f.object ? f.key : std::to_string(f.index));
    return p;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == ',') {
      if (!stack.empty() && !stack.back().object) ++stack.back().index;
      expectKey = !stack.empty() && stack.back().object;
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
    } else if (c == '"') {
      std::string s;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < text.size()) ++i;
        s += text[i];
      }
      if (expectKey && !stack.empty()) {  // (checks cost nothing and keep odd text safe)
        stack.back().key = s;
        expectKey = false;
      } else {
        lines_.emplace(pointer(), line);
      }
    } else if (c == '{' || c == '[' || c == '-' || c == 't' || c == 'f' || c == 'n' || (c >= '0' && c <= '9')) {
      lines_.emplace(pointer(), line);
      if (c == '{' || c == '[') {
        stack.push_back({c == '{', "", 0});
        expectKey = c == '{';
      } else {
        while (i + 1 < text.size() && std::strchr(",]} \t\r\n", text[i + 1]) == nullptr) ++i;
      }
    }
  }
}

int JsonLines::lineOf(const std::string& field) const {
  std::string p = "/";
  for (char c : field) {
    if (c == '[' || c == '.') p += '/';
    else if (c != ']') p += c;
  }
  for (;;) {
    if (const auto it = lines_.find(p == "/" ? "" : p); it != lines_.end()) return it->second;
    if (p.empty() || p == "/") return 0;
    p.resize(p.rfind('/'));
  }
}

std::string fieldMessage(const JsonLines* lines, const std::string& field, const std::string& what) {
  const int line = lines ? lines->lineOf(field) : 0;
  return (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + "field '" + field + "': " + what;
}

Light lightFromJson(const nlohmann::json& j, const std::string& at, const std::string& source,
                    const JsonLines* lines) {
  return parseLight(j, at, Reader(source, lines));
}

nlohmann::json lightToJson(const Light& light) {
  auto v = [](const glm::dvec3& x) { return Json::array({x.x, x.y, x.z}); };
  Json j = {{"type", lightTypeName(light.type)}, {"color", v(light.color)}, {"intensity", light.intensity}};
  if (!light.name.empty()) j["name"] = light.name;
  switch (light.type) {
    case LightType::Directional: j["direction"] = v(light.direction); break;
    case LightType::Sphere:
      if (light.positioned) {
        j["position"] = v(light.position);
        j["radius"] = light.radius;
      } else {
        j["direction"] = v(light.direction);
        j["angular_radius_deg"] = light.angularRadius / kDeg;
      }
      break;
    case LightType::Point: j["position"] = v(light.position); break;
    case LightType::Spot:
      j["position"] = v(light.position);
      j["direction"] = v(light.spotAxis);
      j["cone_angle_deg"] = light.coneAngle / kDeg;
      break;
    case LightType::Hemisphere:
      j["up"] = v(light.up);
      j["ground"] = v(light.ground);
      break;
  }
  return j;
}

}  // namespace detail

std::vector<Light> parseLightsJson(const std::string& text, const std::string& source, glm::dvec3& probe) {
  const Json j = detail::parseJsonText(text, source);
  const detail::JsonLines lines(text);
  const Reader r(source, &lines);
  const Json* list = &j;
  probe = glm::dvec3(0.0);
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (key != "lights" && key != "probe_position") r.fail(key, "is not a top-level field (lights, probe_position)");
    }
    if (!j.contains("lights")) r.fail("lights", "is missing");
    list = &j["lights"];
    if (j.contains("probe_position")) probe = r.vec3(j["probe_position"], "probe_position", -kHuge, kHuge);
  }
  if (!list->is_array()) r.fail("lights", "must be an array of light objects");
  if (list->size() > 4096) r.fail("lights", "holds " + std::to_string(list->size()) + " lights; at most 4096");
  std::vector<Light> lights;
  for (std::size_t i = 0; i < list->size(); ++i) {
    lights.push_back(parseLight((*list)[i], "lights[" + std::to_string(i) + "]", r));
    const Light& l = lights.back();
    if (l.positioned && l.type == LightType::Sphere && glm::length(l.position - probe) <= l.radius) {
      r.fail("lights[" + std::to_string(i) + "]", "the probe position is inside the sphere light");
    }
    if (l.positioned && l.type != LightType::Sphere && glm::length(l.position - probe) == 0.0) {
      r.fail("lights[" + std::to_string(i) + "].position", "is the probe position itself");
    }
  }
  return lights;
}

}  // namespace envlight::sh
