// `envlight sh eval`: evaluate baked lighting (or the image itself, --exact) at
// directions read from a file, one `x y z` per line; prints one `r g b` line each.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <glm/geometric.hpp>

#include "commands.h"
#include "environment_input.h"
#include "envlight/core/error.h"
#include "envlight/core/latlong.h"
#include "envlight/core/text_file.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/sh_json.h"

namespace envlight::cli {

namespace {

struct EvalOptions {
  std::string shFile;
  std::string env;
  std::string lights;
  std::string dirs;
  bool exact = false;
  bool irradiance = false;
};

// One unit direction per non-blank line; '#' starts a comment.
std::vector<glm::dvec3> parseDirections(const std::string& text, const std::string& source) {
  std::vector<glm::dvec3> dirs;
  std::istringstream lines(text);
  std::string line;
  for (int lineNo = 1; std::getline(lines, line); ++lineNo) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    glm::dvec3 d;
    std::string extra;
    if (!(fields >> std::ws).good() || fields.peek() == EOF) continue;  // blank
    if (!(fields >> d.x >> d.y >> d.z) || (fields >> extra)) {
      throwInputError(source,
                      "line " + std::to_string(lineNo) + ": expected three numbers 'x y z'");
    }
    const double len = glm::length(d);
    if (!std::isfinite(len) || len < 1e-12) {
      throwInputError(source,
                      "line " + std::to_string(lineNo) + ": not a finite, non-zero direction");
    }
    dirs.push_back(d / len);
  }
  return dirs;
}

int runEval(const EvalOptions& o) {
  const bool fromFile = !o.exact && !o.shFile.empty() && o.env.empty();
  const bool fromImage = o.exact && o.shFile.empty() && !o.env.empty();
  if (!fromFile && !fromImage) {
    throwUsageError("sh eval", "give either SH_JSON, or --exact --env ENV");
  }
  if (!o.exact && !o.lights.empty())
    throwUsageError("--lights", "only with --exact (sh.json holds its own lights)");
  const std::vector<glm::dvec3> dirs =
      parseDirections(readTextFile(o.dirs), o.dirs == "-" ? "stdin" : o.dirs);
  std::vector<glm::dvec3> values(dirs.size());
  if (o.exact) {
    EnvironmentInput env = loadEnvironment(o.env);
    for (const std::string& note : env.notes) std::cerr << "envlight: note: " << note << "\n";
    glm::dvec3 probe(0.0);
    std::vector<sh::Light> lights;
    if (!o.lights.empty()) lights = sh::parseLightsJson(readTextFile(o.lights), o.lights, probe);
    if (o.irradiance) {
      values = sh::bruteForceIrradiance(env.image, dirs);
    } else {
      for (std::size_t k = 0; k < dirs.size(); ++k) {  // the texel the direction falls in
        const glm::dvec2 uv = latlong::directionToUv(dirs[k]);
        const int i = std::min(int(uv.x * env.image.width), env.image.width - 1);
        const int j = std::min(int(uv.y * env.image.height), env.image.height - 1);
        values[k] = glm::dvec3(env.image.at(i, j));
      }
    }
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      for (const sh::Light& l : lights) {
        values[k] += o.irradiance ? sh::exactIrradiance(l, probe, dirs[k])
                                  : sh::exactRadiance(l, probe, dirs[k]);
      }
    }
  } else {
    const std::string path = sh::shJsonPath(o.shFile);
    const sh::ShFile file = sh::readShJson(readTextFile(path), path);
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      values[k] = o.irradiance ? file.model.irradiance(dirs[k]) : file.model.radiance(dirs[k]);
    }
  }
  for (const glm::dvec3& v : values) std::printf("%.9g %.9g %.9g\n", v.r, v.g, v.b);
  return 0;
}

}  // namespace

void addShCommand(CLI::App& app, Action& action) {
  CLI::App* sh = app.add_subcommand("sh", "Spherical-harmonic tools");
  sh->require_subcommand(1);
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = sh->add_subcommand(
      "eval",
      "Evaluate sh.json (or, with --exact, the image itself) at directions: one 'r g b' line each");
  eval->add_option("sh_json", o->shFile, "A bake's output folder or its sh.json");
  eval->add_option("--env", o->env, "With --exact: the environment map to integrate directly");
  eval->add_option("--lights", o->lights, "With --exact: analytic lights to add exactly");
  eval->add_option("--dirs", o->dirs, "File of directions, one 'x y z' per line ('-': stdin)")
      ->required();
  eval->add_flag("--exact", o->exact, "Brute force: integrate the image, no SH");
  eval->add_flag("--irradiance", o->irradiance,
                 "Irradiance on a surface with that normal, not radiance");
  eval->callback([o, &action] { action = [o] { return runEval(*o); }; });
}

}  // namespace envlight::cli
