// The bake of `envlight bake` as a library call, for envlight.bake: the choice of order
// and extracted lights against the irradiance-error tolerance, on an environment already
// loaded and cleaned (cli/environment_input.h). No output files, no printing.
//
// TEMPORARY: this follows cli/bake_command.cpp's runBake step for step (reference
// irradiance, extraction levels, smallest order then fewest lights within the tolerance),
// because the choice is not yet a function of sh/. When it is, envlight.bake calls that
// and this file goes.
#pragma once

#include <string>

#include "environment_input.h"
#include "envlight/sh/sh_json.h"
#include "envlight/sh/window.h"

namespace envlight::python {

struct BakeRequest {
  std::string order = "auto";          // an integer 0..kMaxOrder, or "auto"
  std::string extractLights = "auto";  // 0..16, or "auto"
  std::string tolerance = "0.01";      // as --tolerance: "1%" or "0.01"
  std::string window = "auto";         // as --window
  int normals = 1024;                  // as --normals
};

// The request checked, before any map is read (as the CLI does: a usage error must not
// wait for a large map to load). Throws the CLI's errors word for word: Error(Usage)
// naming the option (--order, --extract-lights, --tolerance, --window, --normals).
struct CheckedBake {
  bool autoOrder = true;
  int order = 0;
  bool extractAuto = true;
  int maxLights = 0;
  double tolerance = 0.01;
  std::string toleranceText;
  sh::WindowKind window = sh::WindowKind::Auto;
  int normals = 1024;
};
CheckedBake checkBakeRequest(const BakeRequest& request);

// Throws Error(Input) naming `source` for a map too small for a given order.
sh::ShFile bakeEnvironment(const cli::EnvironmentInput& env, const std::string& source,
                           const CheckedBake& request);

}  // namespace envlight::python
