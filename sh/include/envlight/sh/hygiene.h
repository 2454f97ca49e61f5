// Input hygiene for environment maps before projection. Lossy EXR compression leaves
// negative pixels in most real HDRIs (every map bundled here has some); NaN/Inf pixels
// come from broken files or renders and would poison every coefficient.
#pragma once

#include <cstddef>
#include <string>

#include "envlight/core/image.h"

namespace envlight::sh {

struct HygieneReport {
  std::size_t clampedNegatives = 0;  // channel values set to zero
  double clampedEnergyShare = 0.0;   // their |energy| / the map's |energy|
  std::size_t fixedNonFinite = 0;    // channel values replaced (fixNonFinite)
};

// Clamps negative channel values to zero and reports them. Non-finite (NaN/Inf) channel
// values are an Error(Input) naming `source`, how many there are and the first pixel --
// unless `fixNonFinite`, which replaces each by the mean of the finite values of that
// channel among its 8 neighbours (wrapping in u), repeated until none is left (0 where a
// whole map channel is non-finite).
HygieneReport sanitiseEnvironment(ImageRGB& map, const std::string& source,
                                  bool fixNonFinite = false);

// "clamped N negative channel values to zero (S% of the absolute energy)" and the
// non-finite values fixed, or empty.
std::string describe(const HygieneReport& report);

}  // namespace envlight::sh
