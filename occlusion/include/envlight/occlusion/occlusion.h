// Anisotropic occlusion on the CPU (paper, sec. 3): for every receiver, the visibility
// V_k = 1 - O_k of each of the n hemisphere cells, from the disk tree or from every disk
// (brute force). The reference the GPU path must equal.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/occlusion/directions.h"
#include "envlight/occlusion/disk_regions.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/disks.h"

namespace envlight {

// How the coverages of several occluders of one cell combine (docs/design.md, "Combining
// occluders": summing double-counts overlap).
enum class CombineMode {
  Multiplicative,  // V = prod (1 - O_i): occluders independent
  SumClamp,        // V = max(0, 1 - sum O_i): the paper's and Bunnell's first pass
  Exponential,     // V = exp(-sum O_i): a random medium of occluders
  // Bunnell 2005 (GPU Gems 2, ch. 14), two passes: the first sums (SumClamp) and gives
  // each disk its AO; the second sums each occluder's coverage weighted by that
  // occluder's own first-pass AO (a node: the area-weighted mean of its disks',
  // nodeMeanOfDisks), V = max(0, 1 - sum AO_i O_i). An occluder that is itself occluded
  // mostly lies behind what occludes it, so this undoes much of the double counting of
  // overlap. The per-light cone queries take it as SumClamp (one pass).
  Bunnell,
  // Sum-and-clamp per side, the larger side: the occluders facing the receiver
  // (m . (p - c) >= 0) and those facing away are summed apart, V = max(0, 1 - max(S_front,
  // S_back)). A ray from a receiver outside a closed surface crosses it as often facing
  // as facing away, so the two sides of a closed object cover the same directions:
  // SumClamp counts it twice, one side counts it once, and exactly where that side's
  // pieces tile without overlapping -- the pieces of one surface, which Multiplicative
  // leaves about 1/e open. An open sheet is seen from one side only. Still off where
  // two closed objects stack behind each other in one cell (the sum counts both).
  Sides,
};

// "multiply" | "sum" | "exp" | "bunnell" | "sides"; throws Error(Usage, "--combine").
CombineMode parseCombineMode(const std::string& name);
std::string combineModeName(CombineMode mode);

// How much of a hemisphere cell an occluder's cap covers (kernel.h, step 3).
enum class CoverageKernel {
  // Sub-directions that saturate (sub_directions.h, union_kernel.h): each cell as ~16
  // sub-directions that occluders mark, a cap per far occluder spread by the conserving
  // profile of union_coverage.glsl and the near field's mesh pieces rasterised exactly;
  // a sub-direction's coverage saturates at 1, so overlapping surfaces count once.
  // The combine (Sides or SumClamp) applies per sub-direction.
  Union,
  SubCells,  // the cell as 5 x 5 sub-caps, 25 cap intersections: exact for large occluders, costly
  Cap,       // the cell as ONE cap of its solid angle: one cap intersection per touched cell
  Adaptive,  // Cap for occluders whose cap is no larger than the cell's (most of them: far or
             // small), SubCells for the large near ones, where a cap misjudges the cell's shape
};

// The solid angle an occluding disk subtends (kernel.h, step 1).
enum class SolidAngleModel {
  Disk,     // derived in kernel.h: the on-axis disk by its projected radius, plus the sub-disk
  Bunnell,  // Bunnell 2005's element form factor, for comparison (kernel::viewDisk's `bunnell`)
};
// "disk" | "bunnell"; throws Error(Usage, "--solid-angle").
SolidAngleModel parseSolidAngleModel(const std::string& name);
std::string solidAngleModelName(SolidAngleModel model);

// "union" | "subcells" | "cap" | "adaptive"; throws Error(Usage, "--kernel").
CoverageKernel parseCoverageKernel(const std::string& name);
std::string coverageKernelName(CoverageKernel kernel);

struct OcclusionOptions {
  // A tree node stands for its subtree when its bounding radius is below `lod` times its
  // distance (radius / distance < lod); 0 opens every node (equals brute force).
  float lod = 0.25f;
  // Nodes whose normals cancel (coherence below this: a two-sided sheet, a thin fin) are
  // opened whatever their distance.
  float minCoherence = 0.5f;
  // Sides: against Embree, the most accurate on the paper's scenes (docs/results.md, "AO
  // and shading against the ray reference"), and exact for one occluder from either side
  // (combine_test.cpp).
  CombineMode combine = CombineMode::Sides;
  // SubCells: with the sides combine, which no longer hides one cap per cell's error
  // at the cells' rims under the product's, it is 2-3x more accurate than Adaptive on
  // the torus, shapes and the bunny at 2-3x the cost, and with lod 0.25 on the measured
  // front of all three (docs/results/report.md); Adaptive and Cap serve the cheap end.
  // Union: against Embree it is 2-3x more accurate than the sub-cell kernel on overlapping,
  // scanned meshes at under half its cost (docs/results.md), CPU and GPU alike.
  CoverageKernel kernel = CoverageKernel::Union;
  bool bruteForce = false;  // every disk against every receiver, no tree
  // Disk: measured against Bunnell's form factor on the ray reference
  // (docs/results.md, "Bunnell's form factor").
  SolidAngleModel solidAngle = SolidAngleModel::Disk;
  // (near_field.h) Leaf occluders within nearFieldRadii of their own radii are measured
  // from the exact solid angle of the mesh piece they stand for (disk_regions.h) instead
  // of the disk's cap. Needs the DiskRegions argument of computeOcclusion /
  // coneVisibility / GpuOcclusion::compute, so it is off here, for bare disks; the paths
  // that have the mesh and build the regions themselves (MeshShadingOptions,
  // GpuFrameOptions: every command and the viewer) turn it on by default.
  // occlusion.comp.glsl follows near_field.h line for line.
  bool exactNearField = false;
  // 8 for the union kernel. Against Embree at 1024 rays (AO MAE / p95): the Wuson scan
  // 0.0249 / 0.073 at 4, 0.0207 / 0.052 at 6, 0.0195 / 0.040 at 8; the spider 0.0195 /
  // 0.054, 0.0140 / 0.043, 0.0120 / 0.038; at 8 the frame costs 15 % more than at 6
  // (docs/results.md). The sub-cell kernel was measured at 4.
  float nearFieldRadii = 8.0f;
};

struct OcclusionResult {
  std::vector<float> visibility;  // receivers x dirs.count, 1 = open
  std::vector<float> ao;  // per receiver: mean of its visibilities (cells have equal weight)
  std::uint64_t nodesVisited = 0;  // occluders evaluated, over all receivers
  // The profile of the kernel's cost, over all receivers (CPU only): cells an occluder
  // touched past the cull, and of those the ones measured on the 25 sub-cells.
  std::uint64_t cellsTouched = 0, subCellCells = 0;
  std::uint64_t quadsRasterised = 0;  // the union kernel's near-field mesh pieces
  double milliseconds = 0.0;
};

// Receivers are disks of `disks` (their positions and normals); each ignores its own disk.
// `regions` (of the same disks) is required when options.exactNearField is set, and
// ignored otherwise: Error(Usage, "--near-field") when it is missing or of another size.
OcclusionResult computeOcclusion(const DiskSet& disks, const DiskTree& tree,
                                 const HemisphereDirections& dirs, const OcclusionOptions& options,
                                 const DiskRegions* regions = nullptr);

// Per node of `tree`, the area-weighted mean of `perDisk` over its subtree's disks, merged
// child by child as refit merges positions (leaves copy their disk; inner nodes
// wa a + (1 - wa) b, wa = area_a / (area_a + area_b)); the GPU's node_ao.comp.glsl does
// the same in the same order.
std::vector<float> nodeMeanOfDisks(const DiskTree& tree, const std::vector<float>& perDisk);

// Visibility of one cone (unit axis, angular radius; 0 = a ray, given 0.25 degree) from
// every receiver disk, through the same tree and kernel: the per-light shadow query.
std::vector<float> coneVisibility(const DiskSet& disks, const DiskTree& tree,
                                  const std::vector<glm::vec3>& axes, float angularRadius,
                                  const OcclusionOptions& options,
                                  const DiskRegions* regions = nullptr);
// The same with a radius per receiver (a positioned sphere light subtends a different
// cap from each receiver).
std::vector<float> coneVisibility(const DiskSet& disks, const DiskTree& tree,
                                  const std::vector<glm::vec3>& axes,
                                  const std::vector<float>& angularRadii,
                                  const OcclusionOptions& options,
                                  const DiskRegions* regions = nullptr);

// The cone a light query uses for a cap of `angularRadius`: at least 0.25 degrees (a
// ray), and its solid angle in the half-angle form that stays accurate for tiny cones
// (occlusion.comp.glsl uses the same).
float coneQueryRadius(float angularRadius);

}  // namespace envlight
