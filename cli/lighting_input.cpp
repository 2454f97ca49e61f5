#include "lighting_input.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "environment_input.h"
#include "envlight/core/error.h"
#include "envlight/core/text_file.h"
#include "envlight/occlusion/light_cone.h"
#include "envlight/sh/project.h"
#include "envlight/sh/quality.h"
#include "envlight/sh/sh_json.h"

namespace envlight::cli {

bool loadLighting(const LightingRequest& request, sh::LightingModel& model,
                  std::vector<std::string>& notes, std::size_t* fileLights, ImageRGB* map) {
  if (fileLights) *fileLights = 0;
  if (!request.env.empty() && !request.shFile.empty())
    throwUsageError("--env", "give --env or --sh, not both");
  bool lit = false;
  if (!request.shFile.empty()) {
    const std::string file = sh::shJsonPath(request.shFile);
    model = sh::readShJson(readTextFile(file), file).model;
    lit = true;
  } else if (!request.env.empty()) {
    EnvironmentInput env = loadEnvironment(request.env);
    notes.insert(notes.end(), env.notes.begin(), env.notes.end());
    const int supported = sh::maxSupportedOrder(env.image.width, env.image.height);
    // A map too small for the order is projected at the highest order it supports, and
    // the user is told (bake, where the order is the product, makes this an error).
    if (request.order > supported) {
      notes.push_back(request.env + ": a " + std::to_string(env.image.width) + "x" +
                      std::to_string(env.image.height) + " map supports SH order " +
                      std::to_string(supported) + " at most; projected at order " +
                      std::to_string(supported) + ", not " + std::to_string(request.order));
    }
    // The bake's own rule (sh/quality.h), so that a render or an occlusion run lights the
    // map as `envlight bake` with the same options, and the viewer, do.
    sh::QualityRequest q;
    q.tolerance = request.tolerance;
    q.order = std::min(request.order, supported);
    q.lights = request.extractLights;
    q.cube = env.cube ? &*env.cube : nullptr;
    const sh::QualityChoice choice = sh::chooseQuality(env.image, q);
    model = choice.model;
    char within[64] = "";
    if (request.tolerance != LightingRequest{}.tolerance)
      std::snprintf(within, sizeof within, " --tolerance %g%%", 100.0 * request.tolerance);
    notes.push_back(request.env + ": lit as `envlight bake" + within +
                    "` would bake it: " + sh::describe(choice));
    if (map) *map = std::move(env.image);
    lit = true;
  }
  if (!request.lights.empty()) {
    glm::dvec3 probe;
    const std::vector<sh::Light> given =
        sh::parseLightsJson(readTextFile(request.lights), request.lights, probe);
    for (const sh::Light& l : given) model.lights.push_back(l);
    if (fileLights) *fileLights = given.size();
    if (!lit) model.residual = sh::ShRgb(0);
    lit = true;
  }
  return lit;
}

void requireGpuShadable(const std::string& file, const std::vector<sh::Light>& lights,
                        std::size_t fileLights) {
  const std::size_t first = lights.size() - std::min(fileLights, lights.size());
  for (std::size_t i = first; i < lights.size(); ++i) {
    if (const std::string limit = gpuLightLimit(lights[i]); !limit.empty())
      throwUsageError(file, "lights[" + std::to_string(i - first) + "]: " + limit);
  }
}

}  // namespace envlight::cli
