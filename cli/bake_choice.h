// A bake's lighting decision, in one place for `envlight bake` and the Python
// envlight.bake: the options that decide it (order, extracted lights, tolerance, window,
// reference normals), checked before any map is read so that a usage error never waits
// for a large map to load, and the bake of one loaded map by sh::chooseQuality into the
// content of its sh.json. No files, no printing: the callers own their outputs.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "environment_input.h"
#include "envlight/sh/irradiance_reference.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/quality.h"
#include "envlight/sh/sh_json.h"
#include "envlight/sh/window.h"

namespace envlight::cli {

struct BakeChoice {
  bool autoOrder = true, extractAuto = true;
  int order = 0, maxLights = 0;  // given values (maxLights: the auto limit when auto)
  double tolerance = 0.01;
  std::string toleranceText = "1%";  // as the user wrote it, for the report
  sh::WindowKind window = sh::WindowKind::Auto;
  int normals = 1024;
  sh::ReferenceKind reference = sh::ReferenceKind::Fast;
  std::vector<sh::Light> given;  // analytic lights added to every map (--lights)
  glm::dvec3 probe{0.0};         // where positioned given lights are seen from
};

// `order` auto|0..kMaxOrder, `extractLights` auto|0..16, `tolerance` as "1%" or "0.01",
// `window` as --window, `normals` 16..100000. Throws Error(Usage) naming the option.
BakeChoice parseBakeChoice(const std::string& order, const std::string& extractLights,
                           const std::string& tolerance, const std::string& window, int normals);

struct BakedMap {
  sh::ShFile file;  // model, source, report (report.timeMs: the choice's own time)
  sh::QualityChoice chosen;
  int maxOrder = 0;  // the highest order tried (a given order, or auto's limit for the map)
};

// Bakes a loaded map (`source`: its name in messages, and its sh.json source.file when
// the map has no path of its own). Throws Error(Input) naming `source` for a map too
// small for a given order.
BakedMap bakeLoadedMap(const EnvironmentInput& env, const std::string& source,
                       const BakeChoice& choice, const sh::QualityProgress& progress = {});

}  // namespace envlight::cli
