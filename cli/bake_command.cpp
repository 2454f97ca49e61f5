// `envlight bake ENV`: project an environment (and analytic lights) onto SH, choose the
// order and window, measure the irradiance error against the brute-force integral, and
// write OUT/sh.json, OUT/radiance.exr and OUT/irradiance.exr.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "bake_outputs.h"
#include "commands.h"
#include "envlight/occlusion/auto_quality.h"
#include "environment_input.h"
#include "text_file.h"
#include "envlight/core/atomic_file.h"
#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/core/luminance.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/extract.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/cubemap_projection.h"
#include "envlight/sh/project.h"
#include "envlight/sh/sh_json.h"
#include "envlight/sh/window.h"

namespace envlight::cli {

namespace {

struct BakeOptions {
  std::string env;
  std::string lights;
  std::string order = "2";
  std::string tolerance = "1%";
  std::string window = "none";
  std::string extract = "0";
  int size = 64;
  std::string format = "cube";
  std::string out;
  int normals = 1024;
  bool quiet = false;
  bool fixNonFinite = false;
};

// The highest order `--order auto` considers: 25 coefficients and more rarely pay.
constexpr int kAutoMaxOrder = 8;
// The most lights `--extract-lights auto` tries.
constexpr int kAutoMaxLights = 4;



struct Candidate {
  sh::LightingModel model;
  sh::IrradianceError error;
  double windowStrength = 0.0;
  double minimumRadiance = 0.0;
};

Candidate evaluate(const sh::ShRgb& full, int order, sh::WindowKind window, const std::vector<sh::Light>& lights,
                   const glm::dvec3& probe, const std::vector<glm::dvec3>& normals,
                   const std::vector<glm::dvec3>& reference) {
  Candidate c;
  c.model.residual = sh::ShRgb(order);
  std::copy_n(full.coeffs.begin(), c.model.residual.coeffs.size(), c.model.residual.coeffs.begin());
  c.model.lights = lights;
  c.model.probe = probe;
  if (window == sh::WindowKind::Auto) {
    const sh::AutoWindowResult w = sh::autoWindow(c.model.residual);
    c.model.window = w.factors;
    c.windowStrength = w.strength;
    c.minimumRadiance = w.minimumAfter;
  } else {
    // A named window at its classic width (strength 1: W = L + 1, Sloan 2008).
    const double strength = window == sh::WindowKind::None ? 0.0 : window == sh::WindowKind::Gaussian ? 0.01 : 1.0;
    c.model.window = sh::windowFactors(window, order, strength);
    c.windowStrength = strength;
    c.minimumRadiance = sh::minimumOverSphere(c.model.windowedResidual());
  }
  c.error = sh::irradianceError(c.model, normals, reference);
  return c;
}

bool meets(const sh::IrradianceError& e, double tolerance) {
  // The target shape: mean relative error within P, worst error within 5 P of the mean.
  return e.meanRelative <= tolerance && e.maxOfMean <= 5.0 * tolerance;
}

int runBake(const BakeOptions& o) {
  const Stopwatch total;
  auto progress = [&](const std::string& what) {
    if (!o.quiet) std::cerr << "envlight: " << what << "\n";
  };
  // Options first: a usage error must not wait for a large map to load.
  const bool autoOrder = o.order == "auto";
  int order = 0;
  if (!autoOrder) {
    try {
      std::size_t used = 0;
      order = std::stoi(o.order, &used);
      if (used != o.order.size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throwUsageError("--order", "'" + o.order + "' is not an integer or 'auto'");
    }
    if (order < 0 || order > sh::kMaxOrder) {
      throwUsageError("--order", std::to_string(order) + " is out of range 0.." + std::to_string(sh::kMaxOrder));
    }
  }
  const double tolerance = parseQualityTolerance(o.tolerance, "--tolerance");
  const sh::WindowKind window = sh::parseWindowKind(o.window);
  const BakeFormat format = parseBakeFormat(o.format);
  if (o.size < 1 || o.size > 4096) throwUsageError("--size", std::to_string(o.size) + " is out of range 1..4096");
  if (o.normals < 16 || o.normals > 100000) throwUsageError("--normals", "must be 16..100000");
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(o.out, ec) && !fs::is_directory(o.out, ec)) {
    throwUsageError("--out", "'" + o.out + "' exists and is not a folder");
  }

  EnvironmentInput env = loadEnvironment(o.env, o.fixNonFinite);
  for (const std::string& note : env.notes) progress("note: " + note);
  glm::dvec3 probe(0.0);
  std::vector<sh::Light> lights;
  if (!o.lights.empty()) lights = sh::parseLightsJson(readTextFile(o.lights), o.lights, probe);

  const int supported = sh::maxSupportedOrder(env.image.width, env.image.height);
  if (!autoOrder && order > supported) {
    throwInputError(o.env, std::to_string(env.image.width) + "x" + std::to_string(env.image.height) +
                               " map cannot support order " + std::to_string(order) +
                               "; the highest it supports is " + std::to_string(supported));
  }
  const int maxOrder = autoOrder ? std::min(kAutoMaxOrder, supported) : order;
  const bool extractAuto = o.extract == "auto";
  int maxLights = kAutoMaxLights;
  if (!extractAuto) {
    try {
      std::size_t used = 0;
      maxLights = std::stoi(o.extract, &used);
      if (used != o.extract.size() || maxLights < 0 || maxLights > 16) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throwUsageError("--extract-lights", "'" + o.extract + "' is not 0..16 or 'auto'");
    }
  }

  // Ground truth: the image integrated directly, plus each light's exact irradiance.
  progress("integrating " + std::to_string(o.normals) + " reference irradiances");
  const std::vector<glm::dvec3> normals = sh::fibonacciSphere(o.normals);
  std::vector<glm::dvec3> reference = sh::bruteForceIrradiance(env.image, normals);
  for (std::size_t k = 0; k < normals.size(); ++k)
    for (const sh::Light& l : lights) reference[k] += sh::exactIrradiance(l, probe, normals[k]);

  // Extraction levels: level k has the k brightest sources cut out as lights.
  struct Level {
    std::vector<sh::Light> lights;  // given + extracted
    sh::ShRgb full;                 // residual projected at maxOrder
  };
  std::vector<Level> levels;
  ImageRGB residual = env.image;
  std::vector<sh::Light> extracted;
  double projectMs = 0.0;
  for (int k = 0; k <= maxLights; ++k) {
    if (k > 0) {
      auto source = sh::extractBrightest(residual);
      if (!source) break;
      extracted.push_back(source->light);
      progress("extracted a light " + std::to_string(k) + ": " + std::to_string(source->texels) + " texels, peak " +
               std::to_string(int(source->peakOverMean)) + "x the mean");
    }
    if (!extractAuto && k < maxLights) continue;  // a given count: only its level is baked
    const Stopwatch projectTime;
    // Lower orders are truncations of this projection. A cubemap input with nothing cut
    // out is projected from its own texels (exact solid angles); once sources are cut out
    // the residual lives on the resampled lat-long map.
    Level level{lights, k == 0 && env.cube ? sh::projectCubemap(*env.cube, maxOrder)
                                           : sh::projectLatLong(residual, maxOrder)};
    projectMs += projectTime.milliseconds();
    level.lights.insert(level.lights.end(), extracted.begin(), extracted.end());
    levels.push_back(std::move(level));
  }
  if (levels.empty()) {  // a given count larger than the sources found: bake what was found
    levels.push_back({lights, sh::projectLatLong(residual, maxOrder)});
    levels.back().lights.insert(levels.back().lights.end(), extracted.begin(), extracted.end());
  }

  // Choose: the smallest order that meets the tolerance, then the fewest lights; with a
  // given order, the fewest lights that meet it; if nothing meets it, the most accurate.
  Candidate chosen;
  bool found = false, any = false;
  std::string orderChoice = autoOrder ? "" : "given";
  for (const Level& level : levels) {
    const int lo = autoOrder ? 0 : order, hi = autoOrder ? maxOrder : order;
    for (int l = lo; l <= hi; ++l) {
      if (found && l >= chosen.model.residual.order) break;  // cannot beat the choice
      Candidate c = evaluate(level.full, l, window, level.lights, probe, normals, reference);
      progress("order " + std::to_string(l) + ", " + std::to_string(level.lights.size() - lights.size()) +
               " extracted lights: mean error " + std::to_string(100.0 * c.error.meanRelative) + "%, max " +
               std::to_string(100.0 * c.error.maxOfMean) + "% of the mean");
      if (meets(c.error, tolerance)) {
        chosen = std::move(c);
        found = true;
        break;
      }
      if (!found && (!any || c.error.meanRelative < chosen.error.meanRelative)) chosen = std::move(c);
      any = true;
    }
  }
  if (autoOrder || extractAuto) {
    orderChoice = found ? "auto: the smallest order, then the fewest extracted lights, whose mean irradiance error "
                          "is within " + o.tolerance + " and max within 5x that"
                        : "auto: nothing up to order " + std::to_string(maxOrder) + " and " +
                              std::to_string(maxLights) + " extracted lights meets " + o.tolerance +
                              "; the most accurate was kept";
  }

  sh::ShFile file;
  file.model = chosen.model;
  file.sourceFile = o.env;
  file.sourceWidth = env.image.width;
  file.sourceHeight = env.image.height;
  file.clampedNegatives = env.clampedNegatives;
  file.clampedEnergyShare = env.clampedEnergyShare;
  file.report.error = chosen.error;
  file.report.errorNormals = o.normals;
  file.report.windowName = std::string(sh::windowKindName(window));
  file.report.windowStrength = chosen.windowStrength;
  file.report.minimumRadiance = chosen.minimumRadiance;
  file.report.orderChoice = orderChoice;
  const sh::ShRgb windowed = file.model.windowedResidual();
  for (int l = 0; l <= windowed.order; ++l) {
    double e = 0.0;
    for (int m = -l; m <= l; ++m) e += std::pow(luminance(windowed.coeffs[sh::index(l, m)]), 2);
    file.report.bandEnergy.push_back(e);
  }

  progress("writing " + o.out);
  const bool created = !fs::exists(o.out, ec);
  // An interrupt while writing removes the folder this bake created (once emptied).
  std::optional<RemovedOnSignal> createdFolder;
  if (created) createdFolder.emplace(o.out, RemovedOnSignal::Kind::Folder);
  fs::create_directory(o.out, ec);
  if (ec) throwRuntimeError(o.out, "cannot create output folder: " + ec.message());
  try {
    file.report.timeMs = total.milliseconds();
    writeBakeOutputs(o.out, file, sh::toShJson(file), format, o.size);
  } catch (...) {
    if (created) fs::remove(o.out, ec);  // leave nothing behind
    throw;
  }
  if (createdFolder) createdFolder->release();

  const double totalMs = total.milliseconds();
  const int l = file.model.residual.order;
  std::printf("wrote %s/sh.json and radiance, irradiance maps (%s, %d px)\n", o.out.c_str(), o.format.c_str(), o.size);
  std::printf("order %d (%d coefficients; %s), window %s (strength %.4g), %zu analytic lights (%zu extracted)\n",
              l, sh::coefficientCount(l), orderChoice.c_str(), file.report.windowName.c_str(),
              chosen.windowStrength, file.model.lights.size(), file.model.lights.size() - lights.size());
  std::printf("irradiance error vs brute force at %d normals: mean %.3f%%, max %.3f%% of the mean irradiance\n",
              o.normals, 100.0 * chosen.error.meanRelative, 100.0 * chosen.error.maxOfMean);
  std::printf("minimum reconstructed radiance %.4g (negative = ringing); band energy:", chosen.minimumRadiance);
  for (double e : file.report.bandEnergy) std::printf(" %.3g", e);
  std::printf("\n");
  for (const sh::Light& light : file.model.lights) {
    if (light.name != "extracted") continue;
    const glm::dvec3 e = light.color * light.intensity;
    std::printf("extracted light: direction (%.4f %.4f %.4f), angular radius %.3f deg, irradiance %.4g %.4g %.4g\n",
                light.direction.x, light.direction.y, light.direction.z, light.angularRadius * 180.0 / M_PI, e.r, e.g,
                e.b);
  }
  std::printf("time: %.1f ms total (projections at order %d: %.2f ms)\n", totalMs, maxOrder, projectMs);
  return 0;
}

}  // namespace

void addBakeCommand(CLI::App& app, Action& action) {
  auto o = std::make_shared<BakeOptions>();
  CLI::App* cmd = app.add_subcommand("bake", "Bake an environment (and lights) into SH: OUT/sh.json and cubemaps");
  cmd->add_option("env", o->env, "Environment map, lat-long (EXR, HDR, ...)")->required();
  cmd->add_option("--lights", o->lights, "Analytic lights (lights.json, see docs/cli.md)");
  cmd->add_option("--order", o->order, "Highest SH band L, or 'auto' (smallest within --tolerance)")
      ->capture_default_str();
  cmd->add_option("--tolerance", o->tolerance, "Irradiance error target of --order auto (mean; max is 5x)")
      ->capture_default_str();
  cmd->add_option("--window", o->window, "Deringing window: none, hann, lanczos, gauss, auto")->capture_default_str();
  cmd->add_option("--extract-lights", o->extract, "Bright sources fitted as analytic lights: N, or 'auto'")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Cubemap face size (lat-long: height)")->capture_default_str();
  cmd->add_option("--format", o->format, "Cubemap layout: cube, faces, cross, latlong")->capture_default_str();
  cmd->add_option("--normals", o->normals, "Normals at which the irradiance error is measured")->capture_default_str();
  cmd->add_option("-o,--out", o->out, "Output folder (created if missing)")->required();
  cmd->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  cmd->add_flag("--fix-nonfinite", o->fixNonFinite, "Replace NaN/Inf pixels by their neighbours instead of failing");
  cmd->callback([o, &action] { action = [o] { return runBake(*o); }; });
}

}  // namespace envlight::cli
