#include "envlight/occlusion/occlusion.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>

#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/kernel.h"
#include "envlight/occlusion/sub_cells.h"

namespace envlight {

CombineMode parseCombineMode(const std::string& name) {
  if (name == "multiply") return CombineMode::Multiplicative;
  if (name == "sum") return CombineMode::SumClamp;
  if (name == "exp") return CombineMode::Exponential;
  throwUsageError("--combine", "unknown combine mode '" + name + "' (multiply, sum, exp)");
}

std::string combineModeName(CombineMode mode) {
  switch (mode) {
    case CombineMode::Multiplicative: return "multiply";
    case CombineMode::SumClamp: return "sum";
    case CombineMode::Exponential: return "exp";
  }
  return "?";
}

namespace {

// Accumulates coverage per cell: for Multiplicative the running product of (1 - O),
// otherwise the running sum of O.
struct Accumulator {
  CombineMode mode;
  std::vector<float> value;
  void reset(std::size_t n) { value.assign(n, mode == CombineMode::Multiplicative ? 1.0f : 0.0f); }
  void add(std::size_t k, float o) {
    if (mode == CombineMode::Multiplicative) value[k] *= 1.0f - o;
    else value[k] += o;
  }
  float visibility(std::size_t k) const {
    switch (mode) {
      case CombineMode::Multiplicative: return value[k];
      case CombineMode::SumClamp: return std::max(0.0f, 1.0f - value[k]);
      case CombineMode::Exponential: return std::exp(-value[k]);
    }
    return 1.0f;
  }
};

// Visits every occluder a receiver sees at the given LOD: leaves (except `self`) and
// far, coherent inner nodes; stackless, by skip pointers. Returns the count visited.
template <typename F>
std::uint64_t traverse(const DiskTree& tree, const glm::vec3& p, std::int32_t self, const OcclusionOptions& o,
                       F&& occluder) {
  std::uint64_t visited = 0;
  std::size_t i = 0;
  const std::size_t n = tree.nodeCount();
  while (i < n) {
    if (tree.isLeaf(i)) {
      if (tree.disk[i] != self) {
        occluder(tree.position[i], tree.normal[i], tree.area[i]);
        ++visited;
      }
      i = tree.skip[i];
      continue;
    }
    const glm::vec3 v = tree.position[i] - p;
    const float r = tree.radius[i];
    if (tree.coherence[i] >= o.minCoherence && r * r < o.lod * o.lod * glm::dot(v, v)) {
      occluder(tree.position[i], tree.normal[i], tree.area[i]);
      ++visited;
      i = tree.skip[i];
    } else {
      ++i;
    }
  }
  return visited;
}

template <typename F>
std::uint64_t forEachOccluder(const DiskSet& disks, const DiskTree& tree, std::size_t receiver,
                              const OcclusionOptions& o, F&& occluder) {
  if (!o.bruteForce) return traverse(tree, disks.position[receiver], std::int32_t(receiver), o, occluder);
  for (std::size_t d = 0; d < disks.size(); ++d) {
    if (d != receiver) occluder(disks.position[d], disks.normal[d], disks.area[d]);
  }
  return disks.size() - 1;
}

}  // namespace

OcclusionResult computeOcclusion(const DiskSet& disks, const DiskTree& tree, const HemisphereDirections& dirs,
                                 const OcclusionOptions& options) {
  const Stopwatch time;
  const std::size_t n = std::size_t(dirs.count);
  OcclusionResult result;
  result.visibility.assign(disks.size() * n, 1.0f);
  result.ao.assign(disks.size(), 1.0f);
  const SubCells cells = makeSubCells(dirs);
  constexpr std::size_t perCell = kSub * kSub;
  std::atomic<std::uint64_t> visited{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, disks.size(), 16), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<glm::vec3> subDir(cells.local.size()), cellDir(n);
    Accumulator acc{options.combine, {}};
    std::uint64_t localVisited = 0;
    for (std::size_t r = range.begin(); r < range.end(); ++r) {
      const glm::vec3 p = disks.position[r], normal = disks.normal[r];
      glm::vec3 t, b;
      tangentFrame(normal, t, b);
      for (std::size_t q = 0; q < subDir.size(); ++q) {
        const glm::vec3& l = cells.local[q];
        subDir[q] = l.x * t + l.y * b + l.z * normal;
      }
      for (std::size_t k = 0; k < n; ++k) {
        const glm::vec3& l = dirs.local[k];
        cellDir[k] = l.x * t + l.y * b + l.z * normal;
      }
      acc.reset(n);
      localVisited += forEachOccluder(disks, tree, r, options, [&](const glm::vec3& c, const glm::vec3& m, float a) {
        const kernel::DiskView view = kernel::viewDisk(p, normal, c, m, a);
        if (!view.visible) return;
        for (std::size_t k = 0; k < n; ++k) {
          // Most occluders are small and touch one or two cells: skip the rest cheaply.
          if (glm::dot(view.direction, cellDir[k]) <= std::cos(std::min(view.capRadius + cells.cellBound[k], kernel::kPi))) {
            continue;
          }
          float o = 0.0f;
          for (std::size_t q = k * perCell; q < (k + 1) * perCell; ++q) {
            o += kernel::coverage(view, subDir[q], cells.radius[q], cells.omega[q]);
          }
          if (o > 0.0f) acc.add(k, o / float(perCell));
        }
      });
      float sum = 0.0f;
      for (std::size_t k = 0; k < n; ++k) {
        const float v = acc.visibility(k);
        result.visibility[r * n + k] = v;
        sum += v;
      }
      result.ao[r] = sum / float(n);
    }
    visited += localVisited;
  });
  result.nodesVisited = visited;
  result.milliseconds = time.milliseconds();
  return result;
}

float coneQueryRadius(float angularRadius) { return std::max(angularRadius, 0.25f * kernel::kPi / 180.0f); }

std::vector<float> coneVisibility(const DiskSet& disks, const DiskTree& tree, const std::vector<glm::vec3>& axes,
                                  float angularRadius, const OcclusionOptions& options) {
  return coneVisibility(disks, tree, axes, std::vector<float>(disks.size(), angularRadius), options);
}

std::vector<float> coneVisibility(const DiskSet& disks, const DiskTree& tree, const std::vector<glm::vec3>& axes,
                                  const std::vector<float>& angularRadii, const OcclusionOptions& options) {
  std::vector<float> visibility(disks.size(), 1.0f);
  tbb::parallel_for(std::size_t(0), disks.size(), [&](std::size_t r) {
    const glm::vec3 p = disks.position[r], normal = disks.normal[r];
    // 4 pi sin^2(a / 2), not 2 pi (1 - cos a): the latter keeps one digit for a ray's cone.
    const float radius = coneQueryRadius(angularRadii[r]), omega = kernel::capSolidAngle(radius);
    Accumulator acc{options.combine, {}};
    acc.reset(1);
    forEachOccluder(disks, tree, r, options, [&](const glm::vec3& c, const glm::vec3& m, float a) {
      const kernel::DiskView view = kernel::viewDisk(p, normal, c, m, a);
      if (view.visible) acc.add(0, kernel::coverage(view, axes[r], radius, omega));
    });
    visibility[r] = acc.visibility(0);
  });
  return visibility;
}

}  // namespace envlight
