#include "envlight/sh/sh_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/sh/basis.h"
#include "lights_json_internal.h"

namespace envlight::sh {

namespace {

using Json = nlohmann::json;

Json rgbArray(const ShRgb& sh) {
  Json a = Json::array();
  for (const glm::dvec3& c : sh.coeffs) a.push_back({c.r, c.g, c.b});
  return a;
}

// The line table of the file being read, for messages (one read per thread at a time).
thread_local const detail::JsonLines* t_lines = nullptr;

[[noreturn]] void fail(const std::string& source, const std::string& field,
                       const std::string& what) {
  throwInputError(source, detail::fieldMessage(t_lines, field, what));
}

// Coefficients and positions within +-1e30 (the bound lights.json puts on positions and
// powers): sums of a few dozen such terms stay finite, so evaluation never gives Inf.
double finiteNumber(const Json& x, const std::string& source, const std::string& field) {
  const double v = x.get<double>();
  if (!(std::abs(v) <= 1e30)) fail(source, field, "must be a finite number within +-1e30");
  return v;
}

const Json& field(const Json& parent, const char* name, const std::string& source) {
  if (!parent.is_object() || !parent.contains(name)) fail(source, name, "is missing");
  return parent.at(name);
}

ShRgb coefficientsFrom(const Json& a, int order, const std::string& name,
                       const std::string& source) {
  ShRgb sh(order);
  if (!a.is_array() || a.size() != sh.coeffs.size()) {
    fail(source, name,
         "must hold " + std::to_string(sh.coeffs.size()) + " [r, g, b] triples for order " +
             std::to_string(order));
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Json& c = a[k];
    if (!c.is_array() || c.size() != 3 || !c[0].is_number() || !c[1].is_number() ||
        !c[2].is_number()) {
      fail(source, name + "[" + std::to_string(k) + "]", "is not [r, g, b]");
    }
    const std::string at = name + "[" + std::to_string(k) + "]";
    sh.coeffs[k] = {finiteNumber(c[0], source, at + "[0]"), finiteNumber(c[1], source, at + "[1]"),
                    finiteNumber(c[2], source, at + "[2]")};
  }
  return sh;
}

}  // namespace

ShRgb ShFile::combinedCoefficients() const {
  LightingModel all = model;
  for (const Light& light : model.lights) {
    const ShRgb l = projectLight(light, model.probe, model.residual.order);
    for (std::size_t k = 0; k < l.coeffs.size(); ++k) all.residual.coeffs[k] += l.coeffs[k];
  }
  return all.windowedResidual();
}

std::string toShJson(const ShFile& file) {
  const ShRgb combined = file.combinedCoefficients();
  Json j;
  j["format"] = "envlight-sh";
  j["version"] = 1;
  j["order"] = combined.order;
  j["coefficients"] = rgbArray(combined);
  j["irradiance_coefficients"] = rgbArray(irradianceFromRadiance(combined));
  j["residual_coefficients"] = rgbArray(file.model.windowedResidual());
  Json lights = Json::array();
  for (const Light& l : file.model.lights) lights.push_back(detail::lightToJson(l));
  j["lights"] = lights;
  j["probe_position"] = {file.model.probe.x, file.model.probe.y, file.model.probe.z};
  j["basis"] = {
      {"type",
       "real spherical harmonics, orthonormal: integral over the sphere of Y_i Y_j = delta_ij"},
      {"index", "k = l*(l+1) + m, l = 0..order, m = -l..l"},
      {"frame", "world: right-handed, +Y up; directions are unit vectors (x, y, z)"},
      {"polar_axis", "+Y"},
      {"azimuth", "phi = atan2(x, -z): 0 looks down -Z, pi/2 down +X (the lat-long map's azimuth)"},
      {"condon_shortley_phase", false},
      {"m_positive", "sqrt(2) K_l^m P_l^m(y) cos(m phi)"},
      {"m_negative", "sqrt(2) K_l^|m| P_l^|m|(y) sin(|m| phi)"},
      {"first_nine",
       {"Y00 = 0.282095", "Y1-1 = 0.488603 x", "Y10 = 0.488603 y", "Y11 = -0.488603 z",
        "Y2-2 = -1.092548 x z", "Y2-1 = 1.092548 x y", "Y20 = 0.315392 (3 y^2 - 1)",
        "Y21 = -1.092548 y z", "Y22 = 0.546274 (z^2 - x^2)"}},
      {"coefficients_are",
       "radiance, in the units of the input image (scene-linear, Rec.709); no 1/pi folded in"},
      {"irradiance_coefficients_are",
       "coefficients times the clamped-cosine bands A_l (A0 = pi, A1 = 2pi/3, A2 = pi/4, ...): "
       "E(n) = sum_k c_k "
       "Y_k(n); a Lambertian surface of albedo a exits a E / pi"},
      {"lights_are",
       "analytic lights (docs/cli.md, lights.json) seen from probe_position; residual_coefficients "
       "+ lights evaluated "
       "exactly is the accurate model, coefficients is both band-limited together"},
  };
  j["window"] = {{"kind", file.report.windowName},
                 {"strength", file.report.windowStrength},
                 {"factors", file.model.window.empty()
                                 ? std::vector<double>(std::size_t(combined.order) + 1, 1.0)
                                 : file.model.window}};
  // The automatic window's other form: the residual's bands above this one changed to
  // remove the ringing, those up to it kept (sh/dering.h); the factors are then all ones.
  if (file.report.deringedAbove >= 0)
    j["window"]["deringed_above_band"] = file.report.deringedAbove;
  // Or every band changed a little, by the least change in irradiance.
  if (file.report.deringedByLeastChange) j["window"]["deringed"] = "least_irradiance_change";
  j["report"] = {
      {"band_energy", file.report.bandEnergy},
      {"minimum_radiance", file.report.minimumRadiance},
      {"irradiance_error",
       {{"mean_relative", file.report.error.meanRelative},
        {"max_over_mean_irradiance", file.report.error.maxOfMean},
        {"mean_irradiance", file.report.error.meanIrradiance},
        {"normals", file.report.errorNormals},
        {"reference", "brute-force integral of the input image plus exact light irradiance"}}},
      {"order_choice", file.report.orderChoice},
      {"time_ms", file.report.timeMs}};
  j["source"] = {{"file", file.sourceFile},
                 {"width", file.sourceWidth},
                 {"height", file.sourceHeight},
                 {"negative_values_clamped", file.clampedNegatives},
                 {"clamped_energy_share", file.clampedEnergyShare}};
  return j.dump(2) + "\n";
}

ShFile readShJson(const std::string& text, const std::string& source) {
  const Json j = detail::parseJsonText(text, source);
  const detail::JsonLines lines(text);
  struct Scope {  // the line table for fail(), for this read only
    explicit Scope(const detail::JsonLines* l) { t_lines = l; }
    ~Scope() { t_lines = nullptr; }
  } scope(&lines);
  if (!j.is_object() || field(j, "format", source) != "envlight-sh") {
    fail(source, "format", "is not \"envlight-sh\"");
  }
  const Json& order = field(j, "order", source);
  // As int64: get<int>() would wrap 4294967298 to 2.
  if (!order.is_number_integer() || order.get<std::int64_t>() < 0 ||
      order.get<std::int64_t>() > kMaxOrder) {
    fail(source, "order", "must be an integer 0.." + std::to_string(kMaxOrder));
  }
  ShFile file;
  const int l = order.get<int>();
  // Files from other tools may hold only "coefficients": then that is the whole model.
  file.model.residual = coefficientsFrom(
      j.contains("residual_coefficients") ? j["residual_coefficients"]
                                          : field(j, "coefficients", source),
      l, j.contains("residual_coefficients") ? "residual_coefficients" : "coefficients", source);
  if (j.contains("lights") && j.contains("residual_coefficients")) {
    const Json& lights = j["lights"];
    if (!lights.is_array()) fail(source, "lights", "must be an array");
    for (std::size_t i = 0; i < lights.size(); ++i) {
      file.model.lights.push_back(
          detail::lightFromJson(lights[i], "lights[" + std::to_string(i) + "]", source, &lines));
    }
  }
  if (j.contains("probe_position")) {
    const Json& p = j["probe_position"];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
        !p[2].is_number()) {
      fail(source, "probe_position", "must be [x, y, z]");
    }
    file.model.probe = {finiteNumber(p[0], source, "probe_position[0]"),
                        finiteNumber(p[1], source, "probe_position[1]"),
                        finiteNumber(p[2], source, "probe_position[2]")};
  }
  // The map it was baked from (a viewer shows it behind the bake); other tools' files need
  // not say.
  if (j.contains("source") && j["source"].is_object() && j["source"].contains("file")) {
    const Json& f = j["source"]["file"];
    if (!f.is_string()) fail(source, "source.file", "must be a string");
    file.sourceFile = f.get<std::string>();
  }
  // The checks lights.json makes: a light the probe sits inside (or on) has no finite
  // radiance at the probe.
  for (std::size_t i = 0; i < file.model.lights.size(); ++i) {
    const Light& light = file.model.lights[i];
    const double d = glm::length(light.position - file.model.probe);
    const std::string at = "lights[" + std::to_string(i) + "]";
    if (light.positioned && light.type == LightType::Sphere && d <= light.radius)
      fail(source, at, "the probe position is inside the sphere light");
    if (light.positioned && light.type != LightType::Sphere && d == 0.0)
      fail(source, at + ".position", "is the probe position itself");
  }
  return file;  // residual_coefficients are stored windowed: no window to apply again
}

std::string shJsonPath(const std::string& fileOrBakeFolder) {
  std::error_code ec;
  if (!fileOrBakeFolder.empty() && std::filesystem::is_directory(fileOrBakeFolder, ec))
    return (std::filesystem::path(fileOrBakeFolder) / "sh.json").string();
  return fileOrBakeFolder;
}

}  // namespace envlight::sh
