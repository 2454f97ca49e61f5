#include "envlight/sh/window.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/sh/basis.h"
#include "sphere_minimum_search.h"

namespace envlight::sh {

namespace {

constexpr double kPi = std::numbers::pi;
const std::string kOption = "--window";

// Non-negative, for autoWindow: minimum >= -max(kNegativeTolerance * brightest channel
// mean, kRoundingGuard * eps * S), S = sum_l sqrt((2l + 1) / 4 pi) |c_l| >= sum_k |c_k Y_k|
// (|Y_l| <= sqrt((2l + 1) / 4 pi) by the addition theorem) bounding what rounding of a
// point evaluation can reach. For a non-negative map |c_l| <= sqrt((2l + 1) / 4 pi) 4 pi
// mean, so S <= (L + 1)^2 mean and rounding stays below ~1e-12 of the mean even at order
// 32; 1e-10 keeps clear of that noise (where heat flow leaves a dark region at 1e-11 of the
// peak, rounding alone makes many spurious minima) and ten times inside the 1e-9 promised
// to callers. The S term covers coefficients that come from no non-negative map.
constexpr double kNegativeTolerance = 1e-10;
constexpr double kRoundingGuard = 256.0;

// autoWindow: Hann / Lanczos strengths scanned before the bisection (their minimum is not
// monotone in the strength, window.h), and the bisection's final bracket relative to the
// strength: 1e-3 changes a model's irradiance by ~1e-3 of what the window takes from it,
// far below what the bake reports (and each halving is a search over the sphere).
constexpr int kScanSteps = 64;
constexpr double kBisectionTolerance = 1e-3;
// Gaussian: the scan doubles lambda from 1 / ((L + 1)(L + 2)) (band L attenuated by 1/e)
// up to this, where exp(-2 lambda) underflows and only band 0 is left.
constexpr double kMaxGaussianLambda = 400.0;
// Re-bisections allowed when the final full search finds what a bisection step missed,
// and how far below the level (as a multiple of it) that search may land before it counts
// as missed: twice the level is still five times inside the 1e-9 of the mean promised.
constexpr int kMaxVerifications = 8;
constexpr double kVerificationSlack = 2.0;

void checkOrder(int order) {
  if (order < 0 || order > kMaxOrder) {
    throw Error(
        ErrorKind::Usage, kOption,
        "window order " + std::to_string(order) + " is outside 0.." + std::to_string(kMaxOrder));
  }
}

double brightestMean(const ShRgb& sh) {
  if (sh.coeffs.empty()) return 0.0;
  const glm::dvec3 mean = sh.coeffs[0] / std::sqrt(4.0 * kPi);  // L00 Y00
  return std::max({mean.r, mean.g, mean.b, 0.0});
}

}  // namespace

WindowKind parseWindowKind(std::string_view name) {
  if (name == "none") return WindowKind::None;
  if (name == "hann") return WindowKind::Hann;
  if (name == "lanczos") return WindowKind::Lanczos;
  if (name == "gauss") return WindowKind::Gaussian;
  if (name == "auto") return WindowKind::Auto;
  throw Error(
      ErrorKind::Usage, kOption,
      "unknown window '" + std::string(name) + "' (expected none, hann, lanczos, gauss or auto)");
}

std::string_view windowKindName(WindowKind kind) {
  switch (kind) {
    case WindowKind::None:
      return "none";
    case WindowKind::Hann:
      return "hann";
    case WindowKind::Lanczos:
      return "lanczos";
    case WindowKind::Gaussian:
      return "gauss";
    case WindowKind::Auto:
      return "auto";
  }
  return "none";
}

std::vector<double> windowFactors(WindowKind kind, int order, double strength) {
  checkOrder(order);
  if (!std::isfinite(strength) || strength < 0.0) {
    throw Error(ErrorKind::Usage, kOption,
                "window strength must be finite and >= 0, got " + std::to_string(strength));
  }
  if (kind == WindowKind::Auto) kind = kAutoWindowFamily;
  std::vector<double> w(std::size_t(order + 1), 1.0);
  for (int l = 1; l <= order; ++l) {
    // x = l / W with the window width W = (L + 1) / strength (Sloan 2008).
    const double x = strength * l / (order + 1);
    switch (kind) {
      case WindowKind::None:
      case WindowKind::Auto:
        break;
      case WindowKind::Hann:
        w[l] = x < 1.0 ? 0.5 * (1.0 + std::cos(kPi * x)) : 0.0;
        break;
      case WindowKind::Lanczos:
        w[l] = x == 0.0 ? 1.0 : x < 1.0 ? std::sin(kPi * x) / (kPi * x) : 0.0;
        break;
      case WindowKind::Gaussian:
        w[l] = std::exp(-strength * l * (l + 1.0));
        break;
    }
  }
  return w;
}

ShRgb applyWindow(const ShRgb& sh, const std::vector<double>& factors) {
  if (factors.size() != std::size_t(sh.order + 1)) {
    throw Error(ErrorKind::Usage, kOption,
                std::to_string(factors.size()) + " window factors for an order-" +
                    std::to_string(sh.order) + " function (needs " + std::to_string(sh.order + 1) +
                    ")");
  }
  ShRgb out = sh;
  for (int l = 0; l <= sh.order; ++l)
    for (int m = -l; m <= l; ++m) out.coeffs[index(l, m)] *= factors[l];
  return out;
}

namespace {

// autoWindow with the level below which a value counts as negative raised to
// -floorLevel (0: the rounding guard of kNegativeTolerance only).
AutoWindowResult autoWindowAtLevel(const ShRgb& radiance, WindowKind family, double floorLevel) {
  checkOrder(radiance.order);
  if (family == WindowKind::Auto) family = kAutoWindowFamily;
  if (family == WindowKind::None) {
    throw Error(ErrorKind::Usage, kOption,
                "the automatic window needs a family (hann, lanczos or gauss)");
  }
  const int L = radiance.order;
  double roundingScale = 0.0;  // S of the comment on kNegativeTolerance, largest channel
  for (int c = 0; c < 3; ++c) {
    double sum = 0.0;
    for (int l = 0; l <= L; ++l) {
      double band = 0.0;
      for (int m = -l; m <= l; ++m)
        band += radiance.coeffs[index(l, m)][c] * radiance.coeffs[index(l, m)][c];
      sum += std::sqrt((2.0 * l + 1.0) / (4.0 * kPi) * band);
    }
    roundingScale = std::max(roundingScale, sum);
  }
  const double level =
      -std::max({floorLevel, kNegativeTolerance * brightestMean(radiance),
                 kRoundingGuard * std::numeric_limits<double>::epsilon() * roundingScale});
  const detail::MinimumSearch search(radiance);

  AutoWindowResult result;
  result.family = family;
  result.factors.assign(std::size_t(L + 1), 1.0);
  // Minima move continuously with the strength, so every search starts from where the
  // earlier ones ended as well as from the grid: a narrow trough that falls between samples
  // at one strength was usually a wide basin at a weaker one.
  std::vector<detail::Seed> seeds;
  const auto minimumAt = [&](const std::vector<double>& w, detail::Goal goal) {
    const auto m = search.search(w, applyWindow(radiance, w), goal, level, &seeds);
    return std::min({m[0].value, m[1].value, m[2].value});
  };
  result.minimumBefore = minimumAt(result.factors, detail::Goal::Overall);
  if (result.minimumBefore >= level) {
    result.minimumAfter = result.minimumBefore;
    return result;
  }

  // Non-negative at `strength`: no value below `level` anywhere (Sloan 2017's test, with the
  // minimum searched numerically instead of in closed form, so any order works).
  const auto nonNegative = [&](double strength) {
    return minimumAt(windowFactors(family, L, strength), detail::Goal::BelowLevel) >= level;
  };

  // Bracket the first non-negative strength. The Gaussian's minimum never falls as lambda
  // grows (heat flow, window.h), so doubling from its natural scale 1 / L^2 brackets the
  // one sign change. Hann and Lanczos have several: scan in equal steps from the weak end
  // up to L + 1, where only band 0 is left, and bisect the first step that turns
  // non-negative, so the result is the weakest to the scan's resolution.
  const double lambda0 = 1.0 / ((L + 1.0) * (L + 2.0)), step = (L + 1.0) / kScanSteps;
  const auto next = [&](double s) {  // the scan's next strength above s; < 0 past its end
    if (family == WindowKind::Gaussian) {
      const double lambda = s <= 0 ? lambda0 : 2 * s;
      return lambda <= 2 * kMaxGaussianLambda ? lambda : -1.0;
    }
    const double k = std::floor(s / step + 1e-9) + 1;
    return k <= kScanSteps ? k * step : -1.0;
  };
  double lo = 0.0;
  for (int attempt = 0; attempt < kMaxVerifications; ++attempt) {
    double hi = -1.0;
    for (double s = next(lo); s > 0; s = next(s)) {
      if (nonNegative(s)) {
        hi = s;
        break;
      }
      lo = s;
    }
    if (hi < 0) {
      // A channel with a negative mean: no window helps; report the strongest one tried.
      result.strength = lo;
      result.factors = windowFactors(family, L, lo);
      result.minimumAfter = minimumAt(result.factors, detail::Goal::Overall);
      return result;
    }
    const double width = kBisectionTolerance * hi;
    while (hi - lo > width) {
      const double mid = 0.5 * (lo + hi);
      (nonNegative(mid) ? hi : lo) = mid;
    }
    result.strength = hi;
    result.factors = windowFactors(family, L, hi);
    // Verify with a full search from every end point the bisection produced; should one of
    // them reach below the level, the bisection missed a basin: go on above this strength.
    // The slack keeps a minimum that sits at the level itself (where the bisection ends)
    // from counting as missed when the fuller search lands a rounding step lower.
    result.minimumAfter = minimumAt(result.factors, detail::Goal::Overall);
    if (result.minimumAfter >= kVerificationSlack * level) break;
    lo = hi;
  }
  return result;
}

}  // namespace

AutoWindowResult autoWindow(const ShRgb& radiance, WindowKind family, double floorOfMean,
                            const glm::dvec3* meanOf) {
  if (!(floorOfMean >= 0.0 && floorOfMean < 1.0)) {
    throw Error(
        ErrorKind::Usage, kOption,
        "the ringing floor must be in [0, 1) of the mean, got " + std::to_string(floorOfMean));
  }
  if (floorOfMean == 0.0) return autoWindowAtLevel(radiance, family, 0.0);
  // Each channel over its own mean, so that one level, -floorOfMean, is each channel's
  // floor; a channel whose mean is not positive is left as it is (no window lifts it).
  ShRgb relative = radiance;
  const glm::dvec3 mean = meanOf                    ? *meanOf
                          : radiance.coeffs.empty() ? glm::dvec3(0.0)
                                                    : radiance.coeffs[0] / std::sqrt(4.0 * kPi);
  for (glm::dvec3& c : relative.coeffs)
    for (int ch = 0; ch < 3; ++ch)
      if (mean[ch] > 0.0) c[ch] /= mean[ch];
  AutoWindowResult result = autoWindowAtLevel(relative, family, floorOfMean);
  result.minimumBefore = minimumOverSphere(radiance);
  result.minimumAfter = result.strength == 0.0
                            ? result.minimumBefore
                            : minimumOverSphere(applyWindow(radiance, result.factors));
  return result;
}

double namedWindowStrength(WindowKind kind) {
  switch (kind) {
    case WindowKind::Hann:
    case WindowKind::Lanczos:
      return 1.0;
    case WindowKind::Gaussian:
      return kNamedGaussianStrength;
    case WindowKind::None:
    case WindowKind::Auto:
      break;
  }
  return 0.0;
}

ModelWindow windowFor(WindowKind kind, const ShRgb& residual, double ringingFloor,
                      const glm::dvec3* modelMean) {
  ModelWindow w;
  if (kind == WindowKind::Auto) {
    const AutoWindowResult a = autoWindow(residual, kAutoWindowFamily, ringingFloor, modelMean);
    w.factors = a.factors;
    w.strength = a.strength;
    w.minimum = a.minimumAfter;
    return w;
  }
  w.strength = namedWindowStrength(kind);
  w.factors = windowFactors(kind, residual.order, w.strength);
  return w;
}

}  // namespace envlight::sh
