#include "bake_adapter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "envlight/core/error.h"
#include "envlight/core/luminance.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/auto_quality.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/cubemap_projection.h"
#include "envlight/sh/extract.h"
#include "envlight/sh/project.h"
#include "envlight/sh/quality.h"

namespace envlight::python {

namespace {

constexpr int kAutoMaxLights = sh::QualityRequest{}.maxLights;

}  // namespace

CheckedBake checkBakeRequest(const BakeRequest& r) {
  CheckedBake c;
  const int order = cli::parseOrderChoice(r.order, sh::kMaxOrder);
  c.autoOrder = order < 0;
  c.order = std::max(order, 0);
  c.tolerance = parseQualityTolerance(r.tolerance, "--tolerance");
  c.toleranceText = r.tolerance;
  c.window = sh::parseWindowKind(r.window);
  if (r.normals < 16 || r.normals > 100000) throwUsageError("--normals", "must be 16..100000");
  c.normals = r.normals;
  const int lights = cli::parseLightsChoice(r.extractLights, 16);
  c.extractAuto = lights < 0;
  c.maxLights = c.extractAuto ? kAutoMaxLights : lights;
  return c;
}

sh::ShFile bakeEnvironment(const cli::EnvironmentInput& env, const std::string& source,
                           const CheckedBake& r) {
  const Stopwatch total;
  const bool autoOrder = r.autoOrder, extractAuto = r.extractAuto;
  const int order = r.order, maxLights = r.maxLights;
  const double tolerance = r.tolerance;
  const sh::WindowKind window = r.window;

  const int supported = sh::maxSupportedOrder(env.image.width, env.image.height);
  if (!autoOrder && order > supported) {
    throwInputError(source, std::to_string(env.image.width) + "x" +
                                std::to_string(env.image.height) + " map cannot support order " +
                                std::to_string(order) + "; the highest it supports is " +
                                std::to_string(supported));
  }
  const int maxOrder = autoOrder ? std::min(sh::QualityRequest{}.maxOrder, supported) : order;

  // The one rule of `envlight bake` (sh/quality.h): same choice, same window, same reference.
  sh::QualityRequest request;
  request.tolerance = tolerance;
  request.order = autoOrder ? -1 : order;
  request.lights = extractAuto ? -1 : maxLights;
  request.window = window;
  request.normals = r.normals;
  request.cube = env.cube ? &*env.cube : nullptr;
  const sh::QualityChoice chosen = sh::chooseQuality(env.image, request);
  const bool found = chosen.met;

  sh::ShFile file;
  file.model = chosen.model;
  file.sourceFile = env.sourcePath.empty() ? source : env.sourcePath;
  file.sourceWidth = env.image.width;
  file.sourceHeight = env.image.height;
  file.clampedNegatives = env.clampedNegatives;
  file.clampedEnergyShare = env.clampedEnergyShare;
  file.report.error = chosen.error;
  file.report.errorNormals = r.normals;
  file.report.windowName = std::string(sh::windowKindName(window));
  file.report.windowStrength = chosen.windowStrength;
  file.report.minimumRadiance = chosen.minimumRadiance;
  file.report.deringedAbove = chosen.deringedAbove;
  file.report.deringedByLeastChange = chosen.deringedByLeastChange;
  file.report.orderChoice = "given";
  if (autoOrder || extractAuto) {
    file.report.orderChoice = found ? "auto: the smallest order, then the fewest extracted lights, "
                                      "whose mean irradiance error is within " +
                                          r.toleranceText + " and max within 5x that"
                                    : "auto: nothing up to order " + std::to_string(maxOrder) +
                                          " and " + std::to_string(maxLights) +
                                          " extracted lights meets " + r.toleranceText +
                                          "; the most accurate was kept";
  }
  const sh::ShRgb windowed = file.model.windowedResidual();
  for (int l = 0; l <= windowed.order; ++l) {
    double e = 0.0;
    for (int m = -l; m <= l; ++m) e += std::pow(luminance(windowed.coeffs[sh::index(l, m)]), 2);
    file.report.bandEnergy.push_back(e);
  }
  file.report.timeMs = total.milliseconds();
  return file;
}

}  // namespace envlight::python
