// The accuracy guards of `ctest -L accuracy` in one place: per scene, the AO error of the
// library's default CPU disk tree (MeshShadingOptions{}) against the Embree reference
// (ray_reference.h), as measured, and the bound a regression must not pass.
//
// The reference is 16 cells x 16 stratified rays (256 per vertex, seed 1), as
// `envlight bench` measures the tree's `error`. Its own noise is part of each figure:
// against 1024 rays per vertex the 256-ray reference itself reads a mean abs AO error of
// 0.0037 (torus) to 0.0061 (sydney), p95 0.015-0.019 (the `embree` `rays=256` rows of
// docs/results/results.csv), so a figure is the tree's error plus up to that much. 256
// rays per vertex cost well under a second per scene, so the test uses no fewer.
//
// Each bound is the measured figure plus kMargin of it (and at least kMinMargin), room for
// rounding across compilers and thread counts, not for a worse kernel. A kernel that
// changes the figures changes them here: measure (`ctest -L accuracy -V` prints them),
// then write the new figures and bounds, lower where the kernel is better.
#pragma once

namespace envlight::test {

struct AccuracyFigure {
  const char* scene;
  double maeMeasured;  // mean over vertices of |AO - AO_ref|
  double p95Measured;  // its 95th percentile
};

inline constexpr double kMargin = 0.10;       // 10 % of the figure
inline constexpr double kMinMargin = 0.0005;  // absolute, for the smallest figures

// Measured 2026-12-17 on the defaults (lod 0.25, 16 directions, the union kernel, sides,
// the near field's mesh pieces within 8 disk radii, cellOccluded's blend from 0.5,
// receivers lifted by receiverLift and seeing their own piece, auto tree). room is
// scenes.h's makeRoom: creases everywhere (AO 0.057 / 0.26 before receivers saw their own
// piece). sydney is meshes/sydney.md2 at frame 0. spider and wuson are Debian's
// assimp-testmodels (OBJ/spider.obj, PLY/Wuson.ply), scans with thin, overlapping parts;
// before the lift Wuson read 0.02236 / 0.05259 (its vertices that lie on another part's
// triangles). The sub-cell kernel this replaced read 0.0163 / 0.0490 (shapes), 0.0323 /
// 0.0999 (sydney).
inline constexpr AccuracyFigure kFigures[] = {
    {"torus", 0.00452, 0.01974},   // 1320 receivers
    {"shapes", 0.01026, 0.02967},  // 1939 receivers
    {"room", 0.00831, 0.01836},    // 1272 receivers
    {"bunny", 0.00710, 0.02353},   // 1839 receivers
    {"sydney", 0.01269, 0.03862},  // 342 receivers
    {"spider", 0.01579, 0.05246},  // 722 receivers
    {"wuson", 0.01671, 0.04185},   // 2117 receivers
};

inline constexpr double boundOf(double measured) {
  const double margin = measured * kMargin;
  return measured + (margin > kMinMargin ? margin : kMinMargin);
}

}  // namespace envlight::test
