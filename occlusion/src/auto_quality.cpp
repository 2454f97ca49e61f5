#include "envlight/occlusion/auto_quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/occlusion.h"

namespace envlight {

namespace {

void checkTolerance(double tolerance) {
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throwUsageError("--quality", "the tolerance must be between 0 and 100 %");
}

// Disks in a fixed random order, so that a prefix is a uniform subsample of receivers and
// receiver r of the prefix is disk r of the tree (computeOcclusion skips receiver r's own
// disk by that index).
DiskSet permuted(const DiskSet& d, const std::vector<std::uint32_t>& order) {
  DiskSet p;
  for (std::uint32_t i : order) {
    p.position.push_back(d.position[i]);
    p.normal.push_back(d.normal[i]);
    p.area.push_back(d.area[i]);
  }
  return p;
}

DiskSet prefix(const DiskSet& d, std::size_t n) {
  DiskSet p;
  p.position.assign(d.position.begin(), d.position.begin() + std::ptrdiff_t(n));
  p.normal.assign(d.normal.begin(), d.normal.begin() + std::ptrdiff_t(n));
  p.area.assign(d.area.begin(), d.area.begin() + std::ptrdiff_t(n));
  return p;
}

void aoErrors(const std::vector<float>& ao, const std::vector<float>& ref, double& mean,
              double& p95) {
  std::vector<double> e(ao.size());
  for (std::size_t i = 0; i < ao.size(); ++i) e[i] = std::abs(double(ao[i]) - double(ref[i]));
  mean = e.empty() ? 0.0 : std::accumulate(e.begin(), e.end(), 0.0) / double(e.size());
  std::sort(e.begin(), e.end());
  p95 = e.empty() ? 0.0 : e[std::min(e.size() - 1, std::size_t(0.95 * double(e.size())))];
}

}  // namespace

double parseQualityTolerance(const std::string& text, const std::string& option) {
  std::string t = text;
  double scale = 1.0;
  if (!t.empty() && t.back() == '%') {
    t.pop_back();
    scale = 0.01;
  }
  try {
    std::size_t used = 0;
    const double v = std::stod(t, &used) * scale;
    if (used == t.size() && v > 0.0 && v < 1.0) return v;
  } catch (const std::exception&) {
  }
  throwUsageError(option, "'" + text + "' is not a tolerance between 0 and 100% (e.g. 2% or 0.02)");
}

namespace {

// The receivers every occlusion measurement here uses: the pose's disks in a fixed
// random order (welded by the rest pose, so disk r is the same surface point in every
// pose), their tree, and the first `options.receivers` of them.
struct Subsample {
  DiskSet all, receivers;
  DiskTree tree;
};

Subsample makeSubsample(const Mesh& mesh, const std::vector<glm::vec3>& positions,
                        const OcclusionQualityOptions& options) {
  std::size_t diskCount = 0;
  const std::vector<std::uint32_t> weld =
      weldByPosition(mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0], &diskCount);
  const DiskSet disks = buildDisks(positions, mesh.triangles, weld, diskCount);
  std::vector<std::uint32_t> order(disks.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(options.seed));
  Subsample s;
  s.all = permuted(disks, order);
  const std::vector<glm::vec2> uvs0 = diskUvs(disks, mesh.uvs);
  std::vector<glm::vec2> uvs;
  if (!uvs0.empty())
    for (std::uint32_t i : order) uvs.push_back(uvs0[i]);
  s.tree = buildNamedDiskTree(options.tree, s.all, uvs);
  s.receivers = prefix(s.all, std::min(options.receivers, s.all.size()));
  return s;
}

}  // namespace

OcclusionQualityChoice chooseOcclusionQuality(const Mesh& mesh,
                                              const std::vector<glm::vec3>& positions,
                                              double tolerance,
                                              const OcclusionQualityOptions& options) {
  checkTolerance(tolerance);
  if (options.lods.empty() || options.directions.empty())
    throwUsageError("--quality", "no candidates to search");
  const Subsample sample = makeSubsample(mesh, positions, options);
  const DiskSet& all = sample.all;
  const DiskSet& receivers = sample.receivers;
  const DiskTree& tree = sample.tree;

  OcclusionOptions exact;
  exact.lod = 0.0f;  // every node opened: every disk, as brute force
  exact.combine = options.combine;
  const std::vector<float> reference =
      computeOcclusion(receivers, tree, makeHemisphereDirections(64), exact).ao;

  OcclusionQualityChoice choice;
  choice.receivers = receivers.size();
  const OcclusionCandidate* best = nullptr;
  bool met = false;
  for (float lod : options.lods) {
    for (int n : options.directions) {
      OcclusionOptions o;
      o.lod = lod;
      o.combine = options.combine;
      const HemisphereDirections dirs = makeHemisphereDirections(n);
      OcclusionCandidate c{lod, n, 0.0, 0.0, INFINITY};
      std::vector<float> ao;
      for (int rep = 0; rep < 3; ++rep) {
        const Stopwatch sw;
        ao = computeOcclusion(receivers, tree, dirs, o).ao;
        c.ms = std::min(c.ms, sw.milliseconds());
      }
      aoErrors(ao, reference, c.meanError, c.p95Error);
      choice.candidates.push_back(c);
    }
  }
  for (const OcclusionCandidate& c : choice.candidates) {
    const bool ok = c.meanError <= tolerance;
    if (ok && (!met || c.ms < best->ms)) best = &c, met = true;
    if (!met && (!best || c.meanError < best->meanError)) best = &c;
  }
  choice.lod = best->lod;
  choice.directions = best->directions;
  choice.meanError = best->meanError;
  choice.p95Error = best->p95Error;
  choice.ms = best->ms;
  choice.estimatedFrameMs =
      best->ms * double(all.size()) / double(std::max<std::size_t>(receivers.size(), 1));
  choice.met = met;
  return choice;
}

UpdateIntervalChoice chooseUpdateInterval(const Mesh& mesh, double tolerance,
                                          const OcclusionQualityChoice& quality,
                                          const OcclusionQualityOptions& options) {
  checkTolerance(tolerance);
  UpdateIntervalChoice choice;
  const std::size_t frames = frameCount(mesh);
  choice.animated = mesh.animated() && frames > 1;
  if (!choice.animated) return choice;
  OcclusionOptions o;
  o.lod = quality.lod;
  o.combine = options.combine;
  const HemisphereDirections dirs = makeHemisphereDirections(quality.directions);
  auto aoAt = [&](std::size_t f) {
    const Subsample sample = makeSubsample(mesh, poseAtFrame(mesh, f % frames), options);
    return computeOcclusion(sample.receivers, sample.tree, dirs, o).ao;
  };
  // Four start frames spread over the clip; for each interval the stalest frame it
  // serves (k - 1 frames on) against the start.
  std::vector<std::size_t> starts;
  for (std::size_t q = 0; q < 4; ++q) starts.push_back(q * frames / 4);
  std::vector<std::vector<float>> startAo;
  for (std::size_t s0 : starts) startAo.push_back(aoAt(s0));
  for (int k : {2, 4, 8}) {
    if (std::size_t(k) > frames) break;
    double worst = 0.0;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const std::vector<float> later = aoAt(starts[i] + std::size_t(k - 1));
      double mean = 0.0, p95 = 0.0;
      aoErrors(later, startAo[i], mean, p95);
      worst = std::max(worst, mean);
    }
    choice.candidates.push_back({k, worst});
    if (worst > tolerance) break;  // longer intervals only go staler
    choice.every = k;
    choice.staleError = worst;
  }
  return choice;
}

std::string describe(const UpdateIntervalChoice& c) {
  if (!c.animated) return "static: shaded once";
  char buf[200];
  if (c.every == 1 && !c.candidates.empty()) {
    std::snprintf(
        buf, sizeof buf,
        "shade every frame (reusing one for %d frames changes AO by %.4f mean, over the tolerance)",
        c.candidates[0].every, c.candidates[0].staleError);
    return buf;
  }
  std::snprintf(buf, sizeof buf,
                "shade every %d frame%s (AO changes by %.4f mean at most over an interval)",
                c.every, c.every == 1 ? "" : "s", c.staleError);
  return buf;
}

void applyQuality(const OcclusionQualityChoice& choice, MeshShadingOptions& options) {
  options.occlusion.lod = choice.lod;
  options.directions = choice.directions;
}

std::string describe(const OcclusionQualityChoice& c) {
  char buf[320];
  std::snprintf(
      buf, sizeof buf,
      "lod %.3g, %d directions: AO error %.4f mean, %.4f p95 against the lod-0 tree at 64 "
      "directions on %zu "
      "receivers (%s); %.1f ms there, about %.0f ms per frame",
      double(c.lod), c.directions, c.meanError, c.p95Error, c.receivers,
      c.met ? "meets the tolerance" : "nothing met the tolerance: the most accurate candidate",
      c.ms, c.estimatedFrameMs);
  return buf;
}

}  // namespace envlight
