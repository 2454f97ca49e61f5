#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>

#include "envlight/core/luminance.h"
#include "envlight/sh/extract.h"
#include "source_fit.h"

namespace envlight::sh {

namespace {

// A group of sources: its light, with the summed flux and irradiance (luminance, at
// sourceFitNormals) of the sources' own lights, against which it is fitted and judged (not
// against the groups it was made of, whose errors would add up join by join).
struct Group {
  ExtractedLight source;
  glm::dvec3 flux{0.0};
  std::vector<double> irradiance;
};

Group single(ExtractedLight s) {
  Group g;
  g.flux = detail::sourceFlux(s.light);
  for (const glm::dvec3& n : detail::sourceFitNormals())
    g.irradiance.push_back(luminance(exactIrradiance(s.light, glm::dvec3(0.0), n)));
  g.source = std::move(s);
  return g;
}

// `a` and `b` as one source: the rect of their cores' joint second moments about their
// joint flux centroid (extract.h's shapes: a uniform rectangle with the same second moments
// on the tangent plane there) with their members' summed flux, as each source's own rect
// has its region's. A radiance that gives a surface facing the centroid the members'
// summed irradiance instead (exact for that normal; for any normal that sees the whole
// group, irradiance is its dot product with the group's vector irradiance) read worse on a
// hall of six windows in two groups: 0.28 % / 1.12 % against 0.20 % / 0.61 %.
std::optional<Group> joined(const Group& a, const Group& b) {
  Group g;
  ExtractedLight& s = g.source;
  s.coreSamples = a.source.coreSamples;
  s.coreSamples.insert(s.coreSamples.end(), b.source.coreSamples.begin(),
                       b.source.coreSamples.end());
  glm::dvec3 centroid(0.0);
  std::vector<detail::RegionTexel> texels;
  texels.reserve(s.coreSamples.size());
  for (const glm::dvec4& sample : s.coreSamples) {
    const glm::dvec3 d(sample);
    centroid += d;
    const double length = glm::length(d);
    if (length > 0.0) texels.push_back({d / length, glm::dvec3(sample.w)});
  }
  if (!(glm::length(centroid) > 0.0)) return std::nullopt;
  const glm::dvec3 c = glm::normalize(centroid);
  // About half a texel of the finer member: a group of tiny sources stays at least that.
  const auto halfTexel = [](const ExtractedLight& e) {
    return std::sqrt(e.solidAngle / double(std::max<std::size_t>(e.texels, 1)));
  };
  g.flux = a.flux + b.flux;
  const std::optional<Light> rect =
      detail::fitRect(texels, c, g.flux, std::min(halfTexel(a.source), halfTexel(b.source)));
  if (!rect) return std::nullopt;
  s.light = *rect;
  s.light.name = a.source.light.name;
  s.solidAngle = a.source.solidAngle + b.source.solidAngle;
  s.texels = a.source.texels + b.source.texels;
  s.peakOverMean = std::max(a.source.peakOverMean, b.source.peakOverMean);
  s.regionIrradiance = a.source.regionIrradiance;
  for (std::size_t k = 0; k < s.regionIrradiance.size(); ++k)
    s.regionIrradiance[k] += b.source.regionIrradiance[k];
  g.irradiance = a.irradiance;
  for (std::size_t k = 0; k < g.irradiance.size(); ++k) g.irradiance[k] += b.irradiance[k];
  return g;
}

// What joining misplaces: the largest difference, over sourceFitNormals, between the
// group's irradiance and its sources' (lights against lights: against the regions' own
// irradiance, a source's own fit error, large for a cut grown far into its falloff, hid
// what the join added).
double joinCost(const Group& g) {
  const std::vector<glm::dvec3>& normals = detail::sourceFitNormals();
  double worst = 0.0;
  for (std::size_t k = 0; k < normals.size(); ++k) {
    const double e = luminance(exactIrradiance(g.source.light, glm::dvec3(0.0), normals[k]));
    worst = std::max(worst, std::abs(e - g.irradiance[k]));
  }
  return worst;
}

}  // namespace

std::optional<std::vector<ExtractedLight>> groupSources(std::vector<ExtractedLight> sources,
                                                        int count) {
  if (count < 1) return std::nullopt;
  const std::size_t normals = detail::sourceFitNormals().size();
  std::vector<Group> groups;
  for (ExtractedLight& s : sources) {
    if (s.coreSamples.empty() || s.regionIrradiance.size() != normals) return std::nullopt;
    groups.push_back(single(std::move(s)));
  }
  // Every pair's cost, kept while neither side changes: a join recomputes only the pairs of
  // the group it made (the joined groups themselves are made again for the pair chosen,
  // not kept: their samples would take up to a few MB a pair).
  const auto cost = [&](std::size_t i, std::size_t j) {
    const std::optional<Group> g = joined(groups[i], groups[j]);
    return g ? joinCost(*g) : std::numeric_limits<double>::infinity();
  };
  std::vector<std::vector<double>> costs(groups.size(), std::vector<double>(groups.size()));
  for (std::size_t i = 0; i < groups.size(); ++i)
    for (std::size_t j = i + 1; j < groups.size(); ++j) costs[i][j] = cost(i, j);
  while (groups.size() > std::size_t(count)) {
    std::size_t bi = 0, bj = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < groups.size(); ++i)
      for (std::size_t j = i + 1; j < groups.size(); ++j)
        if (costs[i][j] < best) best = costs[i][j], bi = i, bj = j;
    if (!std::isfinite(best)) return std::nullopt;
    groups[bi] = *joined(groups[bi], groups[bj]);
    groups.erase(groups.begin() + std::ptrdiff_t(bj));
    costs.erase(costs.begin() + std::ptrdiff_t(bj));
    for (std::vector<double>& row : costs) row.erase(row.begin() + std::ptrdiff_t(bj));
    for (std::size_t k = 0; k < groups.size(); ++k) {
      if (k < bi) costs[k][bi] = cost(k, bi);
      if (k > bi) costs[bi][k] = cost(bi, k);
    }
  }
  std::vector<ExtractedLight> lights;
  for (Group& g : groups) lights.push_back(std::move(g.source));
  return lights;
}

}  // namespace envlight::sh
