#include "envlight/sh/dering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dering_rounds.h"
#include "envlight/core/error.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/quadrature.h"

namespace envlight::sh {

namespace {

// The grid: 4 (L + 1) Gauss-Legendre rows and 8 (L + 1) columns, four times what exactness
// for two order-L functions needs (L + 1 and 2 L + 1), so that a negative lobe, about
// pi / (L + 1) across, spans several samples (half that made the lifted target cost 0.1
// percentage points of error more on park).
constexpr int kRowsPerBand = 4;
constexpr int kColumnsPerBand = 8;
// Alternating projections converge linearly; the limit (per channel, all rounds together)
// bounds the work where the intersection is empty or thin (the caller keeps a window then).
constexpr int kMaxIterations = 400;
// Given up as stalled when a window of iterations closes less than this share of the gap
// between the grid's minimum and its target.
constexpr int kStallWindow = 25;
constexpr double kStallGain = 0.1;
// The grid's minimum at which the exact minimum is checked, as a fraction of the floor:
// between samples a band-limited function dips a little lower than at them.
constexpr double kGridMargin = 0.5;
// Rounds of lifting the grid's target where the exact minimum still misses the floor.
constexpr int kMaxRounds = 6;
// Over-relaxed projection onto B (values below the target pushed 1.9 times as far as onto
// it; relaxed projections converge for factors in (0, 2)): about half the iterations of the
// plain one on the bundled maps, with the same errors to 0.01 percentage points.
constexpr double kRelaxation = 1.9;

// The grid in the basis' own angles (basis.h: Y_l^m = sqrt(2) Lambda_l^m(theta) cos(m phi),
// Y_l^-m the same with sin, Y_l^0 = Lambda_l^0), so that both transforms separate: per row
// the Legendre sums (L^2), then per sample a Fourier sum over m (2 L + 1 terms), instead
// of all (L + 1)^2 basis functions at every sample.
class Grid {
 public:
  explicit Grid(int order) : order_(order), n_(coefficientCount(order)) {
    const QuadratureRule rule = gaussLegendre(kRowsPerBand * (order + 1));
    rows_ = int(rule.nodes.size());
    columns_ = kColumnsPerBand * (order + 1);
    legendre_.resize(std::size_t(rows_) * n_);
    for (int r = 0; r < rows_; ++r) {
      const double z = rule.nodes[r];
      evalLegendre(order, z, std::sqrt(std::max(0.0, 1.0 - z * z)),
                   std::span<double>(&legendre_[std::size_t(r) * n_], std::size_t(n_)));
      rowWeights_.push_back(rule.weights[r] * 2.0 * std::numbers::pi / columns_);
    }
    cos_.resize(std::size_t(order + 1) * columns_);
    sin_.resize(std::size_t(order + 1) * columns_);
    for (int m = 0; m <= order; ++m) {
      const double scale = m == 0 ? 1.0 : std::numbers::sqrt2;
      for (int c = 0; c < columns_; ++c) {
        const double phi = 2.0 * std::numbers::pi * (c + 0.5) / columns_;
        cos_[std::size_t(m) * columns_ + c] = scale * std::cos(m * phi);
        sin_[std::size_t(m) * columns_ + c] = scale * std::sin(m * phi);
      }
    }
  }
  std::size_t size() const { return std::size_t(rows_) * columns_; }

  void synthesise(const std::vector<double>& coeffs, std::vector<double>& values) const {
    values.assign(size(), 0.0);
    for (int r = 0; r < rows_; ++r) {
      const double* lambda = &legendre_[std::size_t(r) * n_];
      double* row = &values[std::size_t(r) * columns_];
      for (int m = 0; m <= order_; ++m) {
        double a = 0.0, b = 0.0;  // sum over l of c_lm Lambda_l^m, and of c_l-m
        for (int l = m; l <= order_; ++l) {
          a += coeffs[index(l, m)] * lambda[index(l, m)];
          if (m > 0) b += coeffs[index(l, -m)] * lambda[index(l, m)];
        }
        const double* cm = &cos_[std::size_t(m) * columns_];
        const double* sm = &sin_[std::size_t(m) * columns_];
        for (int c = 0; c < columns_; ++c) row[c] += a * cm[c] + b * sm[c];
      }
    }
  }
  void analyse(const std::vector<double>& values, std::vector<double>& coeffs) const {
    coeffs.assign(std::size_t(n_), 0.0);
    for (int r = 0; r < rows_; ++r) {
      const double* lambda = &legendre_[std::size_t(r) * n_];
      const double* row = &values[std::size_t(r) * columns_];
      for (int m = 0; m <= order_; ++m) {
        const double* cm = &cos_[std::size_t(m) * columns_];
        const double* sm = &sin_[std::size_t(m) * columns_];
        double a = 0.0, b = 0.0;
        for (int c = 0; c < columns_; ++c) {
          a += row[c] * cm[c];
          b += row[c] * sm[c];
        }
        a *= rowWeights_[r];
        b *= rowWeights_[r];
        for (int l = m; l <= order_; ++l) {
          coeffs[index(l, m)] += a * lambda[index(l, m)];
          if (m > 0) coeffs[index(l, -m)] += b * lambda[index(l, m)];
        }
      }
    }
  }

 private:
  int order_, n_, rows_ = 0, columns_ = 0;
  std::vector<double> legendre_;    // [row * n + index(l, m)], m >= 0
  std::vector<double> rowWeights_;  // Gauss-Legendre weight times the column spacing
  std::vector<double> cos_, sin_;   // [m * columns + c], with the sqrt(2) of m > 0
};

// One channel: bands 0..kept held at `kept`, alternating projections onto the grid values
// >= `lift` until the grid is within the margin of it. False when it stalls or `budget`
// (iterations left, counted down) runs out first.
bool deringChannel(const Grid& grid, std::vector<double>& c, const std::vector<double>& kept,
                   double lift, double floor, int& budget) {
  std::vector<double> values;
  double checkpoint = -std::numeric_limits<double>::infinity();
  for (int it = 0; budget > 0; ++it, --budget) {
    grid.synthesise(c, values);
    const double lowest = *std::min_element(values.begin(), values.end());
    if (lowest >= lift - kGridMargin * floor) return true;
    // Stalled: the sets do not meet (or hardly), so more iterations will not get there.
    if (it % kStallWindow == 0) {
      if (it > 0 && lowest - checkpoint < kStallGain * (lift - kGridMargin * floor - checkpoint))
        return false;
      checkpoint = lowest;
    }
    for (double& v : values) v = v < lift ? v + kRelaxation * (lift - v) : v;  // onto B
    grid.analyse(values, c);                         // and back onto A: band-limited ...
    std::copy(kept.begin(), kept.end(), c.begin());  // ... with the kept bands
  }
  return false;
}

}  // namespace

std::optional<ShRgb> deringKeepingLowBands(const ShRgb& radiance, int keptOrder,
                                           const glm::dvec3& floor, glm::dvec3* minimum) {
  if (keptOrder < 0 || radiance.order < 0 || radiance.order > kMaxOrder) {
    throw Error(ErrorKind::Usage, "--window",
                "deringing needs 0 <= kept order, order <= " + std::to_string(kMaxOrder));
  }
  std::optional<Grid> grid;  // set up on the first channel below its floor
  const int keptCount = coefficientCount(keptOrder);
  glm::dvec3 lift(0.0);
  std::array<int, 3> budget = {kMaxIterations, kMaxIterations, kMaxIterations};
  const auto solve = [&](int ch, int round, double exactMinimum, std::vector<double>& c) {
    if (keptOrder >= radiance.order) return false;  // nothing left to change
    if (!grid) grid.emplace(radiance.order);
    // Lift the grid's target by what the exact minimum missed, plus the margin (none the
    // first time).
    if (round > 0) lift[ch] += -exactMinimum - (1.0 - kGridMargin) * floor[ch];
    std::vector<double> kept(static_cast<std::size_t>(keptCount));
    for (int k = 0; k < keptCount; ++k) kept[k] = radiance.coeffs[k][ch];
    return deringChannel(*grid, c, kept, lift[ch], floor[ch], budget[ch]);
  };
  return detail::liftToFloor(radiance, floor, minimum, kMaxRounds, solve);
}

}  // namespace envlight::sh
