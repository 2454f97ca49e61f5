#include "envlight/sh/sphere_minimum.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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

namespace detail {

namespace {

constexpr double kPi = std::numbers::pi;

// Grid rows per band: spacing pi / (4 (L + 1)) puts every point of the sphere within
// pi / (sqrt(2) 4 (L + 1)) of a sample, a small fraction of the ~pi / L between the extrema
// of a band-L function, so each basin holds several samples.
constexpr int kRowsPerBand = 4;
constexpr int kMinRows = 8;
// Safety factor on the nearest-sample distance: the bound below uses the flat half-diagonal
// of a grid cell, the geodesic one is longer by O(cell^2).
constexpr double kDistanceSafety = 1.05;

// The grid's quadratic model of a sample's neighbourhood bounds how far the function can
// drop within the covering radius, and whether a minimum can be that close at all
// (pessimisticMinimum). Both use second-order central differences on cells of ~1/(4L) of
// the basin scale, good to tens of percent where the function bends fastest; the factors
// leave room for that.
constexpr double kModelSafety = 2.0;
constexpr double kReachSafety = 3.0;
// A start closer than this many covering radii to a converged minimum descends into it.
constexpr double kBesideMinimum = 1.0;
// End points carried from one strength to the next in autoWindow.
constexpr int kMaxSeeds = 32;

// Newton on the sphere: finite-difference step in radians (times 1 / (L + 1): the
// derivatives of a band-L function grow like L^k, so truncation error ~ (L h)^2 stays
// fixed), iteration cap, and the longest step as a fraction of the basin scale pi / (L + 1).
constexpr double kFiniteDifferenceStep = 1e-3;
constexpr int kMaxNewtonIterations = 60;
constexpr int kMaxLineSearchHalvings = 30;
constexpr double kConvergedStep = 1e-9;
constexpr double kMaxStepOfBasin = 0.5;

// Evaluates one channel of an ShRgb at single directions: the refinement's inner loop,
// ~12 evaluations per Newton step. The recurrence of basis.cpp (evalBasis), with its
// square-root factors tabulated once and the sum taken on the fly instead of writing out
// the basis: ~4x faster at order 32, identical terms.
class PointEvaluator {
 public:
  explicit PointEvaluator(const ShRgb& sh)
      : order_(sh.order),
        diag_(std::size_t(sh.order + 1)),
        first_(std::size_t(sh.order + 1)),
        a_(std::size_t(coefficientCount(sh.order))),
        b_(std::size_t(coefficientCount(sh.order))) {
    for (int c = 0; c < 3; ++c) {
      coeffs_[c].resize(std::size_t(coefficientCount(order_)));
      for (int k = 0; k < coefficientCount(order_); ++k) coeffs_[c][k] = sh.coeffs[k][c];
    }
    for (int m = 0; m <= order_; ++m) {
      diag_[m] = m == 0 ? 1.0 / std::sqrt(4.0 * kPi) : std::sqrt((2.0 * m + 1.0) / (2.0 * m));
      first_[m] = std::sqrt(2.0 * m + 3.0);
      for (int l = m + 2; l <= order_; ++l) {
        const double ll = l, mm = m;
        a_[index(l, m)] = std::sqrt((4.0 * ll * ll - 1.0) / (ll * ll - mm * mm));
        b_[index(l, m)] =
            std::sqrt(((ll - 1) * (ll - 1) - mm * mm) / (4.0 * (ll - 1) * (ll - 1) - 1.0));
      }
    }
  }

  double operator()(const glm::dvec3& d, int channel) const {
    const double x = -d.z, y = d.x, z = d.y;  // the basis frame of basis.h
    const std::vector<double>& c = coeffs_[channel];
    double sum = 0.0, qmm = 1.0, re = 1.0, im = 0.0;
    for (int m = 0; m <= order_; ++m) {
      qmm *= diag_[m];
      if (m > 0) {
        const double nre = re * x - im * y;
        im = re * y + im * x;
        re = nre;
      }
      // Y_l^m = sqrt(2) Q_l^m Re (x + i y)^m, Y_l^-m = sqrt(2) Q_l^m Im (x + i y)^m.
      const auto weight = [&](int l) {
        return m == 0 ? c[index(l, 0)]
                      : std::numbers::sqrt2 * (c[index(l, m)] * re + c[index(l, -m)] * im);
      };
      double prev = 0.0, cur = qmm;
      sum += cur * weight(m);
      for (int l = m + 1; l <= order_; ++l) {
        const double next =
            l == m + 1 ? first_[m] * z * qmm : a_[index(l, m)] * (z * cur - b_[index(l, m)] * prev);
        prev = cur;
        cur = next;
        sum += cur * weight(l);
      }
    }
    return sum;
  }

 private:
  int order_;
  std::array<std::vector<double>, 3> coeffs_;
  std::vector<double> diag_, first_, a_, b_;  // recurrence factors, see basis.cpp
};

struct Refined {
  double value;
  glm::dvec3 where;
};

// Damped Newton from `d` on the channel's value, in the gnomonic chart
// p(u, v) = normalise(d + u t1 + v t2) re-centred at every iterate (a smooth chart, so
// Newton converges quadratically to the same critical points). Gradient and Hessian are
// central differences; a step that does not decrease the exact value is halved, so the
// result is an exact evaluation at a point no higher than the start. Gives up once the
// local model is convex and its minimum, widened by kModelSafety like the start's
// selection, stays above `target` (the basin cannot beat what the caller has), and stops
// early once the value is below `stopBelow` (the caller only wants to know that it is).
// `converged` tells whether it ended at a local minimum.
Refined refine(const PointEvaluator& f, int channel, glm::dvec3 d, int order, double target,
               double stopBelow, bool* converged = nullptr) {
  const double h = kFiniteDifferenceStep / (order + 1);
  const double maxStep = kMaxStepOfBasin * kPi / (order + 1);
  double f0 = f(d, channel);
  bool done = false;
  for (int it = 0; it < kMaxNewtonIterations && f0 >= stopBelow; ++it) {
    const glm::dvec3 helper = std::abs(d.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 t1 = glm::normalize(glm::cross(d, helper));
    const glm::dvec3 t2 = glm::cross(d, t1);
    const auto at = [&](double u, double v) { return glm::normalize(d + u * t1 + v * t2); };
    const auto fa = [&](double u, double v) { return f(at(u, v), channel); };
    const double fpu = fa(h, 0), fmu = fa(-h, 0), fpv = fa(0, h), fmv = fa(0, -h);
    const double fpp = fa(h, h), fpm = fa(h, -h), fmp = fa(-h, h), fmm = fa(-h, -h);
    const double gu = (fpu - fmu) / (2 * h), gv = (fpv - fmv) / (2 * h);
    const double huu = (fpu - 2 * f0 + fmu) / (h * h), hvv = (fpv - 2 * f0 + fmv) / (h * h);
    const double huv = (fpp - fpm - fmp + fmm) / (4 * h * h);
    const double det = huu * hvv - huv * huv;
    double su = 0, sv = 0;
    if (huu > 0 && det > 0) {
      su = -(hvv * gu - huv * gv) / det;
      sv = -(huu * gv - huv * gu) / det;
      const double predicted = f0 + 0.5 * (gu * su + gv * sv);
      if (predicted - kModelSafety * (f0 - predicted) > target) break;
    } else {
      // Not convex here (a saddle or a maximum side of the basin): go downhill, or along
      // the direction of negative curvature when the gradient vanishes.
      const double g = std::hypot(gu, gv);
      if (g > 0) {
        su = -gu / g * maxStep;
        sv = -gv / g * maxStep;
      } else {
        const double lambda =
            0.5 * (huu + hvv) - std::sqrt(0.25 * (huu - hvv) * (huu - hvv) + huv * huv);
        double eu = huv, ev = lambda - huu;
        if (std::hypot(eu, ev) == 0) {
          eu = lambda - hvv;
          ev = huv;
        }
        const double e = std::hypot(eu, ev);
        if (e == 0) break;
        su = eu / e * maxStep;
        sv = ev / e * maxStep;
      }
    }
    const double len = std::hypot(su, sv);
    if (len > maxStep) {
      su *= maxStep / len;
      sv *= maxStep / len;
    }
    double t = 1.0;
    bool moved = false;
    for (int k = 0; k < kMaxLineSearchHalvings; ++k, t *= 0.5) {
      const glm::dvec3 nd = at(t * su, t * sv);
      const double fn = f(nd, channel);
      if (fn < f0) {
        d = nd;
        f0 = fn;
        moved = true;
        break;
      }
    }
    // Converged: no decrease left at the resolution of the value, or a step so short that
    // the value it could still gain (~ curvature * step^2) is below rounding.
    if (!moved || t * std::min(len, maxStep) < kConvergedStep / (order + 1)) {
      done = true;
      break;
    }
  }
  if (converged) *converged = done;
  return {f0, d};
}

}  // namespace

// A product grid in (theta, phi) over the basis frame of basis.h and, for every sample,
// each band's contribution sum_m c_lm Y_lm to the three channels. A windowed function's
// grid values are then sum_l w_l band_l: one pass of O(samples L) per window instead of
// re-evaluating the basis, which the strength search does a few dozen times.
class SphereSampler {
 public:
  explicit SphereSampler(const ShRgb& sh)
      : order_(sh.order),
        bandCount_(sh.order + 1),
        rows_(std::max(kMinRows, kRowsPerBand * (sh.order + 1))),
        cols_(2 * rows_),
        bands_(std::size_t(rows_) * cols_ * bandCount_, glm::dvec3(0.0)) {
    const int L = order_;
    std::vector<double> cosm(std::size_t(L + 1) * cols_), sinm(std::size_t(L + 1) * cols_);
    for (int m = 0; m <= L; ++m) {
      for (int i = 0; i < cols_; ++i) {
        cosm[std::size_t(m) * cols_ + i] = std::cos(m * phi(i));
        sinm[std::size_t(m) * cols_ + i] = std::sin(m * phi(i));
      }
    }
    tbb::parallel_for(tbb::blocked_range<int>(0, rows_), [&](const tbb::blocked_range<int>& r) {
      std::vector<double> lambda(coefficientCount(L));
      std::vector<glm::dvec3> a(coefficientCount(L)), b(coefficientCount(L));
      for (int j = r.begin(); j < r.end(); ++j) {
        const double t = theta(j);
        evalLegendre(L, std::cos(t), std::sin(t), lambda);
        // Y_l^m = sqrt(2) Lambda_l^m cos(m phi), Y_l^-m = sqrt(2) Lambda_l^m sin(m phi).
        for (int l = 0; l <= L; ++l) {
          a[index(l, 0)] = lambda[index(l, 0)] * sh.coeffs[index(l, 0)];
          for (int m = 1; m <= l; ++m) {
            const double s = std::numbers::sqrt2 * lambda[index(l, m)];
            a[index(l, m)] = s * sh.coeffs[index(l, m)];
            b[index(l, m)] = s * sh.coeffs[index(l, -m)];
          }
        }
        for (int i = 0; i < cols_; ++i) {
          glm::dvec3* out = &bands_[(std::size_t(j) * cols_ + i) * bandCount_];
          for (int l = 0; l <= L; ++l) {
            glm::dvec3 sum = a[index(l, 0)];
            for (int m = 1; m <= l; ++m) {
              sum += a[index(l, m)] * cosm[std::size_t(m) * cols_ + i] +
                     b[index(l, m)] * sinm[std::size_t(m) * cols_ + i];
            }
            out[l] = sum;
          }
        }
      }
    });
  }

  int order() const { return order_; }
  int size() const { return rows_ * cols_; }

  // Largest distance from any direction to its nearest sample: half the diagonal of an
  // equatorial cell (cells shrink towards the poles; a pole is pi / (2 rows) from row 0).
  double coveringRadius() const { return kDistanceSafety * kPi / (std::numbers::sqrt2 * rows_); }

  // Arc length between rows, and between columns along the latitude of sample p.
  double rowSpacing() const { return kPi / rows_; }
  double columnArc(int p) const { return 2.0 * kPi / cols_ * std::sin(theta(p / cols_)); }

  glm::dvec3 direction(int p) const {
    const double t = theta(p / cols_), f = phi(p % cols_);
    // Basis frame (x, y, z) = (-z, x, y) of the world (basis.h).
    return {std::sin(t) * std::sin(f), std::cos(t), -std::sin(t) * std::cos(f)};
  }

  // The windowed function at every sample.
  void evaluate(const std::vector<double>& w, std::vector<glm::dvec3>& values) const {
    values.resize(std::size_t(size()));
    for (int p = 0; p < size(); ++p) {
      const glm::dvec3* b = &bands_[std::size_t(p) * bandCount_];
      glm::dvec3 sum(0.0);
      for (int l = 0; l < bandCount_; ++l) sum += w[l] * b[l];
      values[p] = sum;
    }
  }

  // The eight neighbours of sample p; rows beyond a pole continue on the far side
  // (theta -> -theta is phi -> phi + pi), so the grid has no border.
  std::array<int, 8> neighbours(int p) const {
    const int j = p / cols_, i = p % cols_;
    std::array<int, 8> n{};
    int k = 0;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if (dj == 0 && di == 0) continue;
        int jj = j + dj, ii = i + di;
        if (jj < 0 || jj >= rows_) {
          jj = jj < 0 ? -jj - 1 : 2 * rows_ - jj - 1;
          ii += cols_ / 2;
        }
        ii = ((ii % cols_) + cols_) % cols_;
        n[k++] = jj * cols_ + ii;
      }
    }
    return n;
  }

 private:
  double theta(int j) const { return (j + 0.5) * kPi / rows_; }
  double phi(int i) const { return 2.0 * kPi * i / cols_; }

  int order_, bandCount_, rows_, cols_;
  std::vector<glm::dvec3> bands_;  // [sample * (L + 1) + l]
};

namespace {

// A lower estimate of the smallest local minimum that can lie within the covering radius
// r of sample p, from the grid's central-difference gradient g and Hessian H (arc length
// along theta and the latitude circle), or +infinity when none can. A minimum x* within r
// is a critical point, so g(p) ~ H (p - x*) and |g| <= |H| r: a sample on a slope steeper
// than kReachSafety |H| r is not the nearest sample of any minimum (its downhill neighbour
// is, and gets its own estimate). Otherwise the function can drop by at most about
// |g| r + |H| r^2 / 2 before the minimum, widened by kModelSafety for the model's error.
double pessimisticMinimum(const SphereSampler& sampler, const std::vector<glm::dvec3>& values,
                          int p, int c, double r) {
  const auto n = sampler.neighbours(p);  // (j-1, i-1..i+1), (j, i-1), (j, i+1), (j+1, ...)
  const double f = values[p][c];
  // Only a sample lower than both neighbours along one of the grid's four lines (N-S, W-E
  // and the diagonals) can be the nearest sample of a minimum: along the line through it
  // and the minimum it is downhill of the far side. That keeps the floor of a trough too
  // narrow for a 2D grid minimum, and drops the slopes.
  const auto lower = [&](int q) { return f < values[q][c] || (f == values[q][c] && p < q); };
  if (!((lower(n[1]) && lower(n[6])) || (lower(n[3]) && lower(n[4])) ||
        (lower(n[0]) && lower(n[7])) || (lower(n[2]) && lower(n[5]))))
    return std::numeric_limits<double>::infinity();
  const double du = sampler.rowSpacing(), dv = sampler.columnArc(p);
  const double fN = values[n[1]][c], fS = values[n[6]][c], fW = values[n[3]][c],
               fE = values[n[4]][c];
  const double g = std::hypot((fS - fN) / (2 * du), (fE - fW) / (2 * dv));
  const double huu = (fS - 2 * f + fN) / (du * du), hvv = (fE - 2 * f + fW) / (dv * dv);
  const double huv =
      (values[n[7]][c] - values[n[5]][c] - values[n[2]][c] + values[n[0]][c]) / (4 * du * dv);
  // Spectral norm of the symmetric 2x2 Hessian: the larger |eigenvalue|.
  const double curvature =
      std::abs(0.5 * (huu + hvv)) + std::sqrt(0.25 * (huu - hvv) * (huu - hvv) + huv * huv);
  if (g > kReachSafety * curvature * r) return std::numeric_limits<double>::infinity();
  return f - kModelSafety * (g * r + 0.5 * curvature * r * r);
}

// Minima of `windowed` (whose grid values the sampler gives for `w`) over the sphere.
// Newton runs start from the seeds (earlier searches' end points: minima move continuously
// with the window strength) and then from every sample whose pessimistic local minimum is
// below what is being looked for: the current best (Overall, PerChannel) or `level`
// (BelowLevel). Every direction is within the covering radius of some sample, so a basin
// reaching below that can only be missed if the local quadratic model is off by more than
// kModelSafety. End points are appended to `seeds` when given.
std::array<ChannelMinimum, 3> searchMinima(const SphereSampler& sampler,
                                           const std::vector<double>& w, const ShRgb& windowed,
                                           Goal goal, double level = 0.0,
                                           std::vector<Seed>* seeds = nullptr) {
  std::vector<glm::dvec3> values;
  sampler.evaluate(w, values);
  const int n = sampler.size(), L = sampler.order();
  const double r = sampler.coveringRadius();

  std::array<ChannelMinimum, 3> result{};
  std::array<int, 3> lowest{};
  for (int c = 0; c < 3; ++c) {
    for (int p = 0; p < n; ++p) {
      if (values[p][c] < result[c].value) {
        result[c] = {values[p][c], sampler.direction(p)};
        lowest[c] = p;
      }
    }
  }
  const auto below = [&] {
    return std::min({result[0].value, result[1].value, result[2].value}) < level;
  };
  if (goal == Goal::BelowLevel && below()) return result;
  // What a start must be able to reach below to be worth a Newton run.
  const auto target = [&](int c) {
    return goal == Goal::BelowLevel ? level
           : goal == Goal::PerChannel
               ? result[c].value
               : std::min({result[0].value, result[1].value, result[2].value});
  };

  PointEvaluator f(windowed);
  const double stop = goal == Goal::BelowLevel ? level : -std::numeric_limits<double>::infinity();
  std::vector<Seed> ends;
  std::vector<Seed> minima;  // converged end points: starts right beside one are skipped
  const auto run = [&](const glm::dvec3& start, int c) {
    bool converged = false;
    const Refined m = refine(f, c, start, L, target(c), stop, &converged);
    if (m.value < result[c].value) result[c] = {m.value, m.where};
    ends.push_back({m.where, c, m.value});
    if (converged) minima.push_back({m.where, c, m.value});
  };
  const auto besideMinimum = [&](const glm::dvec3& d, int c) {
    for (const Seed& m : minima)
      if (m.channel == c && glm::distance(m.where, d) < kBesideMinimum * r) return true;
    return false;
  };

  if (seeds) {
    for (const Seed& s : *seeds) {
      run(s.where, s.channel);
      if (goal == Goal::BelowLevel && below()) break;
    }
  }
  if (!(goal == Goal::BelowLevel && below())) {
    struct Candidate {
      double estimate;
      int sample, channel;
    };
    std::vector<Candidate> candidates;
    for (int c = 0; c < 3; ++c)
      candidates.push_back({-std::numeric_limits<double>::infinity(), lowest[c], c});
    for (int p = 0; p < n; ++p) {
      for (int c = 0; c < 3; ++c) {
        if (p == lowest[c]) continue;
        const double e = pessimisticMinimum(sampler, values, p, c, r);
        if (e < target(c)) candidates.push_back({e, p, c});
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.estimate < y.estimate; });
    for (const Candidate& cand : candidates) {
      // The target only falls as minima are found, so later candidates may drop out.
      if (!(cand.estimate < target(cand.channel)) && cand.sample != lowest[cand.channel]) continue;
      const glm::dvec3 start = sampler.direction(cand.sample);
      if (besideMinimum(start, cand.channel)) continue;
      run(start, cand.channel);
      if (goal == Goal::BelowLevel && below()) break;
    }
  }

  if (seeds) {
    // Keep the lowest distinct end points (per channel, further apart than r / 4).
    ends.insert(ends.end(), seeds->begin(), seeds->end());
    std::sort(ends.begin(), ends.end(),
              [](const Seed& x, const Seed& y) { return x.value < y.value; });
    seeds->clear();
    for (const Seed& e : ends) {
      bool distinct = true;
      for (const Seed& k : *seeds)
        if (k.channel == e.channel && glm::distance(k.where, e.where) < 0.25 * r) distinct = false;
      if (distinct) seeds->push_back(e);
      if (int(seeds->size()) == kMaxSeeds) break;
    }
  }
  return result;
}

}  // namespace

MinimumSearch::MinimumSearch(const ShRgb& sh) : sampler_(std::make_unique<SphereSampler>(sh)) {}
MinimumSearch::~MinimumSearch() = default;

std::array<ChannelMinimum, 3> MinimumSearch::search(const std::vector<double>& w,
                                                    const ShRgb& windowed, Goal goal, double level,
                                                    std::vector<Seed>* seeds) const {
  return searchMinima(*sampler_, w, windowed, goal, level, seeds);
}

}  // namespace detail

namespace {

void checkOrder(int order) {
  if (order < 0 || order > kMaxOrder) {
    throw Error(ErrorKind::Usage, "--window",
                "order " + std::to_string(order) + " is outside 0.." + std::to_string(kMaxOrder));
  }
}

}  // namespace

double minimumOverSphere(const ShRgb& sh, glm::dvec3* where) {
  checkOrder(sh.order);
  const detail::MinimumSearch search(sh);
  const auto minima =
      search.search(std::vector<double>(sh.order + 1, 1.0), sh, detail::Goal::Overall);
  int best = 0;
  for (int c = 1; c < 3; ++c)
    if (minima[c].value < minima[best].value) best = c;
  if (where) *where = minima[best].where;
  return minima[best].value;
}

glm::dvec3 minimumPerChannel(const ShRgb& sh) {
  checkOrder(sh.order);
  const detail::MinimumSearch search(sh);
  const auto minima =
      search.search(std::vector<double>(sh.order + 1, 1.0), sh, detail::Goal::PerChannel);
  return {minima[0].value, minima[1].value, minima[2].value};
}

}  // namespace envlight::sh
