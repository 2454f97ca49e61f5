#include "environment_model.h"

#include <chrono>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "envlight/core/latlong.h"
#include "envlight/core/text_file.h"
#include "envlight/sh/extract.h"
#include "envlight/sh/project.h"
#include "envlight/sh/quality.h"
#include "envlight/sh/rotation.h"
#include "envlight/sh/sh_json.h"
#include "envlight/sh/window.h"

namespace envlight::view {

namespace {

// Box-filters a lat-long map down to at most `maxWidth` columns, weighting each texel by
// its solid angle (sin theta), so every block keeps its energy. Irradiance is a cosine
// convolution: blocks of a degree or two change it by a fraction of a percent of that,
// while the brute-force integral gets (factor)^2 times cheaper.
ImageRGB downsampleLatLong(const ImageRGB& map, int maxWidth) {
  int factor = 1;
  while (map.width / (factor * 2) >= maxWidth && map.height % (factor * 2) == 0 &&
         map.width % (factor * 2) == 0) {
    factor *= 2;
  }
  if (factor == 1) return map;
  ImageRGB out(map.width / factor, map.height / factor);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      glm::dvec3 sum(0.0);
      double weight = 0.0;
      for (int j = 0; j < factor; ++j) {
        const int row = y * factor + j;
        const double w = std::sin((row + 0.5) / map.height * std::numbers::pi);
        for (int i = 0; i < factor; ++i) sum += w * glm::dvec3(map.at(x * factor + i, row));
        weight += w * factor;
      }
      out.at(x, y) = glm::vec3(sum / std::max(weight, 1e-300));
    }
  }
  return out;
}

}  // namespace

AccuracyReference computeAccuracyReference(const ImageRGB& map, const std::string& path,
                                           int normals) {
  AccuracyReference ref;
  ref.path = path;
  ref.normals = sh::fibonacciSphere(normals);
  ref.irradiance = sh::bruteForceIrradiance(downsampleLatLong(map, 128), ref.normals);
  return ref;
}

namespace {

// The lat-long image of a lighting model's radiance, at the pixel centres of core/latlong.h.
ImageRGB reconstruct(const sh::LightingModel& model, int width, int height) {
  ImageRGB image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::dvec3 d = latlong::pixelCentreDirection(x, y, width, height);
      image.at(x, y) = glm::vec3(glm::max(model.radiance(d), glm::dvec3(0.0)));
    }
  }
  return image;
}

}  // namespace

EnvironmentModel buildEnvironment(const ImageRGB& map, const EnvironmentSettings& settings,
                                  const AccuracyReference& reference) {
  const auto start = std::chrono::steady_clock::now();
  EnvironmentModel model;
  model.settings = settings;
  if (!settings.bake.empty()) {
    // The bake's model whole: sh.json stores its residual windowed (no window to apply
    // again) and every light it holds, extracted or given, turns with the map.
    const sh::ShFile bake = sh::readShJson(readTextFile(settings.bake), settings.bake);
    model.residual = bake.model.residual;
    model.window = bake.model.window;
    model.extracted = bake.model.lights;
    model.bakeSource = bake.sourceFile;
    model.settings.order = bake.model.residual.order;
  } else if (settings.automatic) {
    const sh::QualityChoice c = sh::chooseQuality(map, sh::QualityRequest{});
    model.residual = c.model.residual;
    model.window = c.model.window;
    model.extracted = c.model.lights;
    model.settings.order = c.order;
    model.choice = sh::describe(c);
  } else {
    model.settings.order = std::min(settings.order, sh::maxSupportedOrder(map.width, map.height));
    ImageRGB residual = map;
    if (settings.extractLights > 0) {
      for (const sh::ExtractedLight& l : sh::extractLights(residual, settings.extractLights)) {
        model.extracted.push_back(l.light);
      }
    }
    model.residual = sh::projectLatLong(residual, model.settings.order);
    const sh::WindowKind kind = sh::parseWindowKind(settings.window);
    // The bake's rule for window strengths (sh::windowFor), so the viewer's gauss is the
    // bake's.
    if (kind != sh::WindowKind::None) model.window = sh::windowFor(kind, model.residual).factors;
  }
  const sh::LightingModel unrotated = lightingFor(model, 0.0f, 1.0f, {});
  if (!reference.normals.empty()) {
    model.accuracy = sh::irradianceError(unrotated, reference.normals, reference.irradiance);
    model.accuracyNormals = int(reference.normals.size());
  }
  model.shBackground = reconstruct(unrotated, 256, 128);
  model.buildMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return model;
}

sh::LightingModel lightingFor(const EnvironmentModel& model, float rotationDegrees, float intensity,
                              const std::vector<sh::Light>& userLights) {
  const double radians = double(rotationDegrees) * std::numbers::pi / 180.0;
  sh::LightingModel lighting;
  lighting.residual = sh::rotateAboutY(model.residual, radians);
  for (glm::dvec3& c : lighting.residual.coeffs) c *= double(intensity);
  lighting.window = model.window;
  const glm::dmat3 R(glm::rotate(glm::dmat4(1.0), radians, glm::dvec3(0.0, 1.0, 0.0)));
  for (sh::Light light : model.extracted) {
    light.direction = R * light.direction;
    for (glm::dvec3& v : light.vertices) v = R * v;  // a distant polygon's directions
    for (glm::dvec3& a : light.rectAxes) a = R * a;
    light.intensity *= double(intensity);
    lighting.lights.push_back(light);
  }
  lighting.lights.insert(lighting.lights.end(), userLights.begin(), userLights.end());
  return lighting;
}

}  // namespace envlight::view
