// Projection of lat-long environment maps onto SH with exact texel solid angles.
#pragma once

#include "envlight/core/image.h"
#include "envlight/sh/coefficients.h"

namespace envlight::sh {

// L_lm = sum over texels of L(texel) * (exact integral of Y_lm over the texel): the
// projection of the piecewise-constant map, so a constant map gives exactly
// L00 = sqrt(4 pi) L (texel solid angles per docs/conventions.md are its l = 0 case).
// Double accumulation, rows in parallel (oneTBB), one pass over the pixels. The map must be
// non-empty; its pixels are used as they are (callers clean negatives and NaNs first).
ShRgb projectLatLong(const ImageRGB& map, int order);

// The same sum over the rows rowBegin..rowEnd - 1 only (clamped to the map): by linearity,
// a map changed only in those rows projects onto the old coefficients minus the old rows'
// plus the new rows' (the bake's extraction levels, quality.cpp). Empty range: zeros.
ShRgb projectLatLongRows(const ImageRGB& map, int order, int rowBegin, int rowEnd);

// The same for rows rowBegin..rowBegin + band.height - 1 of a map `height` rows high,
// given as `band` alone (those rows, band.width texels each). 0 <= rowBegin and
// rowBegin + band.height <= height.
ShRgb projectLatLongBand(const ImageRGB& band, int height, int rowBegin, int order);

// The highest order a width x height lat-long map resolves: band L needs more than 2L
// texels around (azimuthal frequency m <= L) and more than L rows, so
// min(height - 1, (width - 1) / 2), capped at kMaxOrder. A 4x2 map supports order 1.
int maxSupportedOrder(int width, int height);

}  // namespace envlight::sh
