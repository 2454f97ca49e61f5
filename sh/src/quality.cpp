#include "envlight/sh/quality.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "envlight/core/error.h"
#include "envlight/core/luminance.h"
#include "envlight/core/stopwatch.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/cubemap_projection.h"
#include "envlight/sh/dering.h"
#include "envlight/sh/project.h"
#include "envlight/sh/sphere_minimum.h"

namespace envlight::sh {

namespace {

constexpr int kMaxExtractedLights = 16;
// Deringing by the least irradiance change is tried up to the automatic search's default
// highest order (QualityRequest::maxOrder): its programme grows with the coefficients cubed (park
// at a given order 12 took 2.3 s and at 16 9.7 s with it, 0.5 s without), and above 8 the kept-band
// deringing and the window, whose accuracy the extra bands hardly need, serve.
constexpr int kMaxLeastChangeOrder = 8;
// Sources are grouped (groupSources) only where no level of as many lights meets by this
// order: the bake target's 25 coefficients (chooseQuality says why).
constexpr int kGroupedAboveOrder = 4;

ShRgb truncated(const ShRgb& full, int order) {
  ShRgb s(order);
  std::copy_n(full.coeffs.begin(), s.coeffs.size(), s.coeffs.begin());
  return s;
}

// One extraction level: k distinct sources cut out, the residual projected at the highest
// order searched (lower orders are its truncations).
struct Level {
  std::vector<ExtractedLight> extracted;
  ShRgb full;
};

// A level's lights without what only the extraction and the grouping read: a source's
// flux samples and region irradiance, megabytes for a lit region or a group, which every
// candidate would copy with its level.
std::vector<ExtractedLight> lightsOnly(const std::vector<ExtractedLight>& sources) {
  std::vector<ExtractedLight> lights;
  lights.reserve(sources.size());
  for (const ExtractedLight& s : sources)
    lights.push_back({s.light, s.solidAngle, s.texels, s.peakOverMean, {}, {}});
  return lights;
}

std::size_t cutTexels(const std::vector<ExtractedLight>& lights) {
  std::size_t n = 0;
  for (const ExtractedLight& l : lights) n += l.texels;
  return n;
}

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f%%", 100.0 * v);
  return buf;
}

}  // namespace

bool meetsTolerance(const IrradianceError& e, double tolerance) {
  return e.meanRelative <= tolerance && e.maxOfMean <= 5.0 * tolerance;
}

QualityChoice chooseQuality(const ImageRGB& map, const QualityRequest& r,
                            const QualityProgress& progress) {
  if (!(r.tolerance > 0.0 && r.tolerance < 1.0))
    throw Error(ErrorKind::Usage, "--tolerance", "the tolerance must be between 0 and 100 %");
  if (map.empty()) throw Error(ErrorKind::Usage, "--env", "empty environment map");
  const int supported = maxSupportedOrder(map.width, map.height);
  if (r.order > kMaxOrder || r.order > supported) {
    throw Error(ErrorKind::Usage, "--order",
                "order " + std::to_string(r.order) + " is above the highest this map supports, " +
                    std::to_string(supported));
  }
  if (r.lights > kMaxExtractedLights || r.maxLights < 0 || r.maxLights > kMaxExtractedLights)
    throw Error(ErrorKind::Usage, "--extract-lights", "at most 16 extracted lights");
  if (r.normals < 16 || r.normals > 100000)
    throw Error(ErrorKind::Usage, "--normals", "must be 16..100000");
  const auto note = [&](const std::string& s) {
    if (progress.note) progress.note(s);
  };
  const bool autoOrder = r.order < 0, autoLights = r.lights < 0;
  const int maxOrder =
      autoOrder ? std::clamp(r.maxOrder, 0, std::min(supported, kMaxOrder)) : r.order;
  const int maxLights = autoLights ? r.maxLights : r.lights;

  // Ground truth: the image integrated exactly, plus each given light's exact irradiance.
  note("integrating " + std::to_string(r.normals) + " reference irradiances (" +
       std::string(referenceKindName(r.reference)) + ")");
  const std::vector<glm::dvec3> normals = antipodalFibonacciSphere(r.normals);
  std::vector<glm::dvec3> reference =
      referenceIrradiance(r.reference, map, normals, progress.reference);
  for (std::size_t k = 0; k < normals.size(); ++k)
    for (const Light& l : r.given) reference[k] += exactIrradiance(l, r.probe, normals[k]);

  // The reference's luminance weighs the least-change deringing (dering.h) and, as its
  // mean, the extraction's merge budget.
  IrradianceWeights weights;
  weights.normals = normals;
  double meanReferenceLuminance = 0.0;
  for (const glm::dvec3& e : reference) {
    weights.irradiance.push_back(luminance(e));
    meanReferenceLuminance += weights.irradiance.back();
  }
  meanReferenceLuminance /= double(reference.size());

  // Extraction levels: level k has the k brightest distinct sources cut out as lights.
  // Each level's residual differs from the last projected one only in the rows its cuts
  // touched, so it is projected as the last one's coefficients minus those rows' old
  // projection plus their new one (projectLatLongRows): exact by linearity, a few rows
  // instead of the whole map. The image as last projected is `map` with the rows in
  // `projectedRows` (those cut so far, as they were then) over it: no second whole copy.
  std::vector<Level> levels;
  ImageRGB residual = copyOnHugePages(map);
  std::vector<ExtractedLight> extracted;
  double projectMs = 0.0;
  std::vector<std::vector<glm::vec3>> projectedRows(std::size_t(map.height));
  bool projectedAny = false;
  ShRgb projectedSh(maxOrder);
  const std::size_t width = std::size_t(map.width);
  const auto rowOf = [&](const ImageRGB& image, int j) { return &image.pixels[j * width]; };
  const auto lastProjected = [&](int j) {
    return projectedRows[j].empty() ? rowOf(map, j) : projectedRows[j].data();
  };
  const auto projectResidual = [&] {
    const Stopwatch projectTime;
    int first = residual.height, last = -1;
    for (int j = 0; j < residual.height; ++j) {
      if (!std::equal(rowOf(residual, j), rowOf(residual, j) + width, lastProjected(j)))
        first = std::min(first, j), last = j;
    }
    if (!projectedAny || (last - first + 1) * 2 > residual.height) {
      projectedSh = projectLatLong(residual, maxOrder);
      projectedAny = true;
    } else if (last >= first) {
      ImageRGB before(map.width, last - first + 1);
      for (int j = first; j <= last; ++j)
        std::copy(lastProjected(j), lastProjected(j) + width, &before.pixels[(j - first) * width]);
      const ShRgb old = projectLatLongBand(before, map.height, first, maxOrder);
      const ShRgb now = projectLatLongRows(residual, maxOrder, first, last + 1);
      for (std::size_t c = 0; c < projectedSh.coeffs.size(); ++c)
        projectedSh.coeffs[c] += now.coeffs[c] - old.coeffs[c];
    }
    for (int j = first; j <= last; ++j)
      projectedRows[j].assign(rowOf(residual, j), rowOf(residual, j) + width);
    projectMs += projectTime.milliseconds();
    return projectedSh;
  };
  // Sources are first sought compact (a peak at least ExtractionOptions::minPeakOverMean
  // times the mean); once none is left, the second search takes windows (windowSearch),
  // for a given count as for the automatic one, where the measured error decides whether
  // each is worth a light: windows and strips of them, a few times the mean, would
  // otherwise never be (a walkway lit through strips of windows took 36 coefficients and no
  // light; Quality.StripsOfWindowsMeetTheTarget). The sources the first search finds, and so
  // every choice it made, stay as they were.
  ExtractionOptions compact;
  compact.shapes = r.shapedLights;
  // A merge may cost what the tolerance allows at one normal (the max, 5x the mean's).
  compact.mergeBudget = 5.0 * r.tolerance * meanReferenceLuminance;
  const ExtractionOptions windows = windowSearch(compact);
  bool anyBrightRegion = false;
  for (int k = 0; k <= maxLights; ++k) {
    if (k > 0) {
      bool found = false;
      while (true) {
        const std::size_t cutBefore = cutTexels(extracted);
        found = extractNextSource(residual, extracted, anyBrightRegion ? windows : compact);
        if (found) break;
        // No further distinct source, but what was found on the way merged into the
        // lights (the glow of a source already cut): that is one more candidate of as many
        // lights, tried first, its lights whole. The level before stays a candidate: what
        // merged may be a distinct source beside the first (a parallel strip of windows),
        // which the merged light, keeping the first's shape, would misplace.
        if (autoLights && !levels.empty() && cutTexels(extracted) != cutBefore)
          levels.insert(levels.end() - 1, {lightsOnly(extracted), projectResidual()});
        if (anyBrightRegion) break;
        anyBrightRegion = true;
      }
      if (!found) break;
      const ExtractedLight& e = extracted.back();
      note("extracted light " + std::to_string(k) + ": " + std::to_string(e.texels) +
           " texels, peak " + std::to_string(int(e.peakOverMean)) + "x the mean");
    }
    if (!autoLights && k < maxLights) continue;  // a given count: only its level is baked
    if (k == 0 && r.cube) {
      const Stopwatch projectTime;
      levels.push_back({lightsOnly(extracted), projectCubemap(*r.cube, maxOrder)});
      projectMs += projectTime.milliseconds();
    } else {
      levels.push_back({lightsOnly(extracted), projectResidual()});
    }
  }
  if (levels.empty())  // a given count larger than the sources found: bake what was found
    levels.push_back({lightsOnly(extracted), projectResidual()});

  // The candidates, smallest order first; at each order every level is tried at once (in
  // parallel: each is windowed and measured on its own) and the fewest lights that meet
  // the tolerance win. Nothing above the first order that meets it is tried.
  //
  // With the automatic window a candidate is windowed only where its raw projection meets
  // the tolerance: a window or deringing moves the model away from the projection, which
  // the error of every bundled map's candidates only ever grows by, so a candidate whose
  // projection misses cannot meet it windowed (and the automatic window, a search over the
  // sphere, is most of a candidate's cost). Then the weakest Gaussian window, and where that
  // misses the tolerance, deringing (`windowed` below says how).
  const auto baseModel = [&](const Level& level, int l) {
    QualityChoice c;
    c.order = l;
    c.extractedLights = int(level.extracted.size());
    c.extracted = level.extracted;
    c.model.residual = truncated(level.full, l);
    c.model.probe = r.probe;
    c.model.lights = r.given;
    for (const ExtractedLight& e : level.extracted) c.model.lights.push_back(e.light);
    c.model.window.assign(std::size_t(l + 1), 1.0);
    return c;
  };
  const auto modelMean = [&](const QualityChoice& c) {
    // The floor is relative to the whole model's mean radiance: the residual's plus the
    // lights' (their L00 / sqrt(4 pi)), the level the shading sees the ringing against.
    glm::dvec3 mean = c.model.residual.coeffs[0] / std::sqrt(4.0 * std::numbers::pi);
    for (const Light& light : c.model.lights)
      mean += projectLight(light, r.probe, 0).coeffs[0] / std::sqrt(4.0 * std::numbers::pi);
    return mean;
  };
  const auto windowed = [&](QualityChoice c) {
    const glm::dvec3 mean = modelMean(c);
    const ModelWindow w = windowFor(r.window, c.model.residual, r.ringingFloor, &mean);
    c.model.window = w.factors;
    c.windowStrength = w.strength;
    c.minimumRadiance = w.minimum;
    c.error = irradianceError(c.model, normals, reference);
    c.met = meetsTolerance(c.error, r.tolerance);
    // (Strength 0: the projection was within the floor already, nothing to dering.)
    if (r.window != WindowKind::Auto || c.met || c.windowStrength == 0.0) return c;
    // Where the window misses the tolerance (it scales bands 1 and 2, which carry the
    // irradiance), deringing instead (dering.h): by the least change in irradiance, and
    // from order 3 keeping bands 0..2 exactly (then 0..4 too at order >= 6), else 0..1
    // (fewer kept bands are easier to reach the floor with). Of those that reach the floor
    // the one that meets the tolerance, the most accurate, wins: neither deringing is
    // always the more accurate by the mean relative error (studio: keeping bands 0..1,
    // 0.79 % against 0.98 %; lobby: the least change, 0.60 % against 0.97 %).
    const ShRgb raw = c.model.residual;
    const auto consider = [&](const std::optional<ShRgb>& deringed, const glm::dvec3& lowest,
                              int keptOrder) {
      if (!deringed) return false;
      QualityChoice d = c;
      d.model.residual = *deringed;
      d.model.window.assign(std::size_t(c.order + 1), 1.0);
      d.windowStrength = 0.0;
      // A residual the deringing left as it was (its exact minimum met the floor, though
      // the window's search said otherwise) is no deringing: the window is simply none.
      const bool unchanged = deringed->coeffs == raw.coeffs;
      d.deringedAbove = unchanged ? -1 : keptOrder;
      d.deringedByLeastChange = !unchanged && keptOrder < 0;
      d.minimumRadiance = std::min({lowest.r, lowest.g, lowest.b});
      d.error = irradianceError(d.model, normals, reference);
      d.met = meetsTolerance(d.error, r.tolerance);
      if (d.met > c.met || (d.met == c.met && d.error.meanRelative < c.error.meanRelative))
        c = std::move(d);
      return true;
    };
    const glm::dvec3 floor = r.ringingFloor * mean;
    glm::dvec3 lowest(0.0);
    std::optional<ShRgb> deringed;
    if (c.order <= kMaxLeastChangeOrder) {
      deringed = deringLeastIrradianceChange(raw, floor, &lowest, &weights);
      consider(deringed, lowest, -1);
    }
    if (c.order < 3) return c;
    const auto keeping = [&](int k) {
      deringed = deringKeepingLowBands(raw, k, floor, &lowest);
      return consider(deringed, lowest, k);
    };
    if (keeping(2)) {
      if (c.order >= 6) keeping(4);
    } else {
      keeping(1);
    }
    return c;
  };
  struct Candidate {
    QualityChoice choice;
    bool windowed = false;  // the model as it will be written (else the raw projection)
  };
  const auto evaluate = [&](const Level& level, int l) {
    Candidate c{baseModel(level, l)};
    c.choice.error = irradianceError(c.choice.model, normals, reference);
    c.choice.met = meetsTolerance(c.choice.error, r.tolerance);
    if (r.window == WindowKind::None) {
      c.choice.minimumRadiance = std::numeric_limits<double>::quiet_NaN();
      c.windowed = true;
    } else if (r.window != WindowKind::Auto || c.choice.met) {
      c.choice = windowed(std::move(c.choice));
      c.windowed = true;
    }
    return c;
  };
  QualityChoice chosen;
  bool found = false;
  int tried = 0;
  std::vector<Candidate> all;
  // Orders lo..highest of `candidates`, stopping at the first order where one meets.
  const auto search = [&](const std::vector<Level>& candidates, int lo, int highest) {
    for (int l = lo; l <= highest && !found; ++l) {
      std::vector<Candidate> atOrder(candidates.size());
      tbb::parallel_for(std::size_t(0), candidates.size(),
                        [&](std::size_t k) { atOrder[k] = evaluate(candidates[k], l); });
      for (Candidate& c : atOrder) {
        ++tried;
        note("order " + std::to_string(l) + ", " + std::to_string(c.choice.extractedLights) +
             " extracted lights: mean error " + percent(c.choice.error.meanRelative) + ", max " +
             percent(c.choice.error.maxOfMean) + " of the mean" +
             (c.windowed ? "" : " (raw projection: not windowed)"));
        if (!found && c.windowed && c.choice.met) {
          chosen = std::move(c.choice);
          found = true;
        } else if (!found) {
          all.push_back(std::move(c));
        }
      }
      if (!autoOrder) break;
    }
  };
  // More sources than lights (a row of windows, a ceiling of tubes), where no level above
  // meets by kGroupedAboveOrder: the rest are found too, up to 16 in all, and all of them
  // grouped into as many rects as there may be lights (groupSources), fewer too for the
  // automatic count. With a source left in it, the residual's low orders miss its
  // irradiance: a hall of six windows and a door met 1 % only at 49 coefficients, grouped
  // at 9. Where a level meets by then, the search for more sources is not paid (up to
  // 0.8 s of a 2048x1024 bake: forest, whose 8 sources grouped were never chosen). Above
  // that order the groupings are candidates beside the levels of as many lights, after them.
  const int lo = autoOrder ? 0 : r.order;
  const int low = autoOrder ? std::min(maxOrder, kGroupedAboveOrder) : lo;
  search(levels, lo, low);
  std::vector<Level> grouped;
  if (!found && r.shapedLights && maxLights > 0 && int(extracted.size()) == maxLights) {
    std::vector<ExtractedLight> sources = extracted;
    while (int(sources.size()) < kMaxExtractedLights) {
      if (extractNextSource(residual, sources, anyBrightRegion ? windows : compact)) continue;
      if (anyBrightRegion) break;
      anyBrightRegion = true;
    }
    if (sources.size() > extracted.size()) {
      note("grouping " + std::to_string(sources.size()) + " sources into at most " +
           std::to_string(maxLights) + " lights");
      const ShRgb everyCut = projectResidual();
      for (int m = autoLights ? 1 : maxLights; m <= maxLights; ++m)
        if (std::optional<std::vector<ExtractedLight>> g = groupSources(sources, m))
          grouped.push_back({lightsOnly(*g), everyCut});
      search(grouped, lo, low);
    }
  }
  if (!found && autoOrder && low < maxOrder) {
    levels.insert(levels.end(), grouped.begin(), grouped.end());
    std::stable_sort(levels.begin(), levels.end(), [](const Level& a, const Level& b) {
      return a.extracted.size() < b.extracted.size();
    });
    search(levels, low + 1, maxOrder);
  }
  if (!found) {
    // Nothing met it: the most accurate windowed candidate, or where none was windowed
    // (no projection met the tolerance), the most accurate projection, windowed.
    const auto better = [](const Candidate& a, const Candidate& b) {
      if (a.windowed != b.windowed) return a.windowed;
      return a.choice.error.meanRelative < b.choice.error.meanRelative;
    };
    Candidate& best = *std::min_element(all.begin(), all.end(), better);
    chosen = best.windowed ? std::move(best.choice) : windowed(std::move(best.choice));
  }
  if (std::isnan(chosen.minimumRadiance))
    chosen.minimumRadiance = minimumOverSphere(chosen.model.windowedResidual());
  chosen.candidatesTried = tried;
  chosen.projectMs = projectMs;
  return chosen;
}

std::string describe(const QualityChoice& c) {
  char window[64];
  if (c.deringedAbove >= 0)
    std::snprintf(window, sizeof window, "deringed above band %d", c.deringedAbove);
  else if (c.deringedByLeastChange)
    std::snprintf(window, sizeof window, "deringed by the least irradiance change");
  else
    std::snprintf(window, sizeof window, "window strength %.4g", c.windowStrength);
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "SH order %d (%d coefficients), %d extracted light%s, %s: "
                "irradiance error %.3f%% "
                "mean, %.3f%% max (%s)",
                c.order, coefficientCount(c.order), c.extractedLights,
                c.extractedLights == 1 ? "" : "s", window, 100.0 * c.error.meanRelative,
                100.0 * c.error.maxOfMean,
                c.met ? "meets the tolerance" : "nothing met it: the most accurate");
  return buf;
}

}  // namespace envlight::sh
