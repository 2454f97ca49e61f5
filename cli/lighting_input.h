// Lighting for the commands that shade: a baked sh.json, or an environment map baked on
// the spot (bright sources extracted as lights, the residual at a fixed order), plus
// analytic lights from lights.json.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "envlight/core/image.h"
#include "envlight/sh/accuracy.h"

namespace envlight::cli {

// --env is lit as `envlight bake` would bake it with the same --order, --extract-lights
// and --tolerance (sh::chooseQuality): auto (< 0, the default) takes the smallest order,
// then the fewest lights, within `tolerance`; a given one is kept (parseOrderChoice and
// parseLightsChoice, environment_input.h, read the options).
struct LightingRequest {
  std::string env, shFile, lights;
  int order = -1;          // SH order of the residual when baking --env on the spot; < 0: auto
  int extractLights = -1;  // bright sources extracted as lights; < 0: auto (0..4)
  double tolerance = 0.01;
};

// Returns false (and leaves `model` empty) when the request names no lighting at all.
// Notes for the user (clamped pixels, extracted lights) are appended to `notes`. The
// lights read from request.lights come last in model.lights, `fileLights` of them.
// `map`, when given, receives the cleaned lat-long map read for request.env (empty
// without one), so that a caller showing it does not read it again.
bool loadLighting(const LightingRequest& request, sh::LightingModel& model,
                  std::vector<std::string>& notes, std::size_t* fileLights = nullptr,
                  ImageRGB* map = nullptr);

// Refuses, before the GPU pipeline runs, a light of lights.json `file` that the GPU shading path
// cannot take (a polygon of more than kGpuPolygonCorners corners): Error(Usage) naming the
// file, the light's index in it, the problem and the way out (--backend cpu). The file's
// lights are the last `fileLights` of `lights`, in its order.
void requireGpuShadable(const std::string& file, const std::vector<sh::Light>& lights,
                        std::size_t fileLights);

}  // namespace envlight::cli
