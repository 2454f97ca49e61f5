// The lighting the viewer builds from an environment map and the SH settings: the
// residual's coefficients, its window, the extracted bright sources, the bake's accuracy
// figure and the SH reconstruction shown as a background. Rotation and intensity are
// applied afterwards (lightingFor), so turning the map never re-projects it.
#pragma once

#include <string>
#include <vector>

#include "envlight/core/image.h"
#include "envlight/sh/accuracy.h"
#include "view_state.h"

namespace envlight::view {

struct EnvironmentModel {
  EnvironmentSettings settings;      // what it was built from (order clamped to the map)
  sh::ShRgb residual;                // un-windowed radiance coefficients, unrotated
  std::vector<double> window;        // per-band factors (empty: none)
  std::vector<sh::Light> extracted;  // the map's own lights (or the bake's), unrotated
  std::string bakeSource;            // a bake's: the map it was baked from, as sh.json says
  std::string choice;                // the automatic choice, as `envlight bake` reports it
  sh::IrradianceError accuracy;      // of residual + window + lights against the map itself
  int accuracyNormals = 0;
  ImageRGB shBackground;  // lat-long reconstruction of the model (the "sh" background)
  double buildMs = 0.0;
};

// The brute-force irradiance of a map at a fixed set of normals: what every accuracy
// figure of that map is measured against, computed once per map. The full integral at
// 512x256 costs seconds (sh::bruteForceIrradiance is O(W H) per normal), so the viewer
// integrates the map box-filtered to at most 128 columns (energy kept), at 128 normals;
// `envlight bake` reports the full-resolution figure.
struct AccuracyReference {
  std::string path;
  std::vector<glm::dvec3> normals, irradiance;
};
AccuracyReference computeAccuracyReference(const ImageRGB& map, const std::string& path,
                                           int normals = 128);

// Projects `map` (already cleaned) with `settings` (settings.automatic: as the bake
// chooses, sh::chooseQuality at its defaults), or reads settings.bake (then `map` is
// only what the accuracy is measured against; Error(Input) naming the file where it is
// not a bake). The accuracy is measured unrotated: irradiance error is invariant under
// rotating model and map together.
EnvironmentModel buildEnvironment(const ImageRGB& map, const EnvironmentSettings& settings,
                                  const AccuracyReference& reference);

// The model turned about +Y by `rotationDegrees` (sh::rotateAboutY on the coefficients,
// the extracted lights' directions turned with them) and scaled by `intensity`, plus the
// user's lights, which live in the world frame and are neither turned nor scaled.
sh::LightingModel lightingFor(const EnvironmentModel& model, float rotationDegrees, float intensity,
                              const std::vector<sh::Light>& userLights);

}  // namespace envlight::view
