#include "bake_choice.h"

#include <algorithm>
#include <cmath>

#include "envlight/core/error.h"
#include "envlight/core/luminance.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/auto_quality.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/project.h"

namespace envlight::cli {

BakeChoice parseBakeChoice(const std::string& order, const std::string& extractLights,
                           const std::string& tolerance, const std::string& window, int normals) {
  BakeChoice c;
  const int o = parseOrderChoice(order, sh::kMaxOrder);
  c.autoOrder = o < 0;
  c.order = std::max(o, 0);
  c.tolerance = parseQualityTolerance(tolerance, "--tolerance");
  c.toleranceText = tolerance;
  c.window = sh::parseWindowKind(window);
  if (normals < 16 || normals > 100000) throwUsageError("--normals", "must be 16..100000");
  c.normals = normals;
  const int lights = parseLightsChoice(extractLights, 16);
  c.extractAuto = lights < 0;
  c.maxLights = c.extractAuto ? sh::QualityRequest{}.maxLights : lights;
  return c;
}

BakedMap bakeLoadedMap(const EnvironmentInput& env, const std::string& source, const BakeChoice& c,
                       const sh::QualityProgress& progress) {
  const Stopwatch time;
  const int supported = sh::maxSupportedOrder(env.image.width, env.image.height);
  if (!c.autoOrder && c.order > supported) {
    throwInputError(source, std::to_string(env.image.width) + "x" +
                                std::to_string(env.image.height) + " map cannot support order " +
                                std::to_string(c.order) + "; the highest it supports is " +
                                std::to_string(supported));
  }
  sh::QualityRequest request;
  request.tolerance = c.tolerance;
  request.order = c.autoOrder ? -1 : c.order;
  request.lights = c.extractAuto ? -1 : c.maxLights;
  request.window = c.window;
  request.normals = c.normals;
  request.reference = c.reference;
  request.given = c.given;
  request.probe = c.probe;
  request.cube = env.cube ? &*env.cube : nullptr;
  BakedMap baked;
  baked.chosen = sh::chooseQuality(env.image, request, progress);
  const sh::QualityChoice& chosen = baked.chosen;

  const int maxOrder = c.autoOrder ? std::min(sh::QualityRequest{}.maxOrder, supported) : c.order;
  baked.maxOrder = maxOrder;
  sh::ShFile& file = baked.file;
  file.model = chosen.model;
  file.sourceFile = env.sourcePath.empty() ? source : env.sourcePath;
  file.sourceWidth = env.image.width;
  file.sourceHeight = env.image.height;
  file.clampedNegatives = env.clampedNegatives;
  file.clampedEnergyShare = env.clampedEnergyShare;
  file.report.error = chosen.error;
  file.report.errorNormals = c.normals;
  file.report.windowName = std::string(sh::windowKindName(c.window));
  file.report.windowStrength = chosen.windowStrength;
  file.report.deringedAbove = chosen.deringedAbove;
  file.report.deringedByLeastChange = chosen.deringedByLeastChange;
  file.report.minimumRadiance = chosen.minimumRadiance;
  file.report.orderChoice =
      !c.autoOrder && !c.extractAuto ? "given"
      : chosen.met ? "auto: the smallest order, then the fewest extracted lights, whose mean "
                     "irradiance error is within " +
                         c.toleranceText + " and max within 5x that"
                   : "auto: nothing up to order " + std::to_string(maxOrder) + " and " +
                         std::to_string(c.maxLights) + " extracted lights meets " +
                         c.toleranceText + "; the most accurate was kept";
  const sh::ShRgb windowed = file.model.windowedResidual();
  for (int l = 0; l <= windowed.order; ++l) {
    double e = 0.0;
    for (int m = -l; m <= l; ++m) e += std::pow(luminance(windowed.coeffs[sh::index(l, m)]), 2);
    file.report.bandEnergy.push_back(e);
  }
  file.report.timeMs = time.milliseconds();
  return baked;
}

}  // namespace envlight::cli
