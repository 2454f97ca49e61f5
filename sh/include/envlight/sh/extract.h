// Bright-source extraction: the suns and softboxes of an HDR map, which SH of any low
// order rings on, are fitted as analytic sphere lights (exact irradiance, shadow queries
// of their own) and cut out of the map; only the residual is projected (docs/design.md,
// "Baking").
#pragma once

#include <optional>
#include <vector>

#include "envlight/core/image.h"
#include "envlight/sh/lights.h"

namespace envlight::sh {

struct ExtractionOptions {
  // A source is a compact bright region: texels connected to the peak whose luminance is
  // at least `peakFraction` of the peak's and `overMean` times the map's mean.
  double peakFraction = 0.02;
  double overMean = 8.0;
  // No source is extracted unless its peak is `minPeakOverMean` times the map's mean:
  // below that the map has no compact source worth a light.
  double minPeakOverMean = 50.0;
  // Regions larger than this are not compact (a bright sky, a wall): the threshold is
  // doubled, up to half the peak, until the region around the peak is this small.
  double maxSolidAngle = 0.25;  // steradians
};

struct ExtractedLight {
  Light light;                 // a distant sphere light
  double solidAngle = 0.0;     // of the region cut out
  std::size_t texels = 0;
  double peakOverMean = 0.0;
};

// Finds the brightest compact source of `map`, fits it as a sphere light conserving its
// flux above the surrounding background (direction = flux-weighted centroid, angular
// radius from the region's solid angle), and replaces the region by that background (the
// mean of the ring of texels around it). Returns nothing, leaving the map untouched, when
// no source qualifies. The map must be finite and non-negative.
std::optional<ExtractedLight> extractBrightest(ImageRGB& map, const ExtractionOptions& options = {});

// Up to `maxCount` sources, brightest first.
std::vector<ExtractedLight> extractLights(ImageRGB& map, int maxCount, const ExtractionOptions& options = {});

}  // namespace envlight::sh
