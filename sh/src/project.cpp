#include "envlight/sh/project.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "envlight/sh/basis.h"
#include "envlight/sh/quadrature.h"
#include "row_blocks.h"

namespace envlight::sh {

// The map is piecewise constant over its texels, and each coefficient is the exact
// integral of that function against Y_lm:
//   L_lm = sum_j sum_i L(i, j) * integral over texel (i, j) of Y_lm dOmega.
// The basis shares the map's pole and azimuth (basis.h), so the texel integral
// separates into a row factor and a column factor:
//   integral = Theta_lm(j) * Phi_m(i),
//   Theta_lm(j) = int_{theta_j}^{theta_j+1} Lambda_l^m(theta) sin(theta) dtheta,
//   Phi_m(i)    = sqrt(2) int_{phi_i}^{phi_i+1} cos(m phi) (or sin) dphi, in closed form.
// Theta is a trigonometric polynomial of degree <= order + 1 in theta, and
// Gauss-Legendre with 2 order + 16 nodes integrates it to rounding even over a whole
// [0, pi] row (a 1-row map). The cost is O(W H L) for the column sums plus
// O(H L^2) for the rows, instead of O(W H L^2) for per-texel basis evaluation, and a
// constant map projects onto L00 = sqrt(4 pi) and zero elsewhere exactly.
namespace {

// Rows rowBegin..rowEnd - 1 of a w x h map whose row j starts at rowOf(j).
template <typename RowOf>
ShRgb projectRows(const RowOf& rowOf, int w, int h, int order, int rowBegin, int rowEnd) {
  const int n = coefficientCount(order);
  const double pi = std::numbers::pi;
  if (rowBegin >= rowEnd) return ShRgb(order);

  // Column factors: cosine and sine integrals of each texel column, m = 0..order.
  std::vector<double> phiCos(std::size_t(order + 1) * w), phiSin(std::size_t(order + 1) * w);
  for (int m = 0; m <= order; ++m) {
    const double scale = m == 0 ? 1.0 : std::numbers::sqrt2;
    for (int i = 0; i < w; ++i) {
      const double p0 = 2.0 * pi * i / w - pi,
                   p1 = 2.0 * pi * (i + 1) / w - pi;  // u = 0.5 + phi / 2pi
      phiCos[std::size_t(m) * w + i] =
          m == 0 ? p1 - p0 : scale * (std::sin(m * p1) - std::sin(m * p0)) / m;
      phiSin[std::size_t(m) * w + i] =
          m == 0 ? 0.0 : scale * (std::cos(m * p0) - std::cos(m * p1)) / m;
    }
  }
  const QuadratureRule rule = gaussLegendre(2 * order + 16);

  // In a fixed order (row_blocks.h): the same bits on any thread count.
  std::vector<glm::dvec3> total = detail::sumRowBlocks(
      rowBegin, rowEnd, n, [&](int firstRow, int endRow, std::vector<glm::dvec3>& acc) {
        std::vector<double> theta(n), lambda(n);
        std::vector<glm::dvec3> colCos(order + 1), colSin(order + 1);
        for (int j = firstRow; j < endRow; ++j) {
          // Row factor by Gauss-Legendre in theta over the row's polar band.
          const double t0 = pi * j / h, t1 = pi * (j + 1) / h;
          std::fill(theta.begin(), theta.end(), 0.0);
          for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
            const double t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * rule.nodes[q];
            const double s = std::sin(t);
            evalLegendre(order, std::cos(t), s, lambda);
            const double weight = 0.5 * (t1 - t0) * rule.weights[q] * s;
            for (int l = 0; l <= order; ++l)
              for (int m = 0; m <= l; ++m) theta[index(l, m)] += weight * lambda[index(l, m)];
          }
          // Column sums of the row against each azimuthal frequency (the inner loop).
          const glm::vec3* row = rowOf(j);
          for (int m = 0; m <= order; ++m) {
            const double* c = &phiCos[std::size_t(m) * w];
            const double* sn = &phiSin[std::size_t(m) * w];
            double cr = 0, cg = 0, cb = 0, sr = 0, sg = 0, sb = 0;
            for (int i = 0; i < w; ++i) {
              cr += c[i] * row[i].r;
              cg += c[i] * row[i].g;
              cb += c[i] * row[i].b;
              sr += sn[i] * row[i].r;
              sg += sn[i] * row[i].g;
              sb += sn[i] * row[i].b;
            }
            colCos[m] = {cr, cg, cb};
            colSin[m] = {sr, sg, sb};
          }
          for (int l = 0; l <= order; ++l) {
            for (int m = 0; m <= l; ++m) {
              const double t = theta[index(l, m)];
              acc[index(l, m)] += t * colCos[m];
              if (m > 0) acc[index(l, -m)] += t * colSin[m];
            }
          }
        }
      });
  ShRgb result(order);
  result.coeffs = std::move(total);
  return result;
}

}  // namespace

ShRgb projectLatLong(const ImageRGB& map, int order) {
  return projectLatLongRows(map, order, 0, map.height);
}

ShRgb projectLatLongRows(const ImageRGB& map, int order, int rowBegin, int rowEnd) {
  const auto rowOf = [&](int j) { return &map.pixels[std::size_t(j) * map.width]; };
  return projectRows(rowOf, map.width, map.height, order, std::max(rowBegin, 0),
                     std::min(rowEnd, map.height));
}

ShRgb projectLatLongBand(const ImageRGB& band, int height, int rowBegin, int order) {
  const auto rowOf = [&](int j) { return &band.pixels[std::size_t(j - rowBegin) * band.width]; };
  return projectRows(rowOf, band.width, height, order, rowBegin, rowBegin + band.height);
}

int maxSupportedOrder(int width, int height) {
  return std::max(0, std::min({height - 1, (width - 1) / 2, kMaxOrder}));
}

}  // namespace envlight::sh
