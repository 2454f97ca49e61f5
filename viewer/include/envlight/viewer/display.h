// Display encoding of scene-linear images. Interim: exposure and the sRGB transfer
// function with a clamp; the OpenColorIO display transform of color/
// (docs/design.md, "Colour management") is the full one.
#pragma once

#include "envlight/core/image.h"

namespace envlight::viewer {

// Multiplies by 2^exposureEv, then applies the sRGB inverse EOTF (IEC 61966-2-1) per
// channel, clamped to [0, 1].
ImageRGB encodeSrgb(const ImageRGB& linear, float exposureEv = 0.0f);

}  // namespace envlight::viewer
