// report.md, occlusion section: per scene the disk-cpu front, its knee, the defaults on or
// off it, the kernels and combine modes at the default lod and dirs, and the tree against
// Embree at equal or lower error -- all from findings.h and front.h, which tests/bench checks.
#include <algorithm>

#include "findings.h"
#include "report.h"
#include "report_util.h"

namespace envlight::bench {

namespace {

using report::f;
using report::select;

constexpr std::size_t kNone = kNoRow;

std::string describe(const BenchRow& r) {
  return "`" + r.params + "` (" + f(r.ms, "%.1f") + " ms, error " + f(r.errorRef1024) + ")";
}

std::string defaultsText(const DiskDefaults& d) {
  return "lod " + f(d.lod, "%g") + ", " + std::to_string(d.dirs) + " directions, kernel " +
         d.kernel + ", combine " + d.combine + ", near field " + d.nearField;
}

void sceneSection(std::string& md, const std::vector<BenchRow>& rows, const std::string& scene,
                  const SceneFindings& s, const DiskDefaults& defaults) {
  md += "### " + scene + " (" +
        std::to_string(rows[select(rows, "occlusion", scene).front()].vertices) +
        " vertices)\n\nThe disk-cpu front (" + std::to_string(s.front.size()) + " of " +
        std::to_string(s.cpu.size()) + " configurations" +
        (s.unmeasured ? "; " + std::to_string(s.unmeasured) + " without an error left off" : "") +
        "):\n\n| params | ms | error_ref1024 | error (vs 256) | p95 | nodes per receiver | |\n"
        "|---|---|---|---|---|---|---|\n";
  for (std::size_t i : s.front) {
    const BenchRow& r = rows[i];
    const std::string mark = std::string(i == s.knee ? "**knee**" : "") +
                             (i == s.knee && i == s.def ? ", " : "") +
                             (i == s.def ? "**defaults**" : "");
    md += "| " + r.params + " | " + f(r.ms, "%.1f") + " | " + f(r.errorRef1024) + " | " +
          f(r.error) + " | " + f(r.errorP95) + " | " + f(r.nodesPerReceiver, "%.0f") + " | " +
          mark + " |\n";
  }
  if (s.knee != kNone) md += "\nKnee: " + describe(rows[s.knee]) + ".";
  if (s.def == kNone) {
    md += " Defaults (" + defaultsText(defaults) + "): not measured on this scene.\n\n";
  } else {
    md += " Defaults: " + describe(rows[s.def]) +
          (s.defOnFront
               ? std::string(" -- **on the front**")
               : " -- **not on the front**" +
                     (s.beatenBy != kNone ? std::string(": beaten by ") + describe(rows[s.beatenBy])
                                          : std::string())) +
          ".\n\n";
  }
  // Kernels and combine modes where the sweep varies them: at the default lod and dirs.
  std::vector<std::size_t> axis;
  for (std::size_t i : s.cpu) {
    const BenchRow& r = rows[i];
    DiskDefaults same = defaults;
    same.kernel = paramValue(r, "kernel");
    same.combine = paramValue(r, "combine");
    same.nearField = nearFieldOf(r);
    if (isDefaultRow(r, same, paramValue(r, "tree"))) axis.push_back(i);
  }
  if (axis.size() > 1) {
    md += "Kernels and combine modes at lod " + f(defaults.lod, "%g") + ", " +
          std::to_string(defaults.dirs) +
          " directions (disk-cpu):\n\n| tree | kernel | combine | ms | error_ref1024 | p95 | on "
          "the front |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t i : axis) {
      const BenchRow& r = rows[i];
      const bool on = std::find(s.front.begin(), s.front.end(), i) != s.front.end();
      md += "| " + paramValue(r, "tree") + " | " + paramValue(r, "kernel") + " | " +
            paramValue(r, "combine") + " | " + f(r.ms, "%.1f") + " | " + f(r.errorRef1024) + " | " +
            f(r.errorP95) + " | " + (on ? "yes" : "no") + " |\n";
    }
    md += "\n";
  }
  md +=
      "Tree (disk-cpu, disk-gpu) against Embree: for each Embree configuration the cheapest tree "
      "configuration of "
      "equal or lower error:\n\n| embree | ms | error_ref1024 | tree | tree ms | tree "
      "error_ref1024 | speed-up |\n"
      "|---|---|---|---|---|---|---|\n";
  int fast = 0;
  for (const SpeedMatch& m : s.matches) {
    const BenchRow& e = rows[m.embree];
    md += "| " + e.params + " | " + f(e.ms, "%.1f") + " | " + f(e.errorRef1024) + " | ";
    if (m.tree) {
      const BenchRow& t = rows[*m.tree];
      md += t.method + " " + t.params + " | " + f(t.ms, "%.1f") + " | " + f(t.errorRef1024) +
            " | " + f(m.speedup, "%.2f") + "x |\n";
      fast += m.speedup >= 5.0;
    } else {
      md += "none as accurate | | | |\n";
    }
  }
  md += "\n";
  if (!s.best) {
    md +=
        "**No tree configuration is as accurate as any swept Embree configuration here**: not >= "
        "5x.\n\n";
  } else {
    md += std::string(fast ? "**>= 5x at equal or lower error**"
                           : "**Not >= 5x at equal or lower error**") +
          " (against " + std::to_string(fast) + " of " + std::to_string(s.matches.size()) +
          " Embree configurations); best " + f(s.best->speedup, "%.2f") +
          "x: " + rows[*s.best->tree].method + " " + describe(rows[*s.best->tree]) +
          " against embree " + describe(rows[s.best->embree]) + ".\n\n";
  }
}

}  // namespace

void occlusionSection(std::string& md, const std::vector<BenchRow>& rows,
                      const DiskDefaults& defaults) {
  const std::vector<std::string> scenes = report::scenesOf(rows, "occlusion");
  if (scenes.empty()) return;
  md +=
      "## Occlusion: AO error against ms per frame\n\n"
      "Metric: `error` = mean over the welded vertices (disks) of |AO - AO_ref|, `error_p95` its "
      "95th percentile. "
      "For the disk tree AO_ref is Embree at 256 rays per vertex (16 cells x 16 stratified rays, "
      "seed 1: the "
      "ground truth of the brief). For Embree itself AO_ref is Embree at 1024 rays per vertex (16 "
      "cells x 64 rays) "
      "with a different seed (2), since Embree at 256 rays against itself would read 0. "
      "`error_ref1024` is every "
      "method against that same 1024-ray reference; **every front, knee and comparison below uses "
      "it**, so all "
      "methods are judged by one yardstick. Embree with R rays per vertex uses min(R, 16) cells of "
      "R / cells rays "
      "(AO is the cell mean, cosine weighted either way). `ms` per frame, the fastest of the "
      "repeats: for the disk tree the disks of "
      "the pose, the tree refit (topology built once) and the traversal; for Embree the BVH build "
      "and the rays. "
      "`disk-gpu` is the OpenGL compute pass (`GpuOcclusion`, what shadeMesh's Gpu backend runs) "
      "with its "
      "program compiled once outside the timing; ms includes upload and read-back. `kernel=` names "
      "the coverage "
      "kernel (`CoverageKernel`: adaptive, subcells, cap).\n\n"
      "How the conclusions are drawn (`bench/sweep/front.h` and `findings.h`, checked by "
      "`tests/bench`; the "
      "same fronts and knees are written to `fronts.csv`, which `bench/bench_charts.py` draws):\n\n"
      "- **Front**: the disk-cpu configurations no other beats in both ms and error (<= in both, < "
      "in one; of "
      "exact ties the first row).\n"
      "- **Knee**: the front point closest to the utopia point (the front's least ms and least "
      "error) once "
      "log10 ms and log10 error are each scaled to [0, 1] over the front's range -- the best "
      "balance of the "
      "two, independent of units and of how many decades each spans.\n"
      "- **Defaults**: the library's, read from `MeshShadingOptions{}` at build time: " +
      defaultsText(defaults) +
      "; tree `auto` (`chooseTreeKind`: the uv tree unless the scene's UVs are unusable or its uv "
      "tree is over "
      "twice as loose as the spatial tree; the brute-force rows name the tree it chose).\n"
      "- **Tree vs Embree at equal or lower error**: for each Embree configuration, the cheapest "
      "tree "
      "configuration (disk-cpu or disk-gpu) whose error is equal or lower; speed-up = Embree ms / "
      "tree ms. The "
      "target is >= 5x on at least one scene.\n\n";
  std::vector<SceneFindings> all;
  for (const std::string& scene : scenes) all.push_back(findings(rows, scene, defaults));
  md +=
      "### Summary\n\n| scene | knee (disk-cpu) | knee ms | knee error | defaults ms | defaults "
      "error | defaults on "
      "the front | best tree speed-up at equal or lower error "
      "|\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const SceneFindings& s = all[k];
    const BenchRow* knee = s.knee == kNone ? nullptr : &rows[s.knee];
    const BenchRow* def = s.def == kNone ? nullptr : &rows[s.def];
    md += "| " + scenes[k] + " | " + (knee ? knee->params : "-") + " | " +
          (knee ? f(knee->ms, "%.1f") : "-") + " | " + (knee ? f(knee->errorRef1024) : "-") +
          " | " + (def ? f(def->ms, "%.1f") : "-") + " | " + (def ? f(def->errorRef1024) : "-") +
          " | " + (def ? (s.defOnFront ? "yes" : "no") : "not measured") + " | " +
          (s.best ? f(s.best->speedup, "%.2f") + "x (embree " + rows[s.best->embree].params + ")"
                  : std::string("none: no tree row as accurate as Embree")) +
          " |\n";
  }
  // The target's verdict over the scenes, in one line.
  std::string met;
  std::size_t bestScene = kNone;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    if (!all[k].best) continue;
    if (all[k].best->speedup >= 5.0) met += (met.empty() ? "" : ", ") + scenes[k];
    if (bestScene == kNone || all[k].best->speedup > all[bestScene].best->speedup) bestScene = k;
  }
  md +=
      "\n**5x target (the tree >= 5x faster than Embree at equal or lower error on at least one "
      "scene): " +
      (met.empty() ? std::string("not met on any scene") : "met on " + met) + "**" +
      (bestScene == kNone ? std::string(".")
                          : "; the best is " + f(all[bestScene].best->speedup, "%.2f") + "x on " +
                                scenes[bestScene] + ".") +
      "\n\n";
  for (std::size_t k = 0; k < scenes.size(); ++k)
    sceneSection(md, rows, scenes[k], all[k], defaults);
}

}  // namespace envlight::bench
