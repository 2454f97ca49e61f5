// Lighting for the commands that shade: a baked sh.json, or an environment map baked on
// the spot (bright sources extracted as lights, the residual at a fixed order), plus
// analytic lights from lights.json.
#pragma once

#include <string>
#include <vector>

#include "envlight/sh/accuracy.h"

namespace envlight::cli {

struct LightingRequest {
  std::string env, shFile, lights;
  int order = 4;          // SH order of the residual when baking --env on the spot
  int extractLights = 4;  // at most this many bright sources become lights
};

// Returns false (and leaves `model` empty) when the request names no lighting at all.
// Notes for the user (clamped pixels, extracted lights) are appended to `notes`.
bool loadLighting(const LightingRequest& request, sh::LightingModel& model,
                  std::vector<std::string>& notes);

}  // namespace envlight::cli
