// The SH order, extracted lights and window of a bake, chosen once for every caller
// (`envlight bake`, `envlight render --quality`, the bench, the viewer's auto quality):
// "model no more than the map needs".
//
// The rule. The window is part of the model: every candidate (order L, k extracted lights)
// is windowed as the bake will write it and its irradiance error is measured on that
// windowed model against the exact integral of the map (irradiance_reference.h) plus the
// given lights' exact irradiance. With WindowKind::Auto that is the weakest Gaussian
// keeping the residual's radiance >= -ringingFloor of the model's mean radiance, lights
// included, per channel (window.h), or, where that misses the tolerance, the residual
// deringed to the same floor (dering.h: by the least irradiance change, or above band 2,
// 4 or 1), of those one that meets the tolerance, then the most accurate; and a
// candidate is windowed only where its raw projection meets the tolerance (quality.cpp).
// A candidate meets the tolerance P when its mean relative error is within P and its worst
// error within 5 P of the mean irradiance. The choice is the smallest order, then the
// fewest extracted lights, that meets it (with a given order or count, only that axis is
// searched); when nothing does, the most accurate windowed candidate (lowest mean error)
// is kept and `met` is false.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "envlight/core/cubemap.h"
#include "envlight/core/image.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/extract.h"
#include "envlight/sh/irradiance_reference.h"
#include "envlight/sh/window.h"

namespace envlight::sh {

struct QualityRequest {
  double tolerance = 0.01;  // P, in (0, 1)
  int order = -1;           // a given order, or < 0: the smallest of 0..maxOrder
  int maxOrder = 8;         // capped by what the map supports (maxSupportedOrder)
  int lights = -1;          // a given count of extracted lights, or < 0: the fewest of 0..maxLights
  int maxLights = 4;
  // Extracted sources may be rects where a rect fits them better than a cap (extract.h,
  // ExtractionOptions::shapes); off for consumers without polygon lights.
  bool shapedLights = true;
  WindowKind window = WindowKind::Auto;
  double ringingFloor = kDefaultRingingFloor;  // of WindowKind::Auto
  int normals = 1024;  // of the error measurement (antipodalFibonacciSphere)
  ReferenceKind reference = ReferenceKind::Fast;
  std::vector<Light> given;  // analytic lights added to the model as they are (lights.json)
  glm::dvec3 probe{0.0};
  // The map as a cube, when it came as one: projected from its own texels while nothing is
  // cut out (exact solid angles; cubemap_projection.h). `map` is then its lat-long resampling.
  const Cubemap* cube = nullptr;
};

struct QualityChoice {
  LightingModel model;  // residual (unwindowed), window factors, given + extracted lights, probe
  int order = 0;
  int extractedLights = 0;
  std::vector<ExtractedLight> extracted;
  IrradianceError error;  // of the windowed model
  bool met = false;
  double windowStrength = 0.0;
  // >= 0: the window was 'auto' and the weakest Gaussian missed the tolerance, so the
  // residual's bands above this one were deringed instead (dering.h); the window is then
  // all ones and model.residual the deringed coefficients.
  int deringedAbove = -1;
  // Or deringed by the least irradiance change (dering.h), all bands changed a little.
  bool deringedByLeastChange = false;
  double minimumRadiance = 0.0;  // of the windowed residual over the sphere
  int candidatesTried = 0;
  double projectMs = 0.0;  // time spent in projections
};

struct QualityProgress {
  std::function<void(const std::string&)> note;  // one line per step, for stderr
  ReferenceProgress reference;                   // the reference integration's progress
};

// `map` must be a finite, non-negative lat-long map (sanitiseEnvironment first). Throws
// Error(Usage) for a tolerance outside (0, 1) (naming "--tolerance"), an order outside
// 0..kMaxOrder or above what the map supports ("--order"), a light count outside 0..16
// ("--extract-lights"), or normals outside 16..100000 ("--normals").
QualityChoice chooseQuality(const ImageRGB& map, const QualityRequest& request,
                            const QualityProgress& progress = {});

// The rule's test: mean within P, worst within 5 P of the mean irradiance.
bool meetsTolerance(const IrradianceError& error, double tolerance);

// "SH order 2 (9 coefficients), 1 extracted light, window auto (strength 0.012):
// irradiance error 0.41% mean, 1.9% max (meets the tolerance)".
std::string describe(const QualityChoice& choice);

}  // namespace envlight::sh
