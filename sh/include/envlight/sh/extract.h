// Bright-source extraction: the suns and softboxes of an HDR map, which SH of any low
// order rings on, are fitted as analytic sphere lights (exact irradiance, shadow queries
// of their own) and cut out of the map; only the residual is projected (docs/design.md,
// "Baking").
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include <glm/vec4.hpp>

#include "envlight/core/image.h"
#include "envlight/sh/lights.h"

namespace envlight::sh {

struct ExtractionOptions {
  // A source is a compact bright region: texels connected to the peak whose luminance is
  // at least `peakFraction` of the peak's and `overMean` times the map's mean.
  double peakFraction = 0.02;
  double overMean = 8.0;
  // No source is extracted unless its peak is `minPeakOverMean` times the map's mean:
  // below that the map has no compact source worth a light (windowSearch lowers it).
  double minPeakOverMean = 50.0;
  // Regions larger than this are not compact (a bright sky, a wall): the threshold is
  // doubled, up to half the peak, until the region around the peak is this small.
  double maxSolidAngle = 0.25;  // steradians
  // Texels within this angle of the region's edge join it across darker texels between
  // (radians; 0: 8-connected only). A window's panes, parted by mullions a degree or two
  // wide, are one source, and one rect, not a light per pane.
  double bridgeAngle = 0.0;
  // The region's mean luminance must be this many times its surroundings' (the ring of
  // texels around it): a window is tens of times its room, a bright patch of sky a few
  // times the sky around it. 0: any region.
  double minContrast = 0.0;
  // A source found again merges into the light it belongs to (sameSource) only while the
  // merged light's irradiance stays within this much (luminance, at 128 normals) of
  // both regions' own. Past it the two are distinct sources, one before the other: the sun
  // seen through a window, whose merged light would shine the window's flux from the sun.
  // Infinite: every source found again merges.
  double mergeBudget = std::numeric_limits<double>::infinity();
  // Shaped sources: fit each region with a rect too (a distant rect light, polygon_light.h:
  // centred on the region's flux centroid, its axes and half-extents those of a uniform
  // rectangle with the same second moments on the tangent plane, its radiance the flux over
  // its solid angle) and keep whichever of cap and rect reproduces the region's own
  // irradiance better (the largest error over 128 normals). Off: caps only, for consumers
  // without polygon lights.
  bool shapes = false;
  // Cut the source down to its surroundings: the region grows ring by ring (8-connected)
  // while each ring's mean luminance is below the last one's, and the background is the
  // ring where that stops (or before the cut would pass a hemisphere). The light keeps the core
  // region's shape (its solid angle and second moments) and takes the excess flux of the whole cut.
  // Off: cut at the core's edge, where a softbox's rim and a ring light's halo stay in the
  // residual.
  bool growToFalloff = true;
};

struct ExtractedLight {
  Light light;              // a distant sphere light, or a distant rect (options.shapes)
  double solidAngle = 0.0;  // of the region cut out
  std::size_t texels = 0;
  double peakOverMean = 0.0;
  // The cut region's own irradiance (the luminance of its excess flux, point-sampled) at
  // 128 normals, against which a fit or a merge is judged; empty where neither needs it
  // (no shapes, no merge budget).
  std::vector<double> regionIrradiance;
  // The core region's luminous flux as samples (direction times flux, flux; binned for a
  // large region), from which a group of sources takes its shape (groupSources); empty
  // without shapes.
  std::vector<glm::dvec4> coreSamples;
};

// The search after the compact sources (quality.h's chooseQuality): `compact` with the
// gates for windows, strips of them and tubes. A peak 4x the map's mean and every texel
// above 2x the mean (and 2 % of the peak) around it: windows that carry most of a room's
// light are only a few times its mean, their peak over the mean about 4 pi over their
// solid angle (at 8x, a bay of three windows 35-60 degrees wide kept only their brightest
// tops, or none, took 81 coefficients and missed 1 %). A region stops at pi / 2 sr (a
// glass wall 90 x 60 degrees; past that it is a lit floor or a sky, which the low orders
// hold: a 2048x1024 studio's lit floor cut as candidate lights cost its bake 1.2 s), must
// be 3x as bright as the ring around it (windows, strips and tubes were 27-160x their
// rooms, a real apartment's window 3.8x; the brightest patches of sky and city 1.4-2.6x
// theirs, which as candidates the error never chose made the sky's 2048x1024 bake 0.70 s
// instead of 0.54), and panes parted by mullions up to 3 degrees wide are one region.
ExtractionOptions windowSearch(ExtractionOptions compact);

// Finds the brightest compact source of `map`, fits it as a sphere light conserving its
// flux above the surrounding background (direction = flux-weighted centroid, angular
// radius from the region's solid angle), and replaces the region by that background (the
// mean of the ring of texels around it; the region grown to it: growToFalloff). Returns nothing,
// leaving the map untouched, when no source qualifies. The map must be finite and non-negative.
std::optional<ExtractedLight> extractBrightest(ImageRGB& map,
                                               const ExtractionOptions& options = {});

// One source found twice: the second extraction's caps overlap the first's (the angle
// between their directions is below the sum of their angular radii), as when the glow
// around a softbox's core qualifies again once the core is cut out.
bool sameSource(const Light& a, const Light& b);

// `into` absorbs `other`, one light for one source: the fluxes add, the direction is their
// luminous-flux-weighted mean, the solid angles add (a cap of the region both cut out).
void mergeSources(ExtractedLight& into, const ExtractedLight& other);

// Extracts one more source and adds it to `lights`: merged into an earlier one when
// sameSource (cut at its core's edge, not grown: the glow of a source already cut; and
// extraction goes on, so that each call adds a distinct light), else appended. Returns false when
// no further distinct source qualifies (merges made on the way stay, in `lights` and in the map).
bool extractNextSource(ImageRGB& map, std::vector<ExtractedLight>& lights,
                       const ExtractionOptions& options = {});

// Up to `maxCount` distinct sources, brightest first (extractNextSource).
std::vector<ExtractedLight> extractLights(ImageRGB& map, int maxCount,
                                          const ExtractionOptions& options = {});

// More sources than lights (a row of windows, a ceiling of tubes): `sources` (extracted
// with shapes) merged down to `count` lights, each group one distant rect of its members'
// joint second moments carrying their summed flux. Greedy: each step joins the pair whose
// rect adds the least to the error of the two kept apart, against both regions' own
// irradiance at 128 normals (as a merge of one source found twice is judged). The cuts are the
// members' own, so the residual is the map with every source cut out. Nothing where a pair cannot
// be one rect (more than about 84 degrees from its centroid) before `count` is reached, or where
// the sources carry no samples.
std::optional<std::vector<ExtractedLight>> groupSources(std::vector<ExtractedLight> sources,
                                                        int count);

}  // namespace envlight::sh
