#include "envlight/occlusion/occlusion.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>

#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/kernel.h"
#include "envlight/occlusion/near_field.h"
#include "envlight/occlusion/sub_cells.h"
#include "tree_traversal.h"
#include "union_occlusion.h"

namespace envlight {

CombineMode parseCombineMode(const std::string& name) {
  if (name == "multiply") return CombineMode::Multiplicative;
  if (name == "sum") return CombineMode::SumClamp;
  if (name == "exp") return CombineMode::Exponential;
  if (name == "bunnell") return CombineMode::Bunnell;
  if (name == "sides") return CombineMode::Sides;
  throwUsageError("--combine",
                  "unknown combine mode '" + name + "' (multiply, sum, exp, bunnell, sides)");
}

std::string combineModeName(CombineMode mode) {
  switch (mode) {
    case CombineMode::Multiplicative:
      return "multiply";
    case CombineMode::SumClamp:
      return "sum";
    case CombineMode::Exponential:
      return "exp";
    case CombineMode::Bunnell:
      return "bunnell";
    case CombineMode::Sides:
      return "sides";
  }
  return "?";
}

SolidAngleModel parseSolidAngleModel(const std::string& name) {
  if (name == "disk") return SolidAngleModel::Disk;
  if (name == "bunnell") return SolidAngleModel::Bunnell;
  throwUsageError("--solid-angle", "unknown solid-angle model '" + name + "' (disk, bunnell)");
}

std::string solidAngleModelName(SolidAngleModel model) {
  return model == SolidAngleModel::Bunnell ? "bunnell" : "disk";
}

CoverageKernel parseCoverageKernel(const std::string& name) {
  if (name == "union") return CoverageKernel::Union;
  if (name == "subcells") return CoverageKernel::SubCells;
  if (name == "cap") return CoverageKernel::Cap;
  if (name == "adaptive") return CoverageKernel::Adaptive;
  throwUsageError("--kernel",
                  "unknown coverage kernel '" + name + "' (union, subcells, cap, adaptive)");
}

std::string coverageKernelName(CoverageKernel kernel) {
  switch (kernel) {
    case CoverageKernel::Union:
      return "union";
    case CoverageKernel::SubCells:
      return "subcells";
    case CoverageKernel::Cap:
      return "cap";
    case CoverageKernel::Adaptive:
      return "adaptive";
  }
  return "?";
}

namespace {

// Accumulates coverage per cell: for Multiplicative the running product of (1 - O),
// otherwise the running sum of O; for Sides one sum for the occluders facing the receiver
// (`value`) and one for those facing away (`back`).
struct Accumulator {
  CombineMode mode;
  std::vector<float> value, back;
  void reset(std::size_t n) {
    value.assign(n, mode == CombineMode::Multiplicative ? 1.0f : 0.0f);
    back.assign(mode == CombineMode::Sides ? n : 0, 0.0f);
  }
  void add(std::size_t k, float o, bool facing) {
    if (mode == CombineMode::Multiplicative)
      value[k] *= 1.0f - o;
    else if (mode == CombineMode::Sides && !facing)
      back[k] += o;
    else
      value[k] += o;
  }
  float visibility(std::size_t k) const {
    switch (mode) {
      case CombineMode::Multiplicative:
        return value[k];
      case CombineMode::SumClamp:
      case CombineMode::Bunnell:
        return std::max(0.0f, 1.0f - value[k]);
      case CombineMode::Exponential:
        return std::exp(-value[k]);
      case CombineMode::Sides:
        return std::max(0.0f, 1.0f - std::max(value[k], back[k]));
    }
    return 1.0f;
  }
};

// Whether an occluder at c with normal m shows the receiver at p its front (Sides).
bool facesReceiver(const glm::vec3& p, const glm::vec3& c, const glm::vec3& m) {
  return glm::dot(m, p - c) >= 0.0f;
}

// The view of one occluder: kernel.h's disk (or Bunnell's form factor), or near_field.h's
// exact piece of mesh for a leaf when the near field is on (regions non-null).
kernel::DiskView viewOccluder(const glm::vec3& p, const glm::vec3& n, const glm::vec3& c,
                              const glm::vec3& m, float a, std::int32_t disk, const DiskSet& disks,
                              const DiskRegions* regions, const OcclusionOptions& o) {
  const bool bunnell = o.solidAngle == SolidAngleModel::Bunnell;
  if (regions && disk >= 0) {
    return near_field::viewDiskNearField(p, n, disks, *regions, std::size_t(disk), o.nearFieldRadii,
                                         bunnell);
  }
  return kernel::viewDisk(p, n, c, m, a, bunnell);
}

// The regions to use: null unless options.exactNearField, which requires them.
const DiskRegions* nearFieldRegions(const DiskSet& disks, const OcclusionOptions& options,
                                    const DiskRegions* regions) {
  if (!options.exactNearField) return nullptr;
  if (!regions || regions->size() != disks.size()) {
    throwUsageError(
        "--near-field",
        "the exact near field needs the disks' regions (buildDiskRegions) of the same disks");
  }
  if (!(options.nearFieldRadii >= 1.0f))
    throwUsageError("--near-field", "the near-field reach must be at least 1 disk radius");
  return regions;
}

// One traversal per receiver; with weights, each occluder's coverage is scaled by its own
// (Bunnell's second pass).
OcclusionResult occlusionPass(const DiskSet& disks, const DiskTree& tree,
                              const HemisphereDirections& dirs, const OcclusionOptions& options,
                              const std::vector<float>* nodeWeight,
                              const std::vector<float>* diskWeight, const DiskRegions* regions) {
  const std::size_t n = std::size_t(dirs.count);
  OcclusionResult result;
  result.visibility.assign(disks.size() * n, 1.0f);
  result.ao.assign(disks.size(), 1.0f);
  const SubCells cells = makeSubCells(dirs);
  constexpr std::size_t perCell = kSub * kSub;
  std::atomic<std::uint64_t> visited{0}, touched{0}, subCellCells{0};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, disks.size(), 16),
      [&](const tbb::blocked_range<std::size_t>& range) {
        Accumulator acc{options.combine, {}, {}};
        std::uint64_t localVisited = 0, localTouched = 0, localSub = 0;
        for (std::size_t r = range.begin(); r < range.end(); ++r) {
          const glm::vec3 p = disks.position[r], normal = disks.normal[r];
          glm::vec3 t, b;
          tangentFrame(normal, t, b);
          acc.reset(n);
          localVisited += detail::forEachOccluder(
              disks, tree, r, options, nodeWeight, diskWeight,
              [&](const glm::vec3& c, const glm::vec3& m, float a, float w, std::int32_t disk) {
                kernel::DiskView view =
                    viewOccluder(p, normal, c, m, a, disk, disks, regions, options);
                if (!view.visible) return;
                const bool facing = facesReceiver(p, c, m);
                // The occluder's direction into the receiver's tangent frame, once: the cells and
                // sub-cells are then used as tabulated (no per-cell rotation; the GPU's profile).
                view.direction = glm::vec3(glm::dot(view.direction, t), glm::dot(view.direction, b),
                                           glm::dot(view.direction, normal));
                // One trig pair per occluder for the cull below (it was a cos per cell).
                const float ca = std::cos(view.capRadius), sa = std::sin(view.capRadius);
                for (std::size_t k = 0; k < n; ++k) {
                  // Most occluders are small and touch one or two cells: skip the rest cheaply.
                  if (glm::dot(view.direction, dirs.local[k]) <=
                      kernel::touchCosine(view.capRadius, ca, sa, cells.cellBound[k],
                                          cells.cosBound[k], cells.sinBound[k])) {
                    continue;
                  }
                  const float g = kernel::angleBetween(view.direction, dirs.local[k]);
                  ++localTouched;
                  float o = 0.0f;
                  if (options.kernel == CoverageKernel::Cap ||
                      (options.kernel == CoverageKernel::Adaptive &&
                       view.capRadius <= cells.cellRadius[k])) {
                    o = std::min(1.0f,
                                 kernel::capIntersection(view.capRadius, cells.cellRadius[k], g) /
                                     cells.cellOmega[k]);
                  } else if (g + cells.cellBound[k] <= view.capRadius) {
                    o = 1.0f;  // every sub-cap lies inside the occluder's cap
                  } else {
                    ++localSub;
                    for (std::size_t q = k * perCell; q < (k + 1) * perCell; ++q) {
                      o += kernel::coverage(view, cells.local[q], cells.radius[q], cells.omega[q]);
                    }
                    o /= float(perCell);
                  }
                  if (o > 0.0f) acc.add(k, w * o, facing);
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
        touched += localTouched;
        subCellCells += localSub;
      });
  result.nodesVisited = visited;
  result.cellsTouched = touched;
  result.subCellCells = subCellCells;
  return result;
}

}  // namespace

std::vector<float> nodeMeanOfDisks(const DiskTree& tree, const std::vector<float>& perDisk) {
  std::vector<float> value(tree.nodeCount(), 0.0f);
  // Pre-order: children follow their parent, so a reverse sweep sees them first.
  for (std::size_t i = tree.nodeCount(); i-- > 0;) {
    if (tree.isLeaf(i)) {
      value[i] = perDisk[std::size_t(tree.disk[i])];
      continue;
    }
    const std::size_t a = i + 1, b = tree.secondChild[i];
    const float area = tree.area[a] + tree.area[b];
    const float wa = area > 0.0f ? tree.area[a] / area : 0.5f, wb = 1.0f - wa;
    value[i] = wa * value[a] + wb * value[b];
  }
  return value;
}

OcclusionResult computeOcclusion(const DiskSet& disks, const DiskTree& tree,
                                 const HemisphereDirections& dirs, const OcclusionOptions& options,
                                 const DiskRegions* regionsIn) {
  const Stopwatch time;
  const DiskRegions* regions = nearFieldRegions(disks, options, regionsIn);
  OcclusionResult result;
  if (options.kernel == CoverageKernel::Union) {
    result = detail::unionOcclusion(disks, tree, dirs, options, regions);
  } else if (options.combine != CombineMode::Bunnell) {
    result = occlusionPass(disks, tree, dirs, options, nullptr, nullptr, regions);
  } else {
    OcclusionOptions first = options;
    first.combine = CombineMode::SumClamp;
    const OcclusionResult pass1 =
        occlusionPass(disks, tree, dirs, first, nullptr, nullptr, regions);
    const std::vector<float> nodeAo = nodeMeanOfDisks(tree, pass1.ao);
    result = occlusionPass(disks, tree, dirs, options, &nodeAo, &pass1.ao, regions);
    result.nodesVisited += pass1.nodesVisited;
    result.cellsTouched += pass1.cellsTouched;
    result.subCellCells += pass1.subCellCells;
  }
  result.milliseconds = time.milliseconds();
  return result;
}

float coneQueryRadius(float angularRadius) {
  return std::max(angularRadius, 0.25f * kernel::kPi / 180.0f);
}

std::vector<float> coneVisibility(const DiskSet& disks, const DiskTree& tree,
                                  const std::vector<glm::vec3>& axes, float angularRadius,
                                  const OcclusionOptions& options, const DiskRegions* regions) {
  return coneVisibility(disks, tree, axes, std::vector<float>(disks.size(), angularRadius), options,
                        regions);
}

std::vector<float> coneVisibility(const DiskSet& disks, const DiskTree& tree,
                                  const std::vector<glm::vec3>& axes,
                                  const std::vector<float>& angularRadii,
                                  const OcclusionOptions& options, const DiskRegions* regionsIn) {
  const DiskRegions* regions = nearFieldRegions(disks, options, regionsIn);
  if (options.kernel == CoverageKernel::Union) {
    return detail::unionConeVisibility(disks, tree, axes, angularRadii, options, regions);
  }
  std::vector<float> visibility(disks.size(), 1.0f);
  tbb::parallel_for(std::size_t(0), disks.size(), [&](std::size_t r) {
    const glm::vec3 p = disks.position[r], normal = disks.normal[r];
    // 4 pi sin^2(a / 2), not 2 pi (1 - cos a): the latter keeps one digit for a ray's cone.
    const float radius = coneQueryRadius(angularRadii[r]), omega = kernel::capSolidAngle(radius);
    Accumulator acc{options.combine, {}, {}};
    acc.reset(1);
    detail::forEachOccluder(
        disks, tree, r, options, nullptr, nullptr,
        [&](const glm::vec3& c, const glm::vec3& m, float a, float, std::int32_t disk) {
          const kernel::DiskView view =
              viewOccluder(p, normal, c, m, a, disk, disks, regions, options);
          if (view.visible)
            acc.add(0, kernel::coverage(view, axes[r], radius, omega), facesReceiver(p, c, m));
        });
    visibility[r] = acc.visibility(0);
  });
  return visibility;
}

}  // namespace envlight
