#include "envlight/sh/irradiance_reference.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/huge_pages.h"
#include "envlight/core/luminance.h"
#include "envlight/sh/accuracy.h"

namespace envlight::sh {

namespace {

using std::numbers::pi;

// Budget of the horizon-crossing texels and blocks kept whole: each may err by up to its
// luminous flux times twice the sine of its bounding radius; a texel is split while that
// exceeds kStraddleBudget * flux / width, a block of side s texels opened while it exceeds
// s times that. About 2 W texels (2 W / s blocks) cross a horizon, so the sum of the bounds
// stays near 1.6e-4 of the flux, 6.4e-4 of the mean irradiance (flux / 4); the errors
// themselves are far smaller (below 1e-5 of the mean irradiance against the brute force on
// the bundled maps at 512 x 256 and 2048 x 1024, tests/sh/reference_test.cpp), and a
// uniform region is taken in blocks of about W / 200 texels a side (8 x 8 at 2048 x 1024),
// so the cost per normal hardly grows with the map.
constexpr double kStraddleBudget = 8e-5;
constexpr int kMaxSplitDepth = 8;
// The finest stored level has blocks of 2^level texels a side: 2 x 2, or larger where that
// would exceed kMaxFineBlocks blocks (memory: 112 bytes a block; 4 x 4 at 2048 x 1024).
constexpr int kMinFineLevel = 1;
constexpr std::size_t kMaxFineBlocks = std::size_t(1) << 17;
// Normals per progress report.
constexpr std::size_t kProgressBatch = 64;

// The closed-form direction integral of a cell, as accuracy.cpp's cellVector, in pieces:
// V = (sin2(theta) dCos(phi), cosSin(theta) dPhi, -sin2(theta) dSin(phi)).
struct RowFactors {
  double sin2, cosSin;
};
RowFactors rowFactors(double t0, double t1) {
  return {0.5 * ((t1 - std::sin(t1) * std::cos(t1)) - (t0 - std::sin(t0) * std::cos(t0))),
          0.5 * (std::sin(t1) * std::sin(t1) - std::sin(t0) * std::sin(t0))};
}
struct ColumnFactors {
  double dCos, dPhi, dSin;
};
ColumnFactors columnFactors(double p0, double p1) {
  return {std::cos(p0) - std::cos(p1), p1 - p0, std::sin(p1) - std::sin(p0)};
}
glm::dvec3 cellVector(const RowFactors& r, const ColumnFactors& c) {
  return {r.sin2 * c.dCos, r.cosSin * c.dPhi, -r.sin2 * c.dSin};
}

// A cone containing every direction of the cell theta in [t0, t1], phi in [p0, p1]: from
// the centre, along the meridian then along the latitude circle, so its half-angle is at
// most (t1 - t0) / 2 + max sin(theta) (p1 - p0) / 2. `sinRadius` >= 1 when the cone is a
// hemisphere or more (never entirely above or below a horizon).
struct Cone {
  glm::dvec3 axis;
  double sinRadius;
};
Cone cellCone(double t0, double t1, double p0, double p1) {
  const double tc = 0.5 * (t0 + t1), pc = 0.5 * (p0 + p1);
  const double maxSin = (t0 <= pi / 2 && t1 >= pi / 2) ? 1.0 : std::max(std::sin(t0), std::sin(t1));
  const double radius = 0.5 * (t1 - t0) + maxSin * 0.5 * (p1 - p0);
  return {{std::sin(tc) * std::sin(pc), std::cos(tc), -std::sin(tc) * std::cos(pc)},
          radius >= pi / 2 ? 2.0 : std::sin(radius)};
}

// Sum of L_c V over a block's texels, c = r, g, b (kept apart from the cones, which every
// visit reads, while the sums are read only for blocks entirely above the horizon).
using BlockSum = std::array<glm::dvec3, 3>;

class Pyramid {
 public:
  explicit Pyramid(const ImageRGB& map) : map_(map), w_(map.width), h_(map.height) {
    rows_.resize(std::size_t(h_));
    rowCone_.resize(std::size_t(h_));
    rowOmega_.resize(std::size_t(h_));
    for (int j = 0; j < h_; ++j) {
      rows_[j] = rowFactors(theta(j), theta(j + 1));
      const Cone c = cellCone(theta(j), theta(j + 1), -pi / w_, pi / w_);  // about phi = 0
      rowCone_[j] = {std::sin(0.5 * (theta(j) + theta(j + 1))), c.axis.y, c.sinRadius};
      rowOmega_[j] = (std::cos(theta(j)) - std::cos(theta(j + 1))) * 2.0 * pi / w_;
    }
    cols_.resize(std::size_t(w_));
    colSin_.resize(std::size_t(w_));
    colCos_.resize(std::size_t(w_));
    for (int i = 0; i < w_; ++i) {
      cols_[i] = columnFactors(phi(i), phi(i + 1));
      const double pc = 0.5 * (phi(i) + phi(i + 1));
      colSin_[i] = std::sin(pc);
      colCos_[i] = std::cos(pc);
    }
    fine_ = kMinFineLevel;
    while (blocksAt(fine_) > kMaxFineBlocks) ++fine_;
    top_ = fine_;
    while ((w_ >> top_) > 8) ++top_;  // a top level of at most 8 x 4 blocks
    cones_.resize(std::size_t(top_ + 1));
    sums_.resize(std::size_t(top_ + 1));
    flux_.resize(std::size_t(top_ + 1));
    buildFine();
    for (int k = fine_ + 1; k <= top_; ++k) buildCoarse(k);
    double flux = 0.0;
    for (double f : flux_[top_]) flux += f;
    straddleBudget_ = kStraddleBudget * flux / w_;
    for (const BlockSum& b : sums_[top_])
      for (int c = 0; c < 3; ++c) moment_[c] += b[c];
  }

  // The irradiance at -n from that at n: E(n) - E(-n) is the integral of L n . w, n . S
  // with S the map's first moment (per channel). The walk's own approximations are mirror
  // images at -n (a block straddles for both or neither, max(0, x) - max(0, -x) = x), so
  // this is the walk at -n to rounding.
  glm::dvec3 opposite(const glm::dvec3& n, const glm::dvec3& e) const {
    return e -
           glm::dvec3(glm::dot(n, moment_[0]), glm::dot(n, moment_[1]), glm::dot(n, moment_[2]));
  }

  glm::dvec3 irradiance(const glm::dvec3& n) const {
    glm::dvec3 sum(0.0);
    struct Item {
      int level, bi, bj;
    };
    thread_local std::vector<Item> stack;
    stack.clear();
    for (int bj = 0; bj < rowsAt(top_); ++bj)
      for (int bi = 0; bi < colsAt(top_); ++bi) stack.push_back({top_, bi, bj});
    while (!stack.empty()) {
      const Item it = stack.back();
      stack.pop_back();
      const std::size_t at = std::size_t(it.bj) * colsAt(it.level) + it.bi;
      const Cone& cone = cones_[it.level][at];
      const double c = glm::dot(n, cone.axis);
      if (c >= cone.sinRadius) {
        const BlockSum& b = sums_[it.level][at];
        sum += glm::dvec3(glm::dot(n, b[0]), glm::dot(n, b[1]), glm::dot(n, b[2]));
        continue;
      }
      if (c <= -cone.sinRadius) continue;
      // A straddling block errs by at most its luminous flux times 2 sin r if taken as
      // max(0, n . S_b) (the integrand is n . w above the horizon and within sin r of 0
      // below it): kept whole while that is within the budget of the horizon texels it
      // stands for, one per texel of its side (~2 W texels cross a horizon, ~2 W / side
      // such blocks), so the bound on the sum stays that of the texels'.
      if (flux_[it.level][at] * 2.0 * std::min(cone.sinRadius, 1.0) <=
          straddleBudget_ * double(1 << it.level)) {
        const BlockSum& b = sums_[it.level][at];
        sum += glm::max(glm::dvec3(glm::dot(n, b[0]), glm::dot(n, b[1]), glm::dot(n, b[2])),
                        glm::dvec3(0.0));
        continue;
      }
      if (it.level == fine_) {
        sum += texels(n, it.bi << fine_, it.bj << fine_);
        continue;
      }
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const int ci = 2 * it.bi + di, cj = 2 * it.bj + dj;
          if (ci < colsAt(it.level - 1) && cj < rowsAt(it.level - 1))
            stack.push_back({it.level - 1, ci, cj});
        }
    }
    return sum;
  }

 private:
  double theta(int j) const { return pi * j / h_; }
  double phi(int i) const { return 2.0 * pi * i / w_ - pi; }  // u = 0.5 + phi / (2 pi)
  int colsAt(int k) const { return (w_ + (1 << k) - 1) >> k; }
  int rowsAt(int k) const { return (h_ + (1 << k) - 1) >> k; }
  std::size_t blocksAt(int k) const { return std::size_t(colsAt(k)) * std::size_t(rowsAt(k)); }

  Cone blockCone(int k, int bi, int bj) const {
    const int i1 = std::min(w_, (bi + 1) << k), j1 = std::min(h_, (bj + 1) << k);
    return cellCone(theta(bj << k), theta(j1), phi(bi << k), phi(i1));
  }

  void buildFine() {
    const int k = fine_, cols = colsAt(k);
    // Up to 14 MB at 2048 x 1024, filled once: on huge pages, not a fault per 4 KiB (a
    // quarter of a 2048 x 1024 bake's faults, each several microseconds on a virtual machine).
    reserveOnHugePages(cones_[k], blocksAt(k));
    reserveOnHugePages(sums_[k], blocksAt(k));
    reserveOnHugePages(flux_[k], blocksAt(k));
    cones_[k].resize(blocksAt(k));
    sums_[k].resize(blocksAt(k));
    flux_[k].resize(blocksAt(k));
    tbb::parallel_for(0, rowsAt(k), [&](int bj) {
      for (int bi = 0; bi < cols; ++bi) {
        cones_[k][std::size_t(bj) * cols + bi] = blockCone(k, bi, bj);
        BlockSum& b = sums_[k][std::size_t(bj) * cols + bi];
        b = {};
        double flux = 0.0;
        const int i1 = std::min(w_, (bi + 1) << k), j1 = std::min(h_, (bj + 1) << k);
        for (int j = bj << k; j < j1; ++j)
          for (int i = bi << k; i < i1; ++i) {
            const glm::dvec3 v = cellVector(rows_[j], cols_[i]);
            const glm::vec3 l = map_.at(i, j);
            b[0] += double(l.r) * v;
            b[1] += double(l.g) * v;
            b[2] += double(l.b) * v;
            flux += luminance(glm::dvec3(l)) * rowOmega_[j];
          }
        flux_[k][std::size_t(bj) * cols + bi] = flux;
      }
    });
  }

  void buildCoarse(int k) {
    const int cols = colsAt(k), fineCols = colsAt(k - 1), fineRows = rowsAt(k - 1);
    cones_[k].resize(blocksAt(k));
    sums_[k].resize(blocksAt(k));
    flux_[k].assign(blocksAt(k), 0.0);
    for (int bj = 0; bj < rowsAt(k); ++bj)
      for (int bi = 0; bi < cols; ++bi) {
        cones_[k][std::size_t(bj) * cols + bi] = blockCone(k, bi, bj);
        BlockSum& b = sums_[k][std::size_t(bj) * cols + bi];
        b = {};
        for (int dj = 0; dj < 2; ++dj)
          for (int di = 0; di < 2; ++di) {
            const int ci = 2 * bi + di, cj = 2 * bj + dj;
            if (ci >= fineCols || cj >= fineRows) continue;
            const BlockSum& c = sums_[k - 1][std::size_t(cj) * fineCols + ci];
            for (int ch = 0; ch < 3; ++ch) b[ch] += c[ch];
            flux_[k][std::size_t(bj) * cols + bi] += flux_[k - 1][std::size_t(cj) * fineCols + ci];
          }
      }
  }

  // The texels of the fine block whose first texel is (i0, j0).
  glm::dvec3 texels(const glm::dvec3& n, int i0, int j0) const {
    glm::dvec3 sum(0.0);
    const int side = 1 << fine_;
    const int i1 = std::min(w_, i0 + side), j1 = std::min(h_, j0 + side);
    for (int j = j0; j < j1; ++j) {
      // Read from the map: a fine block's rows are a few texels each, and the walk takes
      // smooth regions in whole blocks, so a copy laid out block by block no longer paid
      // for its 12 bytes a texel.
      const glm::vec3* row = &map_.pixels[std::size_t(j) * w_];
      // The row's cone about phi = 0 turned to each column: axis (s sin pc, y, -s cos pc).
      const RowCone& rc = rowCone_[j];
      const double ny = n.y * rc.y, nx = n.x * rc.s, nz = n.z * rc.s;
      const RowFactors& rf = rows_[j];
      for (int i = i0; i < i1; ++i) {
        const double c = nx * colSin_[i] + ny - nz * colCos_[i];
        if (c <= -rc.sinRadius) continue;
        const glm::dvec3 l(row[i]);
        const glm::dvec3 v = cellVector(rf, cols_[i]);
        if (c >= rc.sinRadius) {
          sum += l * glm::dot(n, v);
          continue;
        }
        const double lum = luminance(l);
        sum += l * (lum * rowOmega_[j] * 2.0 * std::min(rc.sinRadius, 1.0) <= straddleBudget_
                        ? std::max(0.0, glm::dot(n, v))
                        : straddling(n, theta(j), theta(j + 1), phi(i), phi(i + 1), v, lum,
                                     rc.sinRadius, 0));
      }
    }
    return sum;
  }

  // The integral of max(0, n . w) over a cell the horizon may cross, of luminance `lum`:
  // max(0, n . V) unless that can err (by up to lum dOmega 2 sin r) beyond the budget, else
  // the sum over its four quarters.
  double straddling(const glm::dvec3& n, double t0, double t1, double p0, double p1,
                    const glm::dvec3& v, double lum, double sinRadius, int depth) const {
    const double dOmega = (std::cos(t0) - std::cos(t1)) * (p1 - p0);
    if (depth >= kMaxSplitDepth || lum * dOmega * 2.0 * std::min(sinRadius, 1.0) <= straddleBudget_)
      return std::max(0.0, glm::dot(n, v));
    const double tm = 0.5 * (t0 + t1), pm = 0.5 * (p0 + p1);
    double sum = 0.0;
    for (const auto& [a0, a1] : {std::pair{t0, tm}, std::pair{tm, t1}}) {
      const RowFactors r = rowFactors(a0, a1);
      for (const auto& [b0, b1] : {std::pair{p0, pm}, std::pair{pm, p1}}) {
        const glm::dvec3 cv = cellVector(r, columnFactors(b0, b1));
        const Cone cone = cellCone(a0, a1, b0, b1);
        const double c = glm::dot(n, cone.axis);
        if (c >= cone.sinRadius)
          sum += glm::dot(n, cv);
        else if (c > -cone.sinRadius)
          sum += straddling(n, a0, a1, b0, b1, cv, lum, cone.sinRadius, depth + 1);
      }
    }
    return sum;
  }

  const ImageRGB& map_;
  int w_, h_;
  std::vector<RowFactors> rows_;
  struct RowCone {
    double s, y, sinRadius;  // a row's texel cone about phi = 0: axis (s sin 0, y, -s cos 0)
  };
  std::vector<RowCone> rowCone_;
  std::vector<double> rowOmega_;  // texel solid angle of each row
  std::vector<ColumnFactors> cols_;
  std::vector<double> colSin_, colCos_;
  double straddleBudget_ = 0.0;
  BlockSum moment_{};  // sum of L_c V over the map
  int fine_ = kMinFineLevel, top_ = kMinFineLevel;
  std::vector<std::vector<Cone>> cones_;  // per level, row-major blocks
  std::vector<std::vector<BlockSum>> sums_;
  std::vector<std::vector<double>> flux_;  // luminous flux of each block, per level
};

}  // namespace

ReferenceKind parseReferenceKind(std::string_view name) {
  if (name == "fast") return ReferenceKind::Fast;
  if (name == "brute") return ReferenceKind::BruteForce;
  throw Error(ErrorKind::Usage, "--reference",
              "unknown reference '" + std::string(name) + "' (fast or brute)");
}

std::string_view referenceKindName(ReferenceKind kind) {
  return kind == ReferenceKind::Fast ? "fast" : "brute";
}

std::vector<glm::dvec3> hierarchicalIrradiance(const ImageRGB& map,
                                               const std::vector<glm::dvec3>& normals,
                                               const ReferenceProgress& progress) {
  if (map.empty()) throw Error(ErrorKind::Usage, "reference irradiance", "empty environment map");
  const Pyramid pyramid(map);
  // Normals laid out as antipodalFibonacciSphere lays them (the second half the first's
  // negations): only the first half is walked.
  const std::size_t n = normals.size(), walked = (n + 1) / 2;
  bool paired = n >= 2;
  for (std::size_t k = walked; k < n && paired; ++k) paired = normals[k] == -normals[k - walked];
  const std::size_t count = paired ? walked : n;
  std::vector<glm::dvec3> result(n);
  for (std::size_t start = 0; start < count; start += kProgressBatch) {
    const std::size_t end = std::min(count, start + kProgressBatch);
    tbb::parallel_for(start, end, [&](std::size_t k) {
      result[k] = pyramid.irradiance(normals[k]);
      if (paired && k + walked < n) result[k + walked] = pyramid.opposite(normals[k], result[k]);
    });
    if (progress) progress(paired ? std::min(n, end + std::min(end, n - walked)) : end, n);
  }
  return result;
}

std::vector<glm::dvec3> referenceIrradiance(ReferenceKind kind, const ImageRGB& map,
                                            const std::vector<glm::dvec3>& normals,
                                            const ReferenceProgress& progress) {
  if (kind == ReferenceKind::Fast) return hierarchicalIrradiance(map, normals, progress);
  std::vector<glm::dvec3> result = bruteForceIrradiance(map, normals);
  if (progress) progress(normals.size(), normals.size());
  return result;
}

}  // namespace envlight::sh
