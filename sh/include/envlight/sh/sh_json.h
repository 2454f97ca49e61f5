// sh.json: envlight's baked-lighting file. It states its basis inside (docs/conventions.md):
// polar axis, azimuth, phase, normalisation, what is folded in, and the first nine
// basis polynomials, so a reader can reconstruct the lighting without envlight.
//
// Fields: "order"; "coefficients" (list of [r, g, b], index l(l+1)+m): the radiance of
// everything -- environment and lights, band-limited, windowed -- for consumers that
// want plain SH; "irradiance_coefficients": the same convolved with the clamped cosine;
// "residual_coefficients" and "lights": the accurate model, SH of what remains of the
// environment plus analytic lights to evaluate exactly; "probe_position"; "basis";
// "window"; "report"; "source".
#pragma once

#include <string>
#include <vector>

#include "envlight/sh/accuracy.h"
#include "envlight/sh/coefficients.h"

namespace envlight::sh {

struct BakeReport {
  std::vector<double> bandEnergy;  // per band: sum over m of |c_lm|^2 (luminance)
  double minimumRadiance = 0.0;    // of the windowed residual over the sphere (ringing < 0)
  IrradianceError error;           // against the brute-force integral
  int errorNormals = 0;
  std::string windowName = "none";
  double windowStrength = 0.0;
  int deringedAbove = -1;  // >= 0: bands above it deringed instead of a window (dering.h)
  bool deringedByLeastChange = false;  // or deringed by the least irradiance change
  double timeMs = 0.0;
  std::string orderChoice;  // why this order, e.g. "given" or "auto: smallest within 1%"
};

struct ShFile {
  LightingModel model;  // residual (unwindowed), window factors, lights, probe
  BakeReport report;
  std::string sourceFile;
  int sourceWidth = 0, sourceHeight = 0;
  std::size_t clampedNegatives = 0;
  double clampedEnergyShare = 0.0;

  // Windowed residual plus the lights' projection, windowed alike.
  ShRgb combinedCoefficients() const;
};

std::string toShJson(const ShFile& file);

// Reads sh.json text; throws Error(Input) naming `source`, the field and, for syntax
// errors, the line.
ShFile readShJson(const std::string& text, const std::string& source);

// What a command line's bake argument names: a bake's output folder stands for the sh.json
// in it, anything else is taken as the file itself.
std::string shJsonPath(const std::string& fileOrBakeFolder);

}  // namespace envlight::sh
