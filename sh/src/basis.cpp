#include "envlight/sh/basis.h"

#include <cmath>
#include <numbers>

namespace envlight::sh {

// Y_l^m = sqrt(2) Q_l^|m|(z) Re/Im[(x + i y)^|m|] for m > 0 / m < 0, Y_l^0 = Q_l^0(z),
// in the basis frame, where Q_l^m(z) = K_l^m P_l^m(z) / sin^m(theta) is the normalised
// associated Legendre function with its sin^m factor moved into (x + i y)^m.
// Recurrences (normalised, e.g. Holmes & Featherstone 2002, without the phase):
//   Q_0^0 = 1 / sqrt(4 pi)
//   Q_m^m = sqrt((2m + 1) / (2m)) Q_{m-1}^{m-1}
//   Q_{m+1}^m = sqrt(2m + 3) z Q_m^m
//   Q_l^m = a_lm (z Q_{l-1}^m - b_lm Q_{l-2}^m),
//     a_lm = sqrt((4l^2 - 1) / (l^2 - m^2)), b_lm = sqrt(((l-1)^2 - m^2) / (4(l-1)^2 - 1))
namespace {

// The recurrences' factors, which depend on l and m only: computed once, by the same
// expressions as they were per call, so every value is the same to the bit. Their square
// roots and divisions per call were over half of a cube projection's time (order 8).
struct LegendreFactors {
  double diagonal[kMaxOrder + 1];          // sqrt((2m + 1) / (2m)), m > 0
  double first[kMaxOrder + 1];             // sqrt(2m + 3)
  double a[kMaxOrder + 1][kMaxOrder + 1];  // a_lm, l > m + 1
  double b[kMaxOrder + 1][kMaxOrder + 1];  // b_lm, l > m + 1
  LegendreFactors() : diagonal{}, first{}, a{}, b{} {
    for (int m = 0; m <= kMaxOrder; ++m) {
      if (m > 0) diagonal[m] = std::sqrt((2.0 * m + 1.0) / (2.0 * m));
      first[m] = std::sqrt(2.0 * m + 3.0);
      for (int l = m + 2; l <= kMaxOrder; ++l) {
        const double ll = l, mm = m;
        a[l][m] = std::sqrt((4.0 * ll * ll - 1.0) / (ll * ll - mm * mm));
        b[l][m] = std::sqrt(((ll - 1) * (ll - 1) - mm * mm) / (4.0 * (ll - 1) * (ll - 1) - 1.0));
      }
    }
  }
};

const LegendreFactors& legendreFactors() {
  static const LegendreFactors factors;
  return factors;
}

}  // namespace

void evalLegendre(int order, double cosTheta, double sinTheta, std::span<double> out) {
  const LegendreFactors& f = legendreFactors();
  const double z = cosTheta;
  double qmm = 1.0 / std::sqrt(4.0 * std::numbers::pi);  // Q_m^m times sin^m(theta)
  for (int m = 0; m <= order; ++m) {
    if (m > 0) qmm *= f.diagonal[m] * sinTheta;
    double prev = 0.0, cur = qmm;  // Q_{l-1}^m, Q_l^m starting at l = m
    out[index(m, m)] = cur;
    if (m + 1 <= order) {
      prev = cur;
      cur = f.first[m] * z * qmm;
      out[index(m + 1, m)] = cur;
    }
    for (int l = m + 2; l <= order; ++l) {
      const double next = f.a[l][m] * (z * cur - f.b[l][m] * prev);
      prev = cur;
      cur = next;
      out[index(l, m)] = cur;
    }
  }
}

void evalBasis(int order, const glm::dvec3& d, std::span<double> out) {
  // The basis frame of basis.h: pole +Y, sin(theta) (cos phi, sin phi) = (-z, x).
  const double x = -d.z, y = d.x, z = d.y;
  // Legendre part with sin(theta) = 1: the sin^m factor comes from (x + i y)^m, so no
  // trigonometry and no square root are needed.
  evalLegendre(order, z, 1.0, out);
  double re = 1.0, im = 0.0;  // (x + i y)^m = sin^m(theta) (cos m phi + i sin m phi)
  for (int m = 1; m <= order; ++m) {
    const double nre = re * x - im * y;
    im = re * y + im * x;
    re = nre;
    for (int l = m; l <= order; ++l) {
      const double q = out[index(l, m)];
      out[index(l, m)] = std::numbers::sqrt2 * q * re;
      out[index(l, -m)] = std::numbers::sqrt2 * q * im;
    }
  }
}

void evalBasisOrder2(const glm::dvec3& d, std::span<double, 9> out) {
  const double x = -d.z, y = d.x, z = d.y;  // the basis frame, as in evalBasis
  out[0] = 0.28209479177387814;
  out[1] = 0.4886025119029199 * y;
  out[2] = 0.4886025119029199 * z;
  out[3] = 0.4886025119029199 * x;
  out[4] = 1.0925484305920792 * x * y;
  out[5] = 1.0925484305920792 * y * z;
  out[6] = 0.31539156525252005 * (3.0 * z * z - 1.0);
  out[7] = 1.0925484305920792 * x * z;
  out[8] = 0.5462742152960396 * (x * x - y * y);
}

void evalBasisOrder4(const glm::dvec3& d, std::span<double, 25> out) {
  evalBasisOrder2(d, out.first<9>());
  const double x = -d.z, y = d.x, z = d.y;  // the basis frame
  const double x2 = x * x, y2 = y * y, z2 = z * z;
  out[9] = 0.5900435899266435 * y * (3.0 * x2 - y2);
  out[10] = 2.890611442640554 * x * y * z;
  out[11] = 0.4570457994644658 * y * (5.0 * z2 - 1.0);
  out[12] = 0.3731763325901154 * z * (5.0 * z2 - 3.0);
  out[13] = 0.4570457994644658 * x * (5.0 * z2 - 1.0);
  out[14] = 1.445305721320277 * z * (x2 - y2);
  out[15] = 0.5900435899266435 * x * (x2 - 3.0 * y2);
  out[16] = 2.5033429417967046 * x * y * (x2 - y2);
  out[17] = 1.7701307697799304 * y * z * (3.0 * x2 - y2);
  out[18] = 0.9461746957575601 * x * y * (7.0 * z2 - 1.0);
  out[19] = 0.6690465435572892 * y * z * (7.0 * z2 - 3.0);
  out[20] = 0.10578554691520431 * (35.0 * z2 * z2 - 30.0 * z2 + 3.0);
  out[21] = 0.6690465435572892 * x * z * (7.0 * z2 - 3.0);
  out[22] = 0.47308734787878004 * (x2 - y2) * (7.0 * z2 - 1.0);
  out[23] = 1.7701307697799304 * x * z * (x2 - 3.0 * y2);
  out[24] = 0.6258357354491761 * (x2 * x2 - 6.0 * x2 * y2 + y2 * y2);
}

}  // namespace envlight::sh
