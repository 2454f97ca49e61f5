// `envlight bake ENV...`: project an environment (and analytic lights) onto SH, choose the
// order, lights and window (sh/quality.h), measure the irradiance error against the exact
// integral, and write OUT/sh.json, OUT/radiance.exr and OUT/irradiance.exr; several maps
// bake in parallel, each into OUT/<file stem>/ (bake_batch.h).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <glm/geometric.hpp>

#include "bake_batch.h"
#include "bake_choice.h"
#include "bake_outputs.h"
#include "commands.h"
#include "environment_input.h"
#include "envlight/core/atomic_file.h"
#include "envlight/core/error.h"
#include "envlight/core/luminance.h"
#include "envlight/core/stopwatch.h"
#include "envlight/core/text_file.h"
#include "envlight/occlusion/auto_quality.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/cubemap_projection.h"
#include "envlight/sh/extract.h"
#include "envlight/sh/irradiance_reference.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/project.h"
#include "envlight/sh/quality.h"
#include "envlight/sh/sh_json.h"
#include "envlight/sh/window.h"

namespace envlight::cli {

namespace {

struct BakeOptions {
  std::vector<std::string> envs;
  std::string lights;
  std::string order = "auto";
  std::string tolerance = "1%";
  std::string window = "auto";
  std::string extract = "auto";
  int size = 64;
  std::string format = "cube";
  std::string out;
  int normals = 1024;
  std::string reference = "fast";
  bool quiet = false;
  bool fixNonFinite = false;
};

// The options, checked once for every map of a bake: the lighting decision (bake_choice.h)
// and the outputs' format.
struct BakeSettings {
  BakeChoice choice;
  BakeFormat format = BakeFormat::Cube;
};

BakeSettings parseSettings(const BakeOptions& o) {
  BakeSettings s;
  s.choice = parseBakeChoice(o.order, o.extract, o.tolerance, o.window, o.normals);
  s.format = parseBakeFormat(o.format);
  s.choice.reference = sh::parseReferenceKind(o.reference);
  if (o.size < 1 || o.size > 4096)
    throwUsageError("--size", std::to_string(o.size) + " is out of range 1..4096");
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(o.out, ec) && !fs::is_directory(o.out, ec)) {
    throwUsageError("--out", "'" + o.out + "' exists and is not a folder");
  }
  if (!o.lights.empty())
    s.choice.given = sh::parseLightsJson(readTextFile(o.lights), o.lights, s.choice.probe);
  return s;
}

// Bakes `envPath` into the folder `out` (created if missing, removed again if the bake
// fails). `report` prints the full report on stdout (a single map); `progress` takes the
// stderr lines, or is empty.
BakeSummary bakeMap(const std::string& envPath, const std::string& out, const BakeOptions& o,
                    const BakeSettings& s, bool report,
                    const std::function<void(const std::string&)>& progress) {
  const Stopwatch total;
  const auto note = [&](const std::string& what) {
    if (progress) progress(what);
  };
  EnvironmentInput env = loadEnvironment(envPath, o.fixNonFinite);
  for (const std::string& n : env.notes) note("note: " + n);

  sh::QualityProgress steps;
  steps.note = note;
  const Stopwatch referenceTime;
  if (report && progress) {  // a batch's maps share stderr: their notes only
    steps.reference = [&](std::size_t done, std::size_t all) {
      if (done == all || referenceTime.milliseconds() > 1000.0)
        std::cerr << "\renvlight: reference irradiance " << done << "/" << all
                  << (done == all ? "\n" : "") << std::flush;
    };
  }
  BakedMap baked = bakeLoadedMap(env, envPath, s.choice, steps);
  sh::ShFile& file = baked.file;
  const sh::QualityChoice& chosen = baked.chosen;

  note("writing " + out);
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throwRuntimeError(out, "exists and is not a folder");
  const bool created = !fs::exists(out, ec);
  // An interrupt while writing removes the folder this bake created (once emptied).
  std::optional<RemovedOnSignal> createdFolder;
  if (created) createdFolder.emplace(out, RemovedOnSignal::Kind::Folder);
  fs::create_directory(out, ec);
  if (ec) throwRuntimeError(out, "cannot create output folder: " + ec.message());
  try {
    file.report.timeMs = total.milliseconds();
    writeBakeOutputs(out, file, sh::toShJson(file), s.format, o.size);
  } catch (...) {
    if (created) fs::remove(out, ec);  // leave nothing behind
    throw;
  }
  if (createdFolder) createdFolder->release();

  BakeSummary summary;
  summary.map = envPath;
  summary.ok = true;
  summary.order = file.model.residual.order;
  summary.lights = int(file.model.lights.size());
  summary.extracted = chosen.extractedLights;
  summary.meanError = chosen.error.meanRelative;
  summary.maxError = chosen.error.maxOfMean;
  summary.met = chosen.met;
  summary.ms = total.milliseconds();
  if (!report) return summary;

  const int l = summary.order;
  std::printf("wrote %s/sh.json and radiance, irradiance maps (%s, %d px)\n", out.c_str(),
              o.format.c_str(), o.size);
  char window[96];
  if (chosen.deringedAbove >= 0)
    std::snprintf(window, sizeof window, "deringed above band %d, bands 0-%d kept",
                  chosen.deringedAbove, chosen.deringedAbove);
  else if (chosen.deringedByLeastChange)
    std::snprintf(window, sizeof window, "deringed by the least irradiance change");
  else
    std::snprintf(window, sizeof window, "strength %.4g", chosen.windowStrength);
  std::printf(
      "order %d (%d coefficients; %s), window %s (%s), %zu analytic lights (%zu extracted)\n", l,
      sh::coefficientCount(l), file.report.orderChoice.c_str(), file.report.windowName.c_str(),
      window, file.model.lights.size(), file.model.lights.size() - s.choice.given.size());
  std::printf(
      "irradiance error vs the exact integral (%s) at %d normals: mean %.3f%%, max %.3f%% of the "
      "mean irradiance\n",
      std::string(sh::referenceKindName(s.choice.reference)).c_str(), o.normals,
      100.0 * chosen.error.meanRelative, 100.0 * chosen.error.maxOfMean);
  std::printf("minimum reconstructed radiance %.4g (negative = ringing); band energy:",
              chosen.minimumRadiance);
  for (double e : file.report.bandEnergy) std::printf(" %.3g", e);
  std::printf("\n");
  for (const sh::Light& light : file.model.lights) {
    if (light.name != "extracted") continue;
    const glm::dvec3 e = light.color * light.intensity;
    if (light.type == sh::LightType::Polygon) {
      std::printf(
          "extracted rect light: direction (%.4f %.4f %.4f), half-extents %.3f x %.3f deg, "
          "radiance %.4g %.4g "
          "%.4g\n",
          light.direction.x, light.direction.y, light.direction.z,
          std::atan(glm::length(light.rectAxes[0])) * 180.0 / M_PI,
          std::atan(glm::length(light.rectAxes[1])) * 180.0 / M_PI, e.r, e.g, e.b);
      continue;
    }
    std::printf(
        "extracted light: direction (%.4f %.4f %.4f), angular radius %.3f deg, irradiance %.4g "
        "%.4g %.4g\n",
        light.direction.x, light.direction.y, light.direction.z, light.angularRadius * 180.0 / M_PI,
        e.r, e.g, e.b);
  }
  std::printf("time: %.1f ms total (projections at order %d: %.2f ms)\n", summary.ms,
              baked.maxOrder, chosen.projectMs);
  return summary;
}

int runBake(const BakeOptions& o) {
  // Options first: a usage error must not wait for a large map to load.
  const BakeSettings settings = parseSettings(o);
  if (o.envs.size() == 1) {  // one map: --out is its folder
    const auto progress = [&](const std::string& what) {
      std::cerr << "envlight: " << what << "\n";
    };
    bakeMap(o.envs[0], o.out, o, settings, true,
            o.quiet ? nullptr : std::function<void(const std::string&)>(progress));
    return 0;
  }
  return runBakeBatch(o.envs, o.out, o.quiet,
                      [&](const std::string& env, const std::string& out, const auto& progress) {
                        return bakeMap(env, out, o, settings, false, progress);
                      });
}

}  // namespace

void addBakeCommand(CLI::App& app, Action& action) {
  auto o = std::make_shared<BakeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bake", "Bake an environment (and lights) into SH: OUT/sh.json and cubemaps");
  cmd->add_option("env", o->envs,
                  "Environment map(s), lat-long (EXR, HDR, ...) or cube; several maps bake each "
                  "into OUT/<file stem>/")
      ->required();
  cmd->add_option("--lights", o->lights, "Analytic lights (lights.json, see docs/cli.md)");
  cmd->add_option("--order", o->order, "Highest SH band L, or 'auto' (smallest within --tolerance)")
      ->capture_default_str();
  cmd->add_option("--tolerance", o->tolerance,
                  "Irradiance error target of --order auto (mean; max is 5x)")
      ->capture_default_str();
  cmd->add_option("--window", o->window,
                  "Deringing window: auto (the weakest keeping radiance >= -1% of its mean), none, "
                  "hann, lanczos, gauss")
      ->capture_default_str();
  cmd->add_option("--extract-lights", o->extract,
                  "Bright sources fitted as analytic lights: N, or 'auto'")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Cubemap face size (lat-long: height)")->capture_default_str();
  cmd->add_option("--format", o->format, "Cubemap layout: cube, faces, cross, latlong")
      ->capture_default_str();
  cmd->add_option("--normals", o->normals, "Normals at which the irradiance error is measured")
      ->capture_default_str();
  cmd->add_option("--reference", o->reference,
                  "Reference irradiance of the error report: fast (hierarchical, exact) or brute "
                  "(per texel)")
      ->capture_default_str();
  cmd->add_option(
         "-o,--out", o->out,
         "Output folder (created if missing); with several maps, the folder of their folders")
      ->required();
  cmd->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  cmd->add_flag("--fix-nonfinite", o->fixNonFinite,
                "Replace NaN/Inf pixels by their neighbours instead of failing");
  cmd->callback([o, &action] { action = [o] { return runBake(*o); }; });
}

}  // namespace envlight::cli
