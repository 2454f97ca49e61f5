#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>

#include "envlight/sh/extract.h"
#include "source_fit.h"

namespace envlight::sh {

namespace {

// The rect that stands for `a` and `b`: their cores' joint second moments about their joint
// flux centroid (extract.h's shapes: a uniform rectangle with the same second moments on
// the tangent plane there) and their summed flux, as one source's rect has its region's (a
// group's rect conserves the flux too, so sourceFlux gives it back). A radiance that gives
// a surface facing the centroid the sources' summed irradiance instead (exact for that
// normal; for any normal that sees the whole group, irradiance is its dot product with the
// group's vector irradiance) read worse on a hall of six windows in two groups: 0.28 % /
// 1.12 % against 0.20 % / 0.61 %.
std::optional<Light> jointRect(const ExtractedLight& a, const ExtractedLight& b) {
  glm::dvec3 centroid(0.0);
  // Kept between calls: a pair's samples are up to a few MB, fresh memory is a page fault
  // per 4 KiB, and 16 sources make 120 pairs.
  thread_local std::vector<detail::RegionTexel> texels;
  texels.clear();
  texels.reserve(a.coreSamples.size() + b.coreSamples.size());
  for (const ExtractedLight* e : {&a, &b})
    for (const glm::dvec4& sample : e->coreSamples) {
      const glm::dvec3 d(sample);
      centroid += d;
      const double length = glm::length(d);
      if (length > 0.0) texels.push_back({d / length, glm::dvec3(sample.w)});
    }
  if (!(glm::length(centroid) > 0.0)) return std::nullopt;
  // About half a texel of the finer source: a group of tiny sources stays at least that.
  const auto halfTexel = [](const ExtractedLight& e) {
    return std::sqrt(e.solidAngle / double(std::max<std::size_t>(e.texels, 1)));
  };
  std::optional<Light> rect = detail::fitRect(
      texels, glm::normalize(centroid), detail::sourceFlux(a.light) + detail::sourceFlux(b.light),
      std::min(halfTexel(a), halfTexel(b)));
  if (rect) rect->name = a.light.name;
  return rect;
}

std::vector<double> summed(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> s = a;
  for (std::size_t k = 0; k < s.size(); ++k) s[k] += b[k];
  return s;
}

}  // namespace

std::optional<std::vector<ExtractedLight>> groupSources(std::vector<ExtractedLight> sources,
                                                        int count) {
  if (count < 1) return std::nullopt;
  const std::size_t normals = detail::sourceFitNormals().size();
  for (const ExtractedLight& s : sources)
    if (s.coreSamples.empty() || s.regionIrradiance.size() != normals) return std::nullopt;
  // What joining a pair adds to the error of the two kept apart, against both regions' own
  // irradiance: the measure a merge of one source found twice takes (extract.cpp's
  // mergeFits). Each pair's cost is kept while neither side changes, so a join recomputes
  // only the pairs of the group it made; the chosen pair's rect is fitted again, not kept.
  const auto cost = [&](std::size_t i, std::size_t j) {
    const std::optional<Light> rect = jointRect(sources[i], sources[j]);
    if (!rect) return std::numeric_limits<double>::infinity();
    return detail::joinError(*rect, sources[i].light, sources[j].light,
                             summed(sources[i].regionIrradiance, sources[j].regionIrradiance));
  };
  std::vector<std::vector<double>> costs(sources.size(), std::vector<double>(sources.size()));
  for (std::size_t i = 0; i < sources.size(); ++i)
    for (std::size_t j = i + 1; j < sources.size(); ++j) costs[i][j] = cost(i, j);
  while (sources.size() > std::size_t(count)) {
    std::size_t bi = 0, bj = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < sources.size(); ++i)
      for (std::size_t j = i + 1; j < sources.size(); ++j)
        if (costs[i][j] < best) best = costs[i][j], bi = i, bj = j;
    if (!std::isfinite(best)) return std::nullopt;
    ExtractedLight& into = sources[bi];
    const ExtractedLight& other = sources[bj];
    into.light = *jointRect(into, other);
    into.solidAngle += other.solidAngle;
    into.texels += other.texels;
    into.peakOverMean = std::max(into.peakOverMean, other.peakOverMean);
    into.regionIrradiance = summed(into.regionIrradiance, other.regionIrradiance);
    into.coreSamples.insert(into.coreSamples.end(), other.coreSamples.begin(),
                            other.coreSamples.end());
    sources.erase(sources.begin() + std::ptrdiff_t(bj));
    costs.erase(costs.begin() + std::ptrdiff_t(bj));
    for (std::vector<double>& row : costs) row.erase(row.begin() + std::ptrdiff_t(bj));
    for (std::size_t k = 0; k < sources.size(); ++k) {
      if (k < bi) costs[k][bi] = cost(k, bi);
      if (k > bi) costs[bi][k] = cost(bi, k);
    }
  }
  return sources;
}

}  // namespace envlight::sh
