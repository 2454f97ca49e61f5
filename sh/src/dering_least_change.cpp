// deringLeastIrradianceChange (dering.h).
#include "envlight/sh/dering.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dering_rounds.h"
#include "envlight/core/error.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"

namespace envlight::sh {

namespace {

// Constraint directions: 64 per coefficient and at least 4000 (a Fibonacci sphere: at
// order 4, 4000 directions 3.2 degrees apart across lobes of about 36; at order 8, 5184,
// 2.8 degrees apart across lobes of 20). A quarter as many (6.4 degrees at order 4) left
// dips between them half the floor deep, the lift rounds' work.
constexpr int kDirectionsPerCoefficient = 64;
constexpr int kMinDirections = 4000;
// The weight of a coefficient's change beside its irradiance's ((A_l / A_0)^2 over the
// sphere): the radiance itself should not wander either, above all in the odd bands,
// which carry no irradiance. About 1/17 of band 4's irradiance weight (1 / 24^2).
constexpr double kRadianceWeight = 1e-4;
// The exterior penalty's schedule: the constraint weight starts at the coefficients'
// scale and grows by kPenaltyGrowth a round until the directions are within a tenth of
// the margin of the target; the violations of its solution shrink as 1 / weight.
constexpr double kPenaltyGrowth = 8.0;
constexpr int kMaxPenaltyRounds = 12;
constexpr int kMaxActiveSetSteps = 20;
// The directions' target sits this share of the floor above -floor, so that the dips
// between directions and the penalty's last violations stay above the floor.
constexpr double kDirectionMargin = 0.5;
constexpr int kMaxLiftRounds = 6;
// A lift overshoots the exact minimum's miss by this share of the floor: lifted by the miss
// alone, the minimum only crept up to the floor, round after round.
constexpr double kLiftOvershoot = 0.125;

// In place: the Cholesky factor of the symmetric positive definite n x n matrix `a` (row
// major, lower triangle used), then the solution of a x = b into b. False if not positive
// definite (it is by construction: a positive diagonal plus a Gram matrix).
bool choleskySolve(std::vector<double>& a, std::vector<double>& b, int n) {
  for (int j = 0; j < n; ++j) {
    double d = a[std::size_t(j) * n + j];
    for (int k = 0; k < j; ++k) d -= a[std::size_t(j) * n + k] * a[std::size_t(j) * n + k];
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    a[std::size_t(j) * n + j] = d;
    for (int i = j + 1; i < n; ++i) {
      double s = a[std::size_t(i) * n + j];
      for (int k = 0; k < j; ++k) s -= a[std::size_t(i) * n + k] * a[std::size_t(j) * n + k];
      a[std::size_t(i) * n + j] = s / d;
    }
  }
  for (int i = 0; i < n; ++i) {  // L y = b
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= a[std::size_t(i) * n + k] * b[k];
    b[i] = s / a[std::size_t(i) * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y
    double s = b[i];
    for (int k = i + 1; k < n; ++k) s -= a[std::size_t(k) * n + i] * b[k];
    b[i] = s / a[std::size_t(i) * n + i];
  }
  return true;
}

struct Problem {
  int n = 0;
  std::vector<double> basis;   // [direction * n + k]: Y_k at each constraint direction
  std::vector<double> metric;  // n x n, symmetric positive definite: the change's norm
  std::size_t directions() const { return basis.size() / std::size_t(n); }
  double value(const std::vector<double>& c, std::size_t i) const {
    double v = 0.0;
    for (int k = 0; k < n; ++k) v += basis[i * n + std::size_t(k)] * c[k];
    return v;
  }
};

// The change's norm, (c - c0)^T M (c - c0).
double changeNorm(const Problem& p, const std::vector<double>& c0, const std::vector<double>& c) {
  double f = 0.0;
  for (int a = 0; a < p.n; ++a) {
    double row = 0.0;
    for (int b = 0; b < p.n; ++b) row += p.metric[std::size_t(a) * p.n + b] * (c[b] - c0[b]);
    f += (c[a] - c0[a]) * row;
  }
  return f;
}

// mu times the squared shortfalls of the directions' values below the target.
double shortfall(const std::vector<double>& values, double target, double mu) {
  double f = 0.0;
  for (double v : values) {
    const double s = target - v;
    if (s > 0.0) f += s * s;
  }
  return mu * f;
}

// One channel: the coefficients nearest c0 in the norm M with every direction's value >=
// target, by an exterior quadratic penalty whose weight grows each round. Each round
// minimises the penalised objective (the change's norm plus the shortfalls; convex and
// piecewise quadratic) by Newton steps on the directions below the target, exact where
// that set does not change, with a backtracking line search: plain steps cycled between
// sets of directions. Along a step the values move linearly, so the search costs no basis
// evaluation.
bool solveChannel(const Problem& p, const std::vector<double>& c0, double target, double floor,
                  std::vector<double>& c) {
  const int n = p.n;
  const std::size_t count = p.directions();
  const auto valuesOf = [&](const std::vector<double>& x, std::vector<double>& out) {
    out.resize(count);
    for (std::size_t i = 0; i < count; ++i) out[i] = p.value(x, i);
  };
  std::vector<double> m0(static_cast<std::size_t>(n), 0.0);  // M c0
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) m0[a] += p.metric[std::size_t(a) * n + b] * c0[b];
  std::vector<double> h, g, trial(static_cast<std::size_t>(n)), v, vg, vt(count);
  valuesOf(c, v);
  // sum_i Y_k(w_i)^2 is about count / (4 pi) per coefficient: start the penalty there.
  double mu = 4.0 * std::numbers::pi / double(count);
  for (int round = 0; round < kMaxPenaltyRounds; ++round, mu *= kPenaltyGrowth) {
    double f = changeNorm(p, c0, c) + shortfall(v, target, mu);
    for (int step = 0; step < kMaxActiveSetSteps; ++step) {
      h = p.metric;
      g = m0;
      for (std::size_t i = 0; i < count; ++i) {
        if (!(v[i] < target)) continue;
        const double* y = &p.basis[i * n];
        for (int a = 0; a < n; ++a) {
          g[a] += mu * target * y[a];
          for (int b = 0; b <= a; ++b) h[std::size_t(a) * n + b] += mu * y[a] * y[b];
        }
      }
      if (!choleskySolve(h, g, n)) return false;
      valuesOf(g, vg);
      double t = 1.0, ft = 0.0;
      for (; t > 1e-6; t *= 0.5) {
        for (int k = 0; k < n; ++k) trial[k] = c[k] + t * (g[k] - c[k]);
        for (std::size_t i = 0; i < count; ++i) vt[i] = v[i] + t * (vg[i] - v[i]);
        ft = changeNorm(p, c0, trial) + shortfall(vt, target, mu);
        if (ft <= f) break;
      }
      if (!(t > 1e-6)) break;  // no descent left: the round's minimum
      c = trial;
      v = vt;
      const bool settled = f - ft <= 1e-12 * f;
      f = ft;
      if (settled) break;
    }
    double lowest = 0.0;
    for (double x : v) lowest = std::min(lowest, x - target);
    if (lowest >= -0.1 * kDirectionMargin * floor) return true;
  }
  return false;
}

// The norm of a change of coefficients: its irradiance's, relative to the reference
// irradiance at the given normals where there are some ((4 pi / N) sum_j (dE(n_j) /
// E_j)^2 times the mean E_j^2, over A_0^2), else over the sphere ((A_l / A_0)^2 per
// coefficient, by orthonormality), plus kRadianceWeight times the change itself.
std::vector<double> changeMetric(int order, const IrradianceWeights* weights) {
  const int n = coefficientCount(order);
  std::vector<double> metric(std::size_t(n) * std::size_t(n), 0.0);
  std::vector<double> band(static_cast<std::size_t>(n));
  const double a0 = clampedCosineBand(0);
  for (int l = 0; l <= order; ++l)
    for (int m = -l; m <= l; ++m) band[index(l, m)] = clampedCosineBand(l) / a0;
  double mean = 0.0;
  if (weights && !weights->normals.empty()) {
    for (double e : weights->irradiance) mean += e;
    mean /= double(weights->irradiance.size());
  }
  // A reference of no light (or none given) weighs every direction alike.
  if (mean > 0.0 && std::isfinite(mean)) {
    const double scale = 4.0 * std::numbers::pi / double(weights->normals.size());
    std::vector<double> y(static_cast<std::size_t>(n));
    for (std::size_t j = 0; j < weights->normals.size(); ++j) {
      // A direction of no reference light counts as one of a hundredth of the mean.
      const double e = std::max(weights->irradiance[j], 0.01 * mean);
      const double w = scale * (mean / e) * (mean / e);
      evalBasis(order, weights->normals[j], y);
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          metric[std::size_t(a) * n + b] += w * band[a] * y[a] * band[b] * y[b];
    }
  } else {
    for (int k = 0; k < n; ++k) metric[std::size_t(k) * n + k] = band[k] * band[k];
  }
  for (int k = 0; k < n; ++k) metric[std::size_t(k) * n + k] += kRadianceWeight;
  return metric;
}

}  // namespace

std::optional<ShRgb> deringLeastIrradianceChange(const ShRgb& radiance, const glm::dvec3& floor,
                                                 glm::dvec3* minimum,
                                                 const IrradianceWeights* weights) {
  if (radiance.order < 0 || radiance.order > kMaxOrder)
    throw Error(ErrorKind::Usage, "--window",
                "deringing needs an order within 0.." + std::to_string(kMaxOrder));
  if (weights && weights->irradiance.size() != weights->normals.size())
    throw Error(ErrorKind::Usage, "--window",
                "deringing weights need one reference irradiance per normal");
  // Set up on the first channel below its floor: a radiance already above it costs nothing.
  Problem p;
  const auto setUp = [&] {
    p.n = coefficientCount(radiance.order);
    p.metric = changeMetric(radiance.order, weights);
    const std::vector<glm::dvec3> dirs =
        fibonacciSphere(std::max(kMinDirections, kDirectionsPerCoefficient * p.n));
    p.basis.resize(dirs.size() * std::size_t(p.n));
    for (std::size_t i = 0; i < dirs.size(); ++i)
      evalBasis(radiance.order, dirs[i], std::span<double>(&p.basis[i * p.n], std::size_t(p.n)));
  };
  glm::dvec3 target = kDirectionMargin * floor - floor;
  const auto solve = [&](int ch, int round, double exactMinimum, std::vector<double>& c) {
    if (p.basis.empty()) setUp();
    // Lift the directions' target by what the exact minimum missed (not the first time),
    // and a little more: it starts half a floor inside, so it needs less than the grid's
    // whole margin of deringKeepingLowBands.
    if (round > 0) target[ch] += -floor[ch] - exactMinimum + kLiftOvershoot * floor[ch];
    std::vector<double> c0(static_cast<std::size_t>(p.n));
    for (int k = 0; k < p.n; ++k) c0[k] = radiance.coeffs[k][ch];
    return solveChannel(p, c0, target[ch], floor[ch], c);
  };
  return detail::liftToFloor(radiance, floor, minimum, kMaxLiftRounds, solve);
}

}  // namespace envlight::sh
