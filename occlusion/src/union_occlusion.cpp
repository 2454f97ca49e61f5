#include "union_occlusion.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "envlight/core/error.h"
#include "envlight/occlusion/kernel.h"
#include "envlight/occlusion/sub_directions.h"
#include "tree_traversal.h"
#include "union_kernel.h"

namespace envlight::detail {

namespace {

using union_kernel::SampleSpan;

// The samples of one query grouped for the cull: `groups` runs of `per` samples, each run
// bounded by a cone about its centre direction (sub_directions.h's cells, or one light's
// cone), the centres and bounds structure of arrays so that the cull tests every group at
// once.
constexpr int kMaxGroups = 64;  // the GPU pass's limit too (gpu_occlusion_pass.h)
constexpr int kCullWidth = 16;  // groups culled per step; kMaxGroups is a multiple
struct SampleGroups {
  int groups = 0, per = 0;
  const float *x, *y, *z, *yb, *sb;
  float dirX[kMaxGroups] = {}, dirY[kMaxGroups] = {}, dirZ[kMaxGroups] = {};
  float cosBound[kMaxGroups] = {}, sinBound[kMaxGroups] = {};

  SampleGroups(int groupCount, int perGroup, const float* sx, const float* sy, const float* sz,
               const float* syb, const float* ssb, const glm::vec3* groupDir, const float* groupCos,
               const float* groupSin)
      : groups(groupCount), per(perGroup), x(sx), y(sy), z(sz), yb(syb), sb(ssb) {
    if (groups > kMaxGroups)
      throwUsageError("--dirs", "the union kernel supports at most 64 directions");
    for (int k = 0; k < groups; ++k) {
      dirX[k] = groupDir[k].x;
      dirY[k] = groupDir[k].y;
      dirZ[k] = groupDir[k].z;
      cosBound[k] = groupCos[k];
      sinBound[k] = groupSin[k];
    }
  }
  SampleSpan span(int k) const {
    const int o = k * per;
    return {x + o, y + o, z + o, yb + o, sb + o, per};
  }
  // Bit k: whether the cone (unit axis u, cos / sin of its angular radius) reaches group
  // k (union_coverage.glsl's coneReaches), for all groups in branch-free loops: the cull's
  // branches, one per group and occluder, were as hard to predict as the geometry. The
  // inner loop has a fixed 16 trips (one AVX-512 register, the default 16 cells): over
  // `groups` trips GCC vectorised it 32 wide and ran 16 cells in its scalar remainder.
  std::uint64_t touched(const glm::vec3& u, float ca, float sa) const {
    std::uint64_t mask = 0;
    for (int base = 0; base < groups; base += kCullWidth) {
      std::uint32_t bits = 0;
      for (int j = 0; j < kCullWidth; ++j) {
        const int k = base + j;
        const float d = u.x * dirX[k] + u.y * dirY[k] + u.z * dirZ[k];
        bits |= std::uint32_t(union_kernel::coneReaches(d, ca, sa, cosBound[k], sinBound[k])) << j;
      }
      mask |= std::uint64_t(bits) << base;
    }
    // The groups past the last (zeros) are not cells.
    return groups >= kMaxGroups ? mask : mask & ((std::uint64_t(1) << groups) - 1);
  }
};

// Rows of the rotation into the samples' frame (the tangent frame, or the identity).
struct Frame {
  glm::vec3 t{1, 0, 0}, b{0, 1, 0}, n{0, 0, 1};
  glm::vec3 operator()(const glm::vec3& v) const {
    return {glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)};
  }
};

struct Counters {
  std::uint64_t visited = 0, touched = 0, quads = 0;
};

// Near-field quads waiting to be set up together (union_kernel.h's viewQuads): corners
// relative to the receiver, world frame.
struct QuadBatch {
  glm::vec3 corner[4][union_kernel::kQuadBatch];
  float weight[union_kernel::kQuadBatch];
  int count = 0;
};

// One receiver's accumulators and what it needs to mark them.
struct Raster {
  const SampleGroups& g;
  const Frame& frame;
  glm::vec3 normal;  // the receiver's, world frame
  float* front;
  float* back;
  bool sides;
  Counters& count;
  QuadBatch quads{};

  float* side(bool facing) const { return (facing || !sides) ? front : back; }

  void cap(const glm::vec3& dirWorld, float omega, bool facing, float weight) {
    const glm::vec3 w = frame(dirWorld);
    const float ya = std::min(2.0f, omega / (2.0f * std::numbers::pi_v<float>));
    const float sa = union_kernel::capSine(omega), ca = 1.0f - ya;
    float* acc = side(facing);
    for (std::uint64_t m = g.touched(w, ca, sa); m != 0; m &= m - 1) {
      const int k = std::countr_zero(m);
      ++count.touched;
      union_kernel::splatCap(g.span(k), acc + k * g.per, w, ya, sa, weight);
    }
  }

  // Corners relative to the receiver (world frame), in order around the quad. Marked when
  // the batch is full or flushed.
  void quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
            float weight) {
    // Wholly below the tangent plane: hidden by the receiver's own surface. Tested before
    // the batch: on a convex surface most near quads end here.
    if (glm::dot(a, normal) <= 0.0f && glm::dot(b, normal) <= 0.0f && glm::dot(c, normal) <= 0.0f &&
        glm::dot(d, normal) <= 0.0f)
      return;
    const int i = quads.count++;
    quads.corner[0][i] = a;
    quads.corner[1][i] = b;
    quads.corner[2][i] = c;
    quads.corner[3][i] = d;
    quads.weight[i] = weight;
    if (quads.count == union_kernel::kQuadBatch) flushQuads();
  }

  // Sets up the waiting quads at once, then rasterises each into the cells it reaches.
  void flushQuads() {
    const int n = quads.count;
    union_kernel::QuadCorners corners;
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 4; ++k) {
        const glm::vec3 v = frame(quads.corner[k][i]);
        corners.x[k][i] = v.x;
        corners.y[k][i] = v.y;
        corners.z[k][i] = v.z;
      }
    }
    union_kernel::QuadViews views;
    union_kernel::viewQuads(corners, n, views);
    quads.count = 0;
    for (int i = 0; i < n; ++i) {
      if (!views.visible[i]) continue;
      ++count.quads;
      const union_kernel::QuadView q = union_kernel::quadView(views, i);
      float* acc = side(q.facing);
      for (std::uint64_t m = g.touched(q.axis, q.cosSpread, q.sinSpread); m != 0; m &= m - 1) {
        const int k = std::countr_zero(m);
        union_kernel::rasterQuad(g.span(k), acc + k * g.per, q, quads.weight[i]);
      }
    }
  }
};

// Marks one occluder: the near field's mesh pieces within reach (blended into the cap over
// the last disk radius, as near_field.h, so the occlusion does not jump under animation),
// else kernel.h's cap.
void addOccluder(Raster& raster, const glm::vec3& p, const glm::vec3& n, const glm::vec3& c,
                 const glm::vec3& m, float area, std::int32_t disk, const DiskSet& disks,
                 const DiskRegions* regions, const OcclusionOptions& o) {
  float capWeight = 1.0f;
  if (regions && disk >= 0) {
    // The disk's radius as the tree bounds it: its piece's reach on a sliver (disks.h).
    const float r = leafRadius(disks, std::size_t(disk)), dist = glm::length(c - p);
    if (dist < o.nearFieldRadii * r) {
      const float t =
          std::clamp(dist / r - (o.nearFieldRadii - 1.0f), 0.0f, 1.0f);  // 0: pieces, 1: cap
      const std::size_t d = std::size_t(disk);
      const glm::vec3 cc = c - p;
      for (std::uint32_t i = regions->offset[d]; i < regions->offset[d + 1]; ++i) {
        const glm::vec3 a = disks.position[regions->others[i].x] - p,
                        b = disks.position[regions->others[i].y] - p;
        raster.quad(cc, 0.5f * (cc + a), (cc + a + b) / 3.0f, 0.5f * (cc + b), 1.0f - t);
      }
      if (!(t > 0.0f)) return;
      capWeight = t;
    }
  }
  const kernel::DiskView view =
      kernel::viewDisk(p, n, c, m, area, o.solidAngle == SolidAngleModel::Bunnell);
  if (!view.visible) return;
  raster.cap(view.direction, view.omega, glm::dot(m, p - c) >= 0.0f, capWeight);
}

// The point receiver r sees from: lifted off its disk with the exact near field, from where
// its cells see its own piece of mesh too (union_coverage.glsl's receiverLift, which says
// why); its light cones do not.
glm::vec3 liftedReceiver(const DiskSet& disks, std::size_t r, bool exactNearField) {
  const float lift = exactNearField ? union_kernel::receiverLift(disks.area[r]) : 0.0f;
  return disks.position[r] + lift * disks.normal[r];
}

}  // namespace

bool unionSides(const OcclusionOptions& o) {
  if (o.combine == CombineMode::Sides) return true;
  if (o.combine == CombineMode::SumClamp) return false;
  throwUsageError("--combine", "the union kernel combines per sub-direction: sides or sum (not " +
                                   combineModeName(o.combine) + ")");
}

// Function multiversioning (GCC's target_clones, resolved once at load time): the loops
// over sub-directions are vectorised for AVX-512 (16 lanes: one cell of 16 sub-directions
// per instruction), AVX2 and the x86-64 baseline, and run at the widest the CPU has. A
// clone is compiled for its ISA with what is inlined into it only, so `flatten` inlines
// the traversal and the per-occluder work (addOccluder, Raster): left outside, they ran
// at the baseline's 4 lanes.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define ENVLIGHT_VECTOR_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), flatten))
#else
#define ENVLIGHT_VECTOR_CLONES
#endif

namespace {

struct PassInputs {
  const DiskSet& disks;
  const DiskTree& tree;
  const SubDirections& sub;
  const OcclusionOptions& options;
  const DiskRegions* regions;
  bool sides;
};

// One receiver's cell visibilities from its accumulators, cellOccluded blended per block
// of sub.blendSide x sub.blendSide cells (union_coverage.glsl's blockCellOccluded; the
// blocks at the grid's far edges may be narrower).
void cellVisibilities(const SubDirections& sub, const float* front, const float* back, bool sides,
                      float* visibility) {
  const int q = sub.perCell, b = sub.blendSide;
  for (int bj = 0; bj < sub.side; bj += b) {
    for (int bi = 0; bi < sub.side; bi += b) {
      const int iEnd = std::min(sub.side, bi + b), jEnd = std::min(sub.side, bj + b);
      union_kernel::SampleSums cell[kMaxBlendSide * kMaxBlendSide], block;
      int cells = 0;
      for (int cj = bj; cj < jEnd; ++cj) {
        for (int ci = bi; ci < iEnd; ++ci, ++cells) {
          const int o = (cj * sub.side + ci) * q;
          cell[cells] = union_kernel::sampleSums(front + o, back + o, q, sides);
          block.covered += cell[cells].covered;
          block.front += cell[cells].front;
          block.back += cell[cells].back;
        }
      }
      const float blockOccluded = union_kernel::occludedOf(block, cells * q, sides);
      const float blockUnion = block.covered / float(cells * q);
      int c = 0;
      for (int cj = bj; cj < jEnd; ++cj) {
        for (int ci = bi; ci < iEnd; ++ci, ++c) {
          const float occluded = cells == 1
                                     ? blockOccluded
                                     : union_kernel::blockCellOccluded(cell[c].covered / float(q),
                                                                       blockUnion, blockOccluded);
          visibility[cj * sub.side + ci] = 1.0f - occluded;
        }
      }
    }
  }
}

// Receivers [begin, end): their cells' visibilities and AO into `result`.
ENVLIGHT_VECTOR_CLONES
void rasterReceivers(const PassInputs& in, std::size_t begin, std::size_t end,
                     OcclusionResult& result, Counters& count) {
  const SubDirections& sub = in.sub;
  const SampleGroups g(sub.cells, sub.perCell, sub.x.data(), sub.y.data(), sub.z.data(),
                       sub.yb.data(), sub.sb.data(), sub.cellDir.data(), sub.cosBound.data(),
                       sub.sinBound.data());
  const std::size_t n = std::size_t(sub.cells), total = n * std::size_t(sub.perCell);
  std::vector<float> front(total), back(total);
  for (std::size_t r = begin; r < end; ++r) {
    const glm::vec3 normal = in.disks.normal[r];
    const glm::vec3 p = liftedReceiver(in.disks, r, in.regions != nullptr);
    Frame frame;
    tangentFrame(normal, frame.t, frame.b);
    frame.n = normal;
    std::fill(front.begin(), front.end(), 0.0f);
    std::fill(back.begin(), back.end(), 0.0f);
    Raster raster{g, frame, normal, front.data(), back.data(), in.sides, count};
    count.visited += forEachOccluderFrom(
        in.disks, in.tree, r, p, in.regions != nullptr, in.options, nullptr, nullptr,
        [&](const glm::vec3& c, const glm::vec3& m, float a, float, std::int32_t disk) {
          addOccluder(raster, p, normal, c, m, a, disk, in.disks, in.regions, in.options);
        });
    raster.flushQuads();
    cellVisibilities(sub, front.data(), back.data(), in.sides, &result.visibility[r * n]);
    float sum = 0.0f;
    for (std::size_t k = 0; k < n; ++k) sum += result.visibility[r * n + k];
    result.ao[r] = sum / float(n);
  }
}

}  // namespace

OcclusionResult unionOcclusion(const DiskSet& disks, const DiskTree& tree,
                               const HemisphereDirections& dirs, const OcclusionOptions& options,
                               const DiskRegions* regions) {
  const SubDirections sub = makeSubDirections(dirs);
  const PassInputs in{disks, tree, sub, options, regions, unionSides(options)};
  const std::size_t n = std::size_t(dirs.count);
  OcclusionResult result;
  result.visibility.assign(disks.size() * n, 1.0f);
  result.ao.assign(disks.size(), 1.0f);
  std::atomic<std::uint64_t> visited{0}, touched{0}, quads{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, disks.size(), 16),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      Counters count;
                      rasterReceivers(in, range.begin(), range.end(), result, count);
                      visited += count.visited;
                      touched += count.touched;
                      quads += count.quads;
                    });
  result.nodesVisited = visited;
  result.cellsTouched = touched;
  result.quadsRasterised = quads;
  return result;
}

ConeSamples makeConeSamples(const glm::vec3& axis, float radius) {
  ConeSamples s;
  glm::vec3 t, b;
  tangentFrame(axis, t, b);
  const float omega = kernel::capSolidAngle(radius), oneMinusCos = omega / (2.0f * kernel::kPi);
  const float yb = oneMinusCos / float(kConeSamples);
  for (int j = 0; j < kConeSamples; ++j) {
    const glm::vec2 u((float(j % 4) + 0.5f) / 4.0f, (float(j / 4) + 0.5f) / 4.0f);
    const glm::vec2 disk = concentricSquareToDisk(u);
    const float rho2 = glm::dot(disk, disk), rho = std::sqrt(rho2);
    // Equal solid angles: 1 - cos(theta) grows with the disk's area, rho^2.
    const float y = rho2 * oneMinusCos, cosTheta = 1.0f - y,
                sinTheta = std::sqrt(std::max(0.0f, y * (2.0f - y)));
    const glm::vec2 dir2 = rho > 0.0f ? disk / rho : glm::vec2(1.0f, 0.0f);
    const glm::vec3 d = glm::normalize(cosTheta * axis + sinTheta * (dir2.x * t + dir2.y * b));
    s.x[j] = d.x;
    s.y[j] = d.y;
    s.z[j] = d.z;
    s.yb[j] = yb;
    s.sb[j] = std::sqrt(std::max(0.0f, yb * (2.0f - yb)));
  }
  // The samples' caps lie within the cone's radius plus one sample's.
  const float bound = std::min(kernel::kPi, radius + std::acos(1.0f - yb) + 1e-3f);
  s.cosBound = std::cos(bound);
  s.sinBound = std::sin(bound);
  return s;
}

namespace {

// Receivers [begin, end): the visibility of each one's cone (axes[r], angularRadii[r]),
// vectorised as rasterReceivers.
ENVLIGHT_VECTOR_CLONES
void coneReceivers(const DiskSet& disks, const DiskTree& tree, const std::vector<glm::vec3>& axes,
                   const std::vector<float>& angularRadii, const OcclusionOptions& options,
                   const DiskRegions* regions, bool sides, std::size_t begin, std::size_t end,
                   std::vector<float>& visibility) {
  for (std::size_t r = begin; r < end; ++r) {
    const glm::vec3 normal = disks.normal[r];
    const glm::vec3 p = liftedReceiver(disks, r, regions != nullptr);
    const ConeSamples s = makeConeSamples(axes[r], coneQueryRadius(angularRadii[r]));
    const SampleGroups g(1, kConeSamples, s.x, s.y, s.z, s.yb, s.sb, &axes[r], &s.cosBound,
                         &s.sinBound);
    float front[kConeSamples] = {}, back[kConeSamples] = {};
    const Frame identity;
    Counters count;
    Raster raster{g, identity, normal, front, back, sides, count};
    forEachOccluderFrom(
        disks, tree, r, p, false, options, nullptr, nullptr,
        [&](const glm::vec3& c, const glm::vec3& m, float a, float, std::int32_t disk) {
          addOccluder(raster, p, normal, c, m, a, disk, disks, regions, options);
        });
    raster.flushQuads();
    visibility[r] = 1.0f - union_kernel::occludedFraction(front, back, kConeSamples, sides);
  }
}

}  // namespace

std::vector<float> unionConeVisibility(const DiskSet& disks, const DiskTree& tree,
                                       const std::vector<glm::vec3>& axes,
                                       const std::vector<float>& angularRadii,
                                       const OcclusionOptions& options,
                                       const DiskRegions* regions) {
  const bool sides = unionSides(options);
  std::vector<float> visibility(disks.size(), 1.0f);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, disks.size(), 16),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      coneReceivers(disks, tree, axes, angularRadii, options, regions, sides,
                                    range.begin(), range.end(), visibility);
                    });
  return visibility;
}

}  // namespace envlight::detail
