// lights.json: parsing with errors that name the file, the field and (for syntax) the line.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <set>
#include <vector>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/polygon_light.h"
#include "lights_json_internal.h"

namespace envlight::sh {

namespace {

using Json = nlohmann::json;

class Reader {
 public:
  Reader(std::string source, const detail::JsonLines* lines)
      : source_(std::move(source)), lines_(lines) {}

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
      if (light.radius <= 0.0)
        r.fail(at + ".radius", "must be > 0 (use a point light for radius 0)");
      allowed.insert({"position", "radius"});
    } else {
      light.direction = r.direction(need("direction"), at + ".direction");
      light.angularRadius =
          r.number(need("angular_radius_deg"), at + ".angular_radius_deg", 0.0, 90.0) * kDeg;
      if (light.angularRadius <= 0.0)
        r.fail(at + ".angular_radius_deg", "must be > 0 (use a directional light)");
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
  } else if (type == "polygon" || type == "rect") {
    // Distant: corners (rect: centre) are directions from the probe, a polygon on the sky;
    // otherwise world positions, lit on one side (polygon_light.h).
    light.type = LightType::Polygon;
    if (j.contains("distant")) {
      if (!j["distant"].is_boolean()) r.fail(at + ".distant", "must be true or false");
      light.positioned = !j["distant"].get<bool>();
    } else {
      light.positioned = true;
    }
    allowed.insert("distant");
    if (type == "rect") {
      const glm::dvec3 centre = r.vec3(need("center"), at + ".center", -kHuge, kHuge);
      const Json& axes = need("axes");
      if (!axes.is_array() || axes.size() != 2)
        r.fail(at + ".axes", "must be two half-extent vectors [[ux,uy,uz],[vx,vy,vz]]");
      const glm::dvec3 u = r.vec3(axes[0], at + ".axes[0]", -kHuge, kHuge),
                       v = r.vec3(axes[1], at + ".axes[1]", -kHuge, kHuge);
      const double lu = glm::length(u), lv = glm::length(v);
      if (!(lu > 0.0) || !(lv > 0.0)) r.fail(at + ".axes", "must both be non-zero");
      if (std::abs(glm::dot(u, v)) > 1e-6 * lu * lv) r.fail(at + ".axes", "must be perpendicular");
      if (!light.positioned && !(glm::length(centre) > 0.0))
        r.fail(at + ".center", "must be a non-zero direction");
      if (!light.positioned && std::abs(glm::dot(centre, u)) + std::abs(glm::dot(centre, v)) >
                                   1e-6 * glm::length(centre) * (lu + lv))
        r.fail(at + ".axes", "of a distant rect must be perpendicular to its center direction");
      setRectCorners(light, centre, u, v);
      allowed.insert({"center", "axes"});
    } else {
      const Json& vs = need("vertices");
      if (!vs.is_array() || vs.size() < 3 || vs.size() > 64)
        r.fail(at + ".vertices", "must be 3 to 64 corners [x, y, z]");
      for (std::size_t k = 0; k < vs.size(); ++k)
        light.vertices.push_back(
            r.vec3(vs[k], at + ".vertices[" + std::to_string(k) + "]", -kHuge, kHuge));
      allowed.insert("vertices");
      // Flat and convex, corners in order: every corner turns the same way about the normal.
      glm::dvec3 normal = newellNormal(light.vertices);
      double extent = 0.0;
      for (const glm::dvec3& v : light.vertices)
        extent = std::max(extent, glm::length(v - light.vertices[0]));
      if (!(glm::length(normal) > 1e-12 * extent * extent))
        r.fail(at + ".vertices", "enclose no area");
      normal = glm::normalize(normal);
      const std::size_t n = light.vertices.size();
      for (std::size_t k = 0; k < n; ++k) {
        const glm::dvec3 &a = light.vertices[k], &b = light.vertices[(k + 1) % n],
                         &c = light.vertices[(k + 2) % n];
        if (light.positioned && std::abs(glm::dot(normal, b - light.vertices[0])) > 1e-6 * extent)
          r.fail(at + ".vertices[" + std::to_string((k + 1) % n) + "]",
                 "is off the polygon's plane: it must be flat");
        if (glm::dot(glm::cross(b - a, c - b), normal) < -1e-9 * extent * extent)
          r.fail(at + ".vertices", "must be a convex polygon with its corners in order");
      }
      if (!light.positioned) {
        glm::dvec3 centre(0.0);
        for (const glm::dvec3& v : light.vertices) centre += glm::normalize(v);
        if (!(glm::length(centre) > 0.0))
          r.fail(at + ".vertices", "of a distant polygon must lie within a hemisphere");
        light.direction = glm::normalize(centre);
        for (const glm::dvec3& v : light.vertices) {
          const double c = glm::dot(light.direction, glm::normalize(v));
          if (!(c > 0.0))
            r.fail(at + ".vertices", "of a distant polygon must lie within a hemisphere");
          light.angularRadius = std::max(light.angularRadius, std::acos(std::min(c, 1.0)));
        }
      }
    }
  } else {
    r.fail(at + ".type", "unknown light type '" + type +
                             "' (directional, sphere, point, spot, hemisphere, polygon, rect)");
  }
  if (j.contains("color")) light.color = r.vec3(j["color"], at + ".color", 0.0, kHuge);
  if (j.contains("intensity"))
    light.intensity = r.number(j["intensity"], at + ".intensity", 0.0, kHuge);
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
    throwInputError(source, "line " + lineAt(nul) + ": malformed JSON (a NUL byte at offset " +
                                std::to_string(nul) + ")");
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
    const std::size_t at =
        open < close ? text.find(what.substr(open + 1, close - open - 1)) : std::string::npos;
    throwInputError(source, (at == std::string::npos ? "" : "line " + lineAt(at) + ": ") +
                                "invalid JSON (" + what + ")");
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
    } else if (c == '{' || c == '[' || c == '-' || c == 't' || c == 'f' || c == 'n' ||
               (c >= '0' && c <= '9')) {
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
    if (c == '[' || c == '.')
      p += '/';
    else if (c != ']')
      p += c;
  }
  for (;;) {
    if (const auto it = lines_.find(p == "/" ? "" : p); it != lines_.end()) return it->second;
    if (p.empty() || p == "/") return 0;
    p.resize(p.rfind('/'));
  }
}

std::string fieldMessage(const JsonLines* lines, const std::string& field,
                         const std::string& what) {
  const int line = lines ? lines->lineOf(field) : 0;
  return (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + "field '" + field +
         "': " + what;
}

Light lightFromJson(const nlohmann::json& j, const std::string& at, const std::string& source,
                    const JsonLines* lines) {
  return parseLight(j, at, Reader(source, lines));
}

nlohmann::json lightToJson(const Light& light) {
  auto v = [](const glm::dvec3& x) { return Json::array({x.x, x.y, x.z}); };
  Json j = {{"type", lightTypeName(light.type)},
            {"color", v(light.color)},
            {"intensity", light.intensity}};
  if (!light.name.empty()) j["name"] = light.name;
  switch (light.type) {
    case LightType::Directional:
      j["direction"] = v(light.direction);
      break;
    case LightType::Sphere:
      if (light.positioned) {
        j["position"] = v(light.position);
        j["radius"] = light.radius;
      } else {
        j["direction"] = v(light.direction);
        j["angular_radius_deg"] = light.angularRadius / kDeg;
      }
      break;
    case LightType::Point:
      j["position"] = v(light.position);
      break;
    case LightType::Spot:
      j["position"] = v(light.position);
      j["direction"] = v(light.spotAxis);
      j["cone_angle_deg"] = light.coneAngle / kDeg;
      break;
    case LightType::Hemisphere:
      j["up"] = v(light.up);
      j["ground"] = v(light.ground);
      break;
    case LightType::Polygon:
      if (!light.positioned) j["distant"] = true;
      if (light.rect) {
        j["type"] = "rect";
        j["center"] = v(light.positioned ? light.position
                                         : 0.25 * (light.vertices[0] + light.vertices[1] +
                                                   light.vertices[2] + light.vertices[3]));
        j["axes"] = Json::array({v(light.rectAxes[0]), v(light.rectAxes[1])});
      } else {
        Json corners = Json::array();
        for (const glm::dvec3& c : light.vertices) corners.push_back(v(c));
        j["vertices"] = corners;
      }
      break;
  }
  return j;
}

}  // namespace detail

std::vector<Light> parseLightsJson(const std::string& text, const std::string& source,
                                   glm::dvec3& probe) {
  const Json j = detail::parseJsonText(text, source);
  const detail::JsonLines lines(text);
  const Reader r(source, &lines);
  const Json* list = &j;
  probe = glm::dvec3(0.0);
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (key != "lights" && key != "probe_position")
        r.fail(key, "is not a top-level field (lights, probe_position)");
    }
    if (!j.contains("lights")) r.fail("lights", "is missing");
    list = &j["lights"];
    if (j.contains("probe_position"))
      probe = r.vec3(j["probe_position"], "probe_position", -kHuge, kHuge);
  }
  if (!list->is_array()) r.fail("lights", "must be an array of light objects");
  if (list->size() > 4096)
    r.fail("lights", "holds " + std::to_string(list->size()) + " lights; at most 4096");
  std::vector<Light> lights;
  for (std::size_t i = 0; i < list->size(); ++i) {
    lights.push_back(parseLight((*list)[i], "lights[" + std::to_string(i) + "]", r));
    const Light& l = lights.back();
    if (l.positioned && l.type == LightType::Sphere &&
        glm::length(l.position - probe) <= l.radius) {
      r.fail("lights[" + std::to_string(i) + "]", "the probe position is inside the sphere light");
    }
    if (l.positioned && l.type != LightType::Sphere && l.type != LightType::Polygon &&
        glm::length(l.position - probe) == 0.0) {
      r.fail("lights[" + std::to_string(i) + "].position", "is the probe position itself");
    }
  }
  return lights;
}

}  // namespace envlight::sh
