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
// receivers lifted by receiverLift and seeing their own piece, leaves as wide as
// leafRadius, auto tree). room is
// scenes.h's makeRoom: creases everywhere (AO 0.057 / 0.26 before receivers saw their own
// piece). sydney is meshes/sydney.md2 at frame 0. spider and wuson are Debian's
// assimp-testmodels (OBJ/spider.obj, PLY/Wuson.ply), scans with thin, overlapping parts;
// before the lift Wuson read 0.02236 / 0.05259 (its vertices that lie on another part's
// triangles). regr01 is assimp-testmodels' OBJ/regr01.obj, a hard-surface model: 0.0403 /
// 0.209 before leaves were as wide as their pieces reach. The sub-cell kernel this replaced read
// 0.0163 / 0.0490 (shapes), 0.0323 / 0.0999 (sydney). Measured again against the
// reference that no longer lets rays through the walls beside a concave corner
// (ray_reference.h's kRayStartShare): room 0.00833 -> 0.00731, sydney 0.01088 -> 0.01003,
// Wuson 0.01604 -> 0.01557, regr01 0.01216 -> 0.01032; the others as before. teapots,
// duck, faerie (MD2/faerie.md2, frame 0), epileptic (X/BCN_Epileptic.X) and suzanne
// (BLEND/Suzanne_248.blend) are assimp-testmodels too, meshes the defaults were never
// measured on before they were chosen.
inline constexpr AccuracyFigure kFigures[] = {
    {"torus", 0.00442, 0.01940},   // 1320 receivers
    {"shapes", 0.01016, 0.02981},  // 1939 receivers
    {"room", 0.00732, 0.01792},    // 1257 receivers
    {"bunny", 0.00710, 0.02355},   // 1839 receivers
    {"sydney", 0.01003, 0.03125},  // 342 receivers
    {"spider", 0.01155, 0.03983},  // 722 receivers
    {"wuson", 0.01557, 0.03816},   // 2117 receivers
    {"regr01", 0.01032, 0.02734},  // 1271 receivers
    // Measured 2026-12-18, the first time these meshes were run, with no setting changed.
    {"teapots", 0.01232, 0.03819},    // 1587 receivers
    {"duck", 0.00701, 0.02302},       // 2108 receivers
    {"faerie", 0.01235, 0.03898},     // 366 receivers
    {"epileptic", 0.01093, 0.03175},  // 2632 receivers
    {"suzanne", 0.00995, 0.03033},    // 1980 receivers
};

inline constexpr double boundOf(double measured) {
  const double margin = measured * kMargin;
  return measured + (margin > kMinMargin ? margin : kMinMargin);
}

}  // namespace envlight::test
