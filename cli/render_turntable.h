// `envlight render --env-rotate A[:B]`: the environment turned about +Y, from A degrees at
// the first frame towards B (a lighting turntable). The map's SH and the lights that came
// with it (extracted or in sh.json) turn; the analytic --lights stay in the world frame,
// as in envlight-view.
#pragma once

#include <cstddef>
#include <string>

#include "envlight/sh/accuracy.h"

namespace envlight::cli {

struct EnvRotation {
  double fromDegrees = 0.0, toDegrees = 0.0;
  std::size_t turnedLights = 0;  // the model's first lights, the environment's own
  // Frame f of `count` is at A + (B - A) f / count: a full turn (0:360) loops without
  // repeating its first frame. One frame: A.
  double degreesAt(int f, int count) const;
};

// "A" or "A:B" in degrees (finite, |x| <= 1e6); Error(Usage, "--env-rotate") otherwise.
EnvRotation parseEnvRotation(const std::string& text);

// `lighting` turned by `degrees` about +Y: sh::rotateAboutY on the residual, the first
// `turnedLights` lights' directions (and positions) turned with it.
sh::LightingModel turnedLighting(const sh::LightingModel& lighting, double degrees,
                                 std::size_t turnedLights);

}  // namespace envlight::cli
