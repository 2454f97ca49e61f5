// How an extracted source is fitted and judged (extract.cpp, group_sources.cpp): the rect of
// a region's second moments, the region's own irradiance at a fixed set of normals, and a
// light's error against it (docs/design.md, "Baking").
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "envlight/sh/lights.h"

namespace envlight::sh::detail {

struct RegionTexel {
  glm::dvec3 direction;
  glm::dvec3 flux;  // the texel's radiance above the background times its solid angle
};

// A distant rect with the texels' second moments about the direction `c` (gnomonic
// coordinates on the tangent plane there; a uniform rectangle of half-extent a along a
// principal axis has variance a^2 / 3), its radiance `flux` over its solid angle.
// `minHalf` (about half a texel) keeps a one-texel-wide region from a degenerate rect.
// Nothing where a texel lies more than about 84 degrees from `c` (not compact about it).
std::optional<Light> fitRect(std::span<const RegionTexel> texels, const glm::dvec3& c,
                             const glm::dvec3& flux, double minHalf);

// The normals at which a source's fit is judged (128, a Fibonacci sphere).
const std::vector<glm::dvec3>& sourceFitNormals();

// A region's luminous flux as samples: (direction times flux, flux) per texel, or above
// 16384 texels per 1-degree bin of azimuth and polar angle (at the bin's flux-weighted mean
// direction): 128 normals times a million texels (the lit floor of a 2048x1024 studio)
// were most of its bake.
std::vector<glm::dvec4> fluxSamples(std::span<const RegionTexel> texels);

// The samples' own irradiance (luminance) at sourceFitNormals.
std::vector<double> sampleIrradiance(std::span<const glm::dvec4> samples);

// The largest difference, over sourceFitNormals, between the summed exact irradiance of
// `lights` (luminance) and `region` (a sampleIrradiance).
double sourceError(std::span<const Light> lights, const std::vector<double>& region);
double sourceError(const Light& light, const std::vector<double>& region);

// What standing for the lights `a` and `b` by `joined` adds to the error of the two kept
// apart, against `region` (both regions' own irradiance summed): what a merge of one
// source found twice (extract.cpp's mergeFits) and a group of sources (groupSources) cost.
double joinError(const Light& joined, const Light& a, const Light& b,
                 const std::vector<double>& region);

// A distant source's flux: a cap's from its facing irradiance E = F (1 + cos a) / 2
// (extract.cpp's fitRegion), a polygon's its radiance times its solid angle.
glm::dvec3 sourceFlux(const Light& l);

}  // namespace envlight::sh::detail
