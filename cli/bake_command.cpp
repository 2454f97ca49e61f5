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
#include "envlight/sh/irradiance_reference.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/cubemap_projection.h"
#include "envlight/sh/project.h"
#include "envlight/sh/quality.h"
#include "envlight/sh/sh_json.h"
#include "envlight/sh/window.h"

namespace envlight::cli {

namespace {

struct BakeOptions {
  std::string env;
  std::string lights;
  std::string order = "2";
  std::string tolerance = "1%";
  std::string window = "auto";
  std::string extract = "0";
  int size = 64;
  std::string format = "cube";
  std::string out;
  int normals = 1024;
  std::string reference = "fast";
  bool quiet = false;
  bool fixNonFinite = false;
};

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
  const sh::ReferenceKind referenceKind = sh::parseReferenceKind(o.reference);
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
  const bool extractAuto = o.extract == "auto";
  int maxLights = sh::QualityRequest{}.maxLights;
  if (!extractAuto) {
    try {
      std::size_t used = 0;
      maxLights = std::stoi(o.extract, &used);
      if (used != o.extract.size() || maxLights < 0 || maxLights > 16) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throwUsageError("--extract-lights", "'" + o.extract + "' is not 0..16 or 'auto'");
    }
  }

  sh::QualityRequest request;
  request.tolerance = tolerance;
  request.order = autoOrder ? -1 : order;
  request.lights = extractAuto ? -1 : maxLights;
  request.window = window;
  request.normals = o.normals;
  request.reference = referenceKind;
  request.given = lights;
  request.probe = probe;
  request.cube = env.cube ? &*env.cube : nullptr;
  sh::QualityProgress report;
  report.note = progress;
  const Stopwatch referenceTime;
  report.reference = [&](std::size_t done, std::size_t all) {
    if (!o.quiet && (done == all || referenceTime.milliseconds() > 1000.0))
      std::cerr << "\renvlight: reference irradiance " << done << "/" << all << (done == all ? "\n" : "") << std::flush;
  };
  const sh::QualityChoice chosen = sh::chooseQuality(env.image, request, report);
  const int maxOrder = autoOrder ? std::min(sh::QualityRequest{}.maxOrder, supported) : order;
  const std::string orderChoice =
      !autoOrder && !extractAuto ? "given"
      : chosen.met ? "auto: the smallest order, then the fewest extracted lights, whose mean irradiance error "
                     "is within " + o.tolerance + " and max within 5x that"
                   : "auto: nothing up to order " + std::to_string(maxOrder) + " and " + std::to_string(maxLights) +
                         " extracted lights meets " + o.tolerance + "; the most accurate was kept";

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
  std::printf("irradiance error vs the exact integral (%s) at %d normals: mean %.3f%%, max %.3f%% of the mean irradiance\n",
              std::string(sh::referenceKindName(referenceKind)).c_str(), o.normals, 100.0 * chosen.error.meanRelative, 100.0 * chosen.error.maxOfMean);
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
  std::printf("time: %.1f ms total (projections at order %d: %.2f ms)\n", totalMs, maxOrder, chosen.projectMs);
  return 0;
}

}  // namespace

void addBakeCommand(CLI::App& app, Action& action) {
  auto o = std::make_shared<BakeOptions>();
  CLI::App* cmd = app.add_subcommand("bake", "Bake an environment (and lights) into SH: OUT/sh.json and cubemaps");
  cmd->add_option("env", o->env, "Environment map, lat-long (EXR, HDR, ...)")->required();
  cmd->add_option("--lights", o->lights, "Analytic lights (lights.json, see README)");
  cmd->add_option("--order", o->order, "Highest SH band L, or 'auto' (smallest within --tolerance)")
      ->capture_default_str();
  cmd->add_option("--tolerance", o->tolerance, "Irradiance error target of --order auto (mean; max is 5x)")
      ->capture_default_str();
  cmd->add_option("--window", o->window, "Deringing window: auto (the weakest keeping radiance >= -1% of its mean), none, hann, lanczos, gauss")->capture_default_str();
  cmd->add_option("--extract-lights", o->extract, "Bright sources fitted as analytic lights: N, or 'auto'")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Cubemap face size (lat-long: height)")->capture_default_str();
  cmd->add_option("--format", o->format, "Cubemap layout: cube, faces, cross, latlong")->capture_default_str();
  cmd->add_option("--normals", o->normals, "Normals at which the irradiance error is measured")->capture_default_str();
  cmd->add_option("--reference", o->reference,
                  "Reference irradiance of the error report: fast (hierarchical, exact) or brute (per texel)")
      ->capture_default_str();
  cmd->add_option("-o,--out", o->out, "Output folder (created if missing)")->required();
  cmd->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  cmd->add_flag("--fix-nonfinite", o->fixNonFinite, "Replace NaN/Inf pixels by their neighbours instead of failing");
  cmd->callback([o, &action] { action = [o] { return runBake(*o); }; });
}

}  // namespace envlight::cli
