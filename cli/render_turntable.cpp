#include "render_turntable.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "envlight/core/error.h"
#include "envlight/sh/rotation.h"

namespace envlight::cli {

double EnvRotation::degreesAt(int f, int count) const {
  return count <= 1 ? fromDegrees
                    : fromDegrees + (toDegrees - fromDegrees) * double(f) / double(count);
}

namespace {
double parseDegrees(const std::string& part, const std::string& text) {
  double v = 0.0;
  const char* end = part.data() + part.size();
  const auto [ptr, ec] = std::from_chars(part.data(), end, v);
  if (part.empty() || ec != std::errc() || ptr != end || !std::isfinite(v) || std::abs(v) > 1e6) {
    throwUsageError("--env-rotate", "'" + text + "' is not A or A:B in degrees");
  }
  return v;
}
}  // namespace

EnvRotation parseEnvRotation(const std::string& text) {
  EnvRotation r;
  const std::size_t colon = text.find(':');
  r.fromDegrees = parseDegrees(text.substr(0, colon), text);
  r.toDegrees =
      colon == std::string::npos ? r.fromDegrees : parseDegrees(text.substr(colon + 1), text);
  return r;
}

sh::LightingModel turnedLighting(const sh::LightingModel& lighting, double degrees,
                                 std::size_t turnedLights) {
  const double radians = degrees * std::numbers::pi / 180.0;
  sh::LightingModel out = lighting;
  out.residual = sh::rotateAboutY(lighting.residual, radians);
  const glm::dmat3 R(glm::rotate(glm::dmat4(1.0), radians, glm::dvec3(0.0, 1.0, 0.0)));
  for (std::size_t i = 0; i < std::min(turnedLights, out.lights.size()); ++i) {
    sh::Light& l = out.lights[i];
    l.direction = R * l.direction;
    l.position = R * l.position;
    l.spotAxis = R * l.spotAxis;
    l.up = R * l.up;
    for (glm::dvec3& v : l.vertices) v = R * v;  // a polygon (an extracted rect)
    for (glm::dvec3& a : l.rectAxes) a = R * a;
  }
  return out;
}

}  // namespace envlight::cli
