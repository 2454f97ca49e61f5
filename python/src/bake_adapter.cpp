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

namespace envlight::python {

namespace {

// cli/bake_command.cpp: kAutoMaxOrder, kAutoMaxLights.
constexpr int kAutoMaxOrder = 8;
constexpr int kAutoMaxLights = 4;

struct Candidate {
  sh::LightingModel model;
  sh::IrradianceError error;
  double windowStrength = 0.0;
  double minimumRadiance = 0.0;
};

Candidate evaluate(const sh::ShRgb& full, int order, sh::WindowKind window, const std::vector<sh::Light>& lights,
                   const std::vector<glm::dvec3>& normals, const std::vector<glm::dvec3>& reference) {
  Candidate c;
  c.model.residual = sh::ShRgb(order);
  std::copy_n(full.coeffs.begin(), c.model.residual.coeffs.size(), c.model.residual.coeffs.begin());
  c.model.lights = lights;
  if (window == sh::WindowKind::Auto) {
    const sh::AutoWindowResult w = sh::autoWindow(c.model.residual);
    c.model.window = w.factors;
    c.windowStrength = w.strength;
    c.minimumRadiance = w.minimumAfter;
  } else {
    const double strength = window == sh::WindowKind::None ? 0.0 : window == sh::WindowKind::Gaussian ? 0.01 : 1.0;
    c.model.window = sh::windowFactors(window, order, strength);
    c.windowStrength = strength;
    c.minimumRadiance = sh::minimumOverSphere(c.model.windowedResidual());
  }
  c.error = sh::irradianceError(c.model, normals, reference);
  return c;
}

bool meets(const sh::IrradianceError& e, double tolerance) {
  return e.meanRelative <= tolerance && e.maxOfMean <= 5.0 * tolerance;
}

int parseCount(const std::string& text, const std::string& option, int lo, int hi, const std::string& what) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used == text.size() && v >= lo && v <= hi) return v;
  } catch (const std::exception&) {
  }
  throwUsageError(option, "'" + text + "' is not " + what);
}

}  // namespace

CheckedBake checkBakeRequest(const BakeRequest& r) {
  CheckedBake c;
  c.autoOrder = r.order == "auto";
  if (!c.autoOrder) {
    c.order = parseCount(r.order, "--order", std::numeric_limits<int>::min(), std::numeric_limits<int>::max(),
                         "an integer or 'auto'");
    if (c.order < 0 || c.order > sh::kMaxOrder) {
      throwUsageError("--order", std::to_string(c.order) + " is out of range 0.." + std::to_string(sh::kMaxOrder));
    }
  }
  c.tolerance = parseQualityTolerance(r.tolerance, "--tolerance");
  c.toleranceText = r.tolerance;
  c.window = sh::parseWindowKind(r.window);
  if (r.normals < 16 || r.normals > 100000) throwUsageError("--normals", "must be 16..100000");
  c.normals = r.normals;
  c.extractAuto = r.extractLights == "auto";
  c.maxLights = c.extractAuto ? kAutoMaxLights : parseCount(r.extractLights, "--extract-lights", 0, 16, "0..16 or 'auto'");
  return c;
}

sh::ShFile bakeEnvironment(const cli::EnvironmentInput& env, const std::string& source, const CheckedBake& r) {
  const Stopwatch total;
  const bool autoOrder = r.autoOrder, extractAuto = r.extractAuto;
  const int order = r.order, maxLights = r.maxLights;
  const double tolerance = r.tolerance;
  const sh::WindowKind window = r.window;

  const int supported = sh::maxSupportedOrder(env.image.width, env.image.height);
  if (!autoOrder && order > supported) {
    throwInputError(source, std::to_string(env.image.width) + "x" + std::to_string(env.image.height) +
                                " map cannot support order " + std::to_string(order) +
                                "; the highest it supports is " + std::to_string(supported));
  }
  const int maxOrder = autoOrder ? std::min(kAutoMaxOrder, supported) : order;

  const std::vector<glm::dvec3> normals = sh::fibonacciSphere(r.normals);
  const std::vector<glm::dvec3> reference = sh::bruteForceIrradiance(env.image, normals);

  struct Level {
    std::vector<sh::Light> lights;
    sh::ShRgb full;
  };
  std::vector<Level> levels;
  ImageRGB residual = env.image;
  std::vector<sh::Light> extracted;
  for (int k = 0; k <= maxLights; ++k) {
    if (k > 0) {
      auto found = sh::extractBrightest(residual);
      if (!found) break;
      extracted.push_back(found->light);
    }
    if (!extractAuto && k < maxLights) continue;
    levels.push_back({extracted, k == 0 && env.cube ? sh::projectCubemap(*env.cube, maxOrder)
                                                    : sh::projectLatLong(residual, maxOrder)});
  }
  if (levels.empty()) levels.push_back({extracted, sh::projectLatLong(residual, maxOrder)});

  Candidate chosen;
  bool found = false, any = false;
  for (const Level& level : levels) {
    const int lo = autoOrder ? 0 : order, hi = autoOrder ? maxOrder : order;
    for (int l = lo; l <= hi; ++l) {
      if (found && l >= chosen.model.residual.order) break;
      Candidate c = evaluate(level.full, l, window, level.lights, normals, reference);
      if (meets(c.error, tolerance)) {
        chosen = std::move(c);
        found = true;
        break;
      }
      if (!found && (!any || c.error.meanRelative < chosen.error.meanRelative)) chosen = std::move(c);
      any = true;
    }
  }

  sh::ShFile file;
  file.model = chosen.model;
  file.sourceFile = source;
  file.sourceWidth = env.image.width;
  file.sourceHeight = env.image.height;
  file.clampedNegatives = env.clampedNegatives;
  file.clampedEnergyShare = env.clampedEnergyShare;
  file.report.error = chosen.error;
  file.report.errorNormals = r.normals;
  file.report.windowName = std::string(sh::windowKindName(window));
  file.report.windowStrength = chosen.windowStrength;
  file.report.minimumRadiance = chosen.minimumRadiance;
  file.report.orderChoice = "given";
  if (autoOrder || extractAuto) {
    file.report.orderChoice =
        found ? "auto: the smallest order, then the fewest extracted lights, whose mean irradiance error is within " +
                    r.toleranceText + " and max within 5x that"
              : "auto: nothing up to order " + std::to_string(maxOrder) + " and " + std::to_string(maxLights) +
                    " extracted lights meets " + r.toleranceText + "; the most accurate was kept";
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
