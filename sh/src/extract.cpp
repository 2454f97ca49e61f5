#include "envlight/sh/extract.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "envlight/core/huge_pages.h"
#include "envlight/core/latlong.h"
#include "envlight/core/luminance.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/polygon_light.h"
#include "source_fit.h"

namespace envlight::sh {

using detail::fitRect;
using detail::fluxSamples;
using detail::RegionTexel;
using detail::sampleIrradiance;
using detail::sourceError;

namespace {

// The 8 neighbours of a texel on the sphere: wrapping in u; across a pole the row stays
// at the pole and u turns by half a turn.
template <typename F>
void forNeighbours(int i, int j, int w, int h, F&& f) {
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      if (!di && !dj) continue;
      int jj = j + dj, ii = i + di;
      if (jj < 0 || jj >= h) {
        jj = jj < 0 ? 0 : h - 1;
        ii += w / 2;
      }
      f(((ii % w) + w) % w, jj);
    }
  }
}

// Texels within `angle` of texel (i, j): an ellipse in texels about it, as wide in u as its
// row's latitude needs, wrapping in u, rows clamped at the poles; at most 9 x 9 of them, a
// grid `stride` texels apart, so that the cost does not grow with the map's resolution.
// Bridging needs no more: what lies across a gap is a region wider than the stride.
template <typename F>
void forTexelsWithin(int i, int j, int w, int h, double angle, F&& f) {
  const double rowStep = std::numbers::pi / h, columnStep = 2.0 * std::numbers::pi / w;
  const int rows = int(std::ceil(angle / rowStep)), rowStride = std::max(1, rows / 4);
  for (int dj = -rows; dj <= rows; dj += rowStride) {
    const int jj = j + dj;
    if (jj < 0 || jj >= h) continue;
    const double dv = dj * rowStep;
    const double across = std::sqrt(std::max(angle * angle - dv * dv, 0.0));
    const double rowWidth = columnStep * std::max(std::sin((jj + 0.5) * rowStep), 1e-6);
    const int columns = int(std::min(double(w / 2), std::floor(across / rowWidth)));
    const int columnStride = std::max(1, columns / 4);
    for (int di = -columns; di <= columns; di += columnStride) f(((i + di) % w + w) % w, jj);
  }
}

// Texel centre directions and solid angles of a w x h lat-long map, from latlong.h's, a
// row's polar angle and a column's azimuth each taken once: the mapping separates.
class TexelTable {
 public:
  TexelTable(int w, int h) : w_(w), row_(std::size_t(h)), column_(std::size_t(w)) {
    for (int j = 0; j < h; ++j) {
      const glm::dvec3 d = latlong::pixelCentreDirection(0, j, w, h);
      row_[std::size_t(j)] = {std::hypot(d.x, d.z), d.y, latlong::rowTexelSolidAngle(j, w, h)};
    }
    for (int i = 0; i < w; ++i) {
      const glm::dvec3 d = latlong::pixelCentreDirection(i, h / 2, w, h);
      const double s = std::hypot(d.x, d.z);
      column_[std::size_t(i)] = {d.x / s, -d.z / s, 0.0};
    }
  }
  glm::dvec3 direction(std::size_t p) const {
    const Trig& r = row_[p / std::size_t(w_)];
    const Trig& c = column_[p % std::size_t(w_)];
    return {r.sin * c.sin, r.cos, -r.sin * c.cos};
  }
  double solidAngle(std::size_t p) const { return row_[p / std::size_t(w_)].omega; }

 private:
  struct Trig {
    double sin, cos, omega;
  };
  int w_;
  std::vector<Trig> row_, column_;
};

// The light for the texels `region` of `map` above `background` (their first `core` the
// region found above the threshold, of solid angle `solidAngle`; `peak` its brightest): a
// cap of that solid angle about the flux centroid conserving the flux, or (options.shapes)
// the rect of the core's second moments where that reproduces the region's own
// irradiance better. The map is not changed.
ExtractedLight fitRegion(const ImageRGB& map, const TexelTable& table,
                         std::span<const std::size_t> region, const glm::dvec3& background,
                         double solidAngle, std::size_t core, std::size_t peak,
                         const ExtractionOptions& options) {
  glm::dvec3 flux(0.0), centroid(0.0);
  std::vector<RegionTexel> texels;
  // A lit floor's region is 13 MB of texels at 2048 x 1024: a fifth of that bake's faults.
  reserveOnHugePages(texels, region.size());
  for (std::size_t p : region) {
    const double dOmega = table.solidAngle(p);
    const glm::dvec3 excess = glm::max(glm::dvec3(map.pixels[p]) - background, glm::dvec3(0.0));
    flux += excess * dOmega;
    const double lum = luminance(excess);
    const glm::dvec3 d = table.direction(p);
    centroid += lum * dOmega * d;
    texels.push_back({d, excess * dOmega});
  }
  ExtractedLight result;
  result.texels = region.size();
  result.solidAngle = solidAngle;
  Light& light = result.light;
  light.type = LightType::Sphere;
  light.direction = glm::length(centroid) > 0.0 ? glm::normalize(centroid) : table.direction(peak);
  // A uniform cap of the region's solid angle: Omega = 2 pi (1 - cos a). Its flux F and
  // its facing irradiance E = L pi sin^2 a relate by E = F (1 + cos a) / 2.
  const double cosA = 1.0 - solidAngle / (2.0 * std::numbers::pi);
  light.angularRadius = std::acos(std::clamp(cosA, -1.0, 1.0));
  light.color = flux * (0.5 * (1.0 + cosA));
  light.intensity = 1.0;
  light.name = "extracted";
  // Only a shape's fit and a merge's or a grown cut's budget judge by it. The core's
  // samples are kept for a group's shape (groupSources); the rings' only add irradiance.
  const std::span<const RegionTexel> all(texels), coreTexels = all.first(core);
  if (options.shapes || std::isfinite(options.mergeBudget)) {
    std::vector<glm::dvec4> samples = fluxSamples(coreTexels);
    result.regionIrradiance = sampleIrradiance(samples);
    if (core < texels.size()) {
      const std::vector<double> rings = sampleIrradiance(fluxSamples(all.subspan(core)));
      for (std::size_t k = 0; k < rings.size(); ++k) result.regionIrradiance[k] += rings[k];
    }
    if (options.shapes) result.coreSamples = std::move(samples);
  }
  if (options.shapes) {
    const std::optional<Light> rect =
        fitRect(coreTexels, light.direction, flux, std::sqrt(solidAngle / double(core)));
    const std::vector<double>& own = result.regionIrradiance;
    if (rect && sourceError(*rect, own) < sourceError(light, own)) {
      light = *rect;
      light.name = "extracted";
    }
  }
  return result;
}

// The texels a cut overwrote, with their values before it, to undo it.
using CutLog = std::vector<std::pair<std::size_t, glm::vec3>>;

std::optional<ExtractedLight> extractLogged(ImageRGB& map, const ExtractionOptions& options,
                                            CutLog* log) {
  const int w = map.width, h = map.height;
  if (w < 2 || h < 2) return std::nullopt;
  const TexelTable table(w, h);
  // Mean luminance over the sphere (solid-angle weighted) and the peak texel.
  double mean = 0.0;
  std::size_t peak = 0;
  double peakLum = -1.0;
  for (int j = 0; j < h; ++j) {
    const double dOmega = latlong::rowTexelSolidAngle(j, w, h);
    for (int i = 0; i < w; ++i) {
      const double l = double(luminance(map.at(i, j)));
      mean += l * dOmega;
      if (l > peakLum) peakLum = l, peak = std::size_t(j) * w + i;
    }
  }
  mean /= 4.0 * std::numbers::pi;
  if (!(mean > 0.0) || peakLum < options.minPeakOverMean * mean) return std::nullopt;

  // Flood fill from the peak over texels above the threshold. A region that spreads
  // beyond maxSolidAngle (a softbox glowing into a lit wall) is retried with a higher
  // threshold, keeping its compact core.
  std::vector<char> inRegion;
  std::vector<std::size_t> region;
  double solidAngle = 0.0;
  bool compact = false;
  double lastThreshold = -1.0;
  for (double fraction = options.peakFraction; fraction <= 0.5 && !compact; fraction *= 2.0) {
    const double threshold = std::max(fraction * peakLum, options.overMean * mean);
    if (threshold == lastThreshold) continue;  // held at overMean: the same region again
    lastThreshold = threshold;
    inRegion.assign(map.pixels.size(), 0);
    region.clear();
    std::vector<std::size_t> stack = {peak};
    inRegion[peak] = 1;
    solidAngle = 0.0;
    compact = true;
    while (!stack.empty() && compact) {
      const std::size_t p = stack.back();
      stack.pop_back();
      region.push_back(p);
      const int i = int(p % w), j = int(p / w);
      solidAngle += table.solidAngle(p);
      compact = solidAngle <= options.maxSolidAngle;
      const auto dark = [&](int ii, int jj) {
        return double(luminance(map.pixels[std::size_t(jj) * w + ii])) < threshold;
      };
      bool edge = false;
      const auto join = [&](int ii, int jj) {
        const std::size_t q = std::size_t(jj) * w + ii;
        if (inRegion[q]) return;
        if (dark(ii, jj)) {
          edge = true;
        } else {
          inRegion[q] = 1;
          stack.push_back(q);
        }
      };
      forNeighbours(i, j, w, h, join);
      // Only a texel at the edge of a gap two texels deep or more (a mullion, not a dark
      // speck in the region's texture) looks further, so bridging costs about the outline.
      if (edge && options.bridgeAngle > 0.0 && j >= 2 && j + 2 < h) {
        bool gap = false;
        for (int dj = -1; dj <= 1 && !gap; ++dj)
          for (int di = -1; di <= 1 && !gap; ++di)
            gap = (di || dj) && dark((i + di + w) % w, j + dj) &&
                  dark((i + 2 * di + 2 * w) % w, j + 2 * dj);
        if (gap) forTexelsWithin(i, j, w, h, options.bridgeAngle, join);
      }
    }
  }
  if (!compact) return std::nullopt;

  // Background: the mean of the ring of texels just outside the region. Grown (options
  // .growToFalloff), the cut takes ring after ring while each is darker than the last: the
  // source's own falloff (a softbox's rim, a ring light's halo) down to its surroundings,
  // whose level is then the background. Cut at the core's edge instead, the rest of the
  // source stays in the residual as a bright plateau, its edge a step the SH rings on
  // (docs/design.md, "Baking"). The light keeps the core's shape.
  const std::size_t core = region.size();
  enum : char { kOut = 0, kIn = 1, kRing = 2, kNext = 3 };
  const auto ringOutside = [&](const std::vector<std::size_t>& from, char mark,
                               std::vector<std::size_t>& ring, double& weight) {
    glm::dvec3 sum(0.0);
    weight = 0.0;
    ring.clear();
    for (std::size_t p : from) {
      forNeighbours(int(p % w), int(p / w), w, h, [&](int ii, int jj) {
        const std::size_t q = std::size_t(jj) * w + ii;
        if (inRegion[q] != kOut) return;
        inRegion[q] = mark;
        ring.push_back(q);
        const double dOmega = table.solidAngle(q);
        sum += glm::dvec3(map.pixels[q]) * dOmega;
        weight += dOmega;
      });
    }
    return weight > 0.0 ? sum / weight : glm::dvec3(0.0);
  };
  // A cut past a hemisphere is no compact source, whatever the map falls off like.
  std::vector<std::size_t> ring, next;
  double ringAngle = 0.0, nextAngle = 0.0, cutAngle = solidAngle;
  glm::dvec3 background = ringOutside(region, kRing, ring, ringAngle);
  const glm::dvec3 coreBackground = background;
  if (options.minContrast > 0.0) {
    double sum = 0.0;
    for (std::size_t q = 0; q < core; ++q)
      sum += double(luminance(map.pixels[region[q]])) * table.solidAngle(region[q]);
    if (!(sum / solidAngle >= options.minContrast * luminance(coreBackground))) return std::nullopt;
  }
  while (options.growToFalloff && !ring.empty()) {
    const glm::dvec3 outer = ringOutside(ring, kNext, next, nextAngle);
    if (next.empty() || !(luminance(outer) < luminance(background)) ||
        cutAngle + ringAngle > 2.0 * std::numbers::pi)
      break;
    cutAngle += ringAngle;
    ringAngle = nextAngle;
    for (std::size_t q : ring) inRegion[q] = kIn;
    for (std::size_t q : next) inRegion[q] = kRing;
    region.insert(region.end(), ring.begin(), ring.end());
    background = outer;
    std::swap(ring, next);
  }

  // The grown cut is one light of the core's shape: where that misplaces the rings' flux
  // by more than a merge may (ExtractionOptions::mergeBudget), the rings are a source of
  // their own, and the cut stops at the core's edge: a window around the sun seen through
  // it falls off into a darker wall ring by ring too, and grown, the sun's light carried it.
  ExtractedLight result =
      fitRegion(map, table, region, background, solidAngle, core, peak, options);
  if (region.size() > core && std::isfinite(options.mergeBudget)) {
    ExtractedLight coreOnly =
        fitRegion(map, table, std::span<const std::size_t>(region).first(core), coreBackground,
                  solidAngle, core, peak, options);
    if (sourceError(result.light, result.regionIrradiance) -
            sourceError(coreOnly.light, coreOnly.regionIrradiance) >
        options.mergeBudget) {
      result = std::move(coreOnly);
      region.resize(core);
      background = coreBackground;
    }
  }
  result.peakOverMean = peakLum / mean;
  for (std::size_t p : region) {
    if (log) log->emplace_back(p, map.pixels[p]);
    map.pixels[p] = glm::vec3(background);
  }
  return result;
}

}  // namespace

ExtractionOptions windowSearch(ExtractionOptions compact) {
  compact.minPeakOverMean = 4.0;
  compact.overMean = 2.0;
  compact.maxSolidAngle = 0.5 * std::numbers::pi;
  compact.minContrast = 3.0;
  compact.bridgeAngle = 3.0 * std::numbers::pi / 180.0;
  return compact;
}

std::optional<ExtractedLight> extractBrightest(ImageRGB& map, const ExtractionOptions& options) {
  return extractLogged(map, options, nullptr);
}

namespace {

// Whether direction d falls within a light's extent: a polygon's own corners, a cap's cone.
bool holds(const Light& l, const glm::dvec3& d) {
  if (l.type == LightType::Polygon) return insidePolygon(orientedPolygon(l, glm::dvec3(0.0)), d);
  return std::acos(std::clamp(glm::dot(l.direction, d), -1.0, 1.0)) < l.angularRadius;
}

}  // namespace

bool sameSource(const Light& a, const Light& b) {
  // With a rect, one must hold the other's centre (the glow about a softbox, the source
  // found again): their bounding cones overlap for rects side by side too (parallel strips
  // of windows, rows of tubes), which are distinct sources, and a rect merged with its
  // neighbour keeps its own shape, misplacing the other's flux.
  if (a.type == LightType::Polygon || b.type == LightType::Polygon)
    return holds(a, b.direction) || holds(b, a.direction);
  const double angle = std::acos(std::clamp(glm::dot(a.direction, b.direction), -1.0, 1.0));
  return angle < a.angularRadius + b.angularRadius;
}

void mergeSources(ExtractedLight& into, const ExtractedLight& other) {
  Light& l = into.light;
  const glm::dvec3 fa = detail::sourceFlux(l), fb = detail::sourceFlux(other.light);
  const glm::dvec3 d = luminance(fa) * l.direction + luminance(fb) * other.light.direction;
  if (glm::length(d) > 0.0) l.direction = glm::normalize(d);
  into.solidAngle += other.solidAngle;
  into.texels += other.texels;
  into.peakOverMean = std::max(into.peakOverMean, other.peakOverMean);
  if (into.regionIrradiance.size() == other.regionIrradiance.size()) {
    for (std::size_t k = 0; k < into.regionIrradiance.size(); ++k)
      into.regionIrradiance[k] += other.regionIrradiance[k];
  }
  into.coreSamples.insert(into.coreSamples.end(), other.coreSamples.begin(),
                          other.coreSamples.end());
  if (l.type == LightType::Polygon) {  // a rect keeps its shape and takes the flux
    l.color = (fa + fb) / polygonSolidAngle(l.vertices);
    l.intensity = 1.0;
    return;
  }
  const double cosA = std::clamp(1.0 - into.solidAngle / (2.0 * std::numbers::pi), -1.0, 1.0);
  l.angularRadius = std::acos(cosA);
  l.color = (fa + fb) * (0.5 * (1.0 + cosA));
  l.intensity = 1.0;
}

namespace {

// Whether `other` may merge into `into` (ExtractionOptions::mergeBudget): what the merge
// adds to the error of the two lights kept apart, both against both regions' own
// irradiance (their own fits' errors are not the merge's).
bool mergeFits(const ExtractedLight& into, const ExtractedLight& other, double budget) {
  if (!std::isfinite(budget)) return true;
  if (into.regionIrradiance.size() != other.regionIrradiance.size()) return true;
  ExtractedLight merged = into;
  mergeSources(merged, other);
  return detail::joinError(merged.light, into.light, other.light, merged.regionIrradiance) <=
         budget;
}

}  // namespace

bool extractNextSource(ImageRGB& map, std::vector<ExtractedLight>& lights,
                       const ExtractionOptions& options) {
  // Each merge cuts texels out of the map, so this ends; the bound is for safety only.
  for (int attempt = 0; attempt < 64; ++attempt) {
    // A source found again (the glow around one already cut) merges into it cut at its
    // own edge, not grown: growing it would pour the surrounding sky into the light.
    CutLog cut;
    auto next = extractLogged(map, options, options.growToFalloff ? &cut : nullptr);
    if (!next) return false;
    const auto sameAsNext = [&](const ExtractedLight& l) {
      return sameSource(l.light, next->light);
    };
    auto same = std::find_if(lights.begin(), lights.end(), sameAsNext);
    if (same != lights.end() && options.growToFalloff) {
      for (const auto& [p, value] : cut) map.pixels[p] = value;
      ExtractionOptions atItsEdge = options;
      atItsEdge.growToFalloff = false;
      next = extractBrightest(map, atItsEdge);
      if (!next) return false;
      same = std::find_if(lights.begin(), lights.end(), sameAsNext);
    }
    if (same != lights.end() && !mergeFits(*same, *next, options.mergeBudget)) same = lights.end();
    if (same == lights.end()) {
      lights.push_back(*next);
      return true;
    }
    mergeSources(*same, *next);
  }
  return false;
}

std::vector<ExtractedLight> extractLights(ImageRGB& map, int maxCount,
                                          const ExtractionOptions& options) {
  std::vector<ExtractedLight> lights;
  while (int(lights.size()) < maxCount && extractNextSource(map, lights, options)) {
  }
  return lights;
}

}  // namespace envlight::sh
