#include "bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace envlight::cli {

namespace {

std::string f(double v, const char* format = "%.4g") {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::vector<std::size_t> select(const std::vector<BenchRow>& rows, const std::string& group, const std::string& scene,
                                const std::string& methodPrefix = "") {
  std::vector<std::size_t> s;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].group == group && (scene.empty() || rows[i].scene == scene) &&
        rows[i].method.rfind(methodPrefix, 0) == 0)
      s.push_back(i);
  }
  return s;
}

std::vector<std::string> scenesOf(const std::vector<BenchRow>& rows, const std::string& group) {
  std::vector<std::string> names;
  for (const BenchRow& r : rows)
    if (r.group == group && std::find(names.begin(), names.end(), r.scene) == names.end()) names.push_back(r.scene);
  return names;
}

// The knee of a front in log-log space: the point farthest from the chord between its
// ends (the cheapest and the most accurate).
std::size_t knee(const std::vector<BenchRow>& rows, const std::vector<std::size_t>& front) {
  if (front.size() < 3) return front.empty() ? 0 : front.front();
  auto xy = [&](std::size_t i) {
    return std::pair<double, double>{std::log10(rows[i].ms), std::log10(std::max(rows[i].error, 1e-6))};
  };
  const auto [x0, y0] = xy(front.front());
  const auto [x1, y1] = xy(front.back());
  double best = -1.0;
  std::size_t k = front.front();
  for (std::size_t i : front) {
    const auto [x, y] = xy(i);
    const double d = std::abs((y1 - y0) * x - (x1 - x0) * y + x1 * y0 - y1 * x0) / std::hypot(y1 - y0, x1 - x0);
    if (d > best) best = d, k = i;
  }
  return k;
}

void shSection(std::string& md, const std::vector<BenchRow>& rows, bool quick) {
  md += "## SH: irradiance error against bake time and coefficients\n\n"
        "Metric: `error` = mean over " + std::string(quick ? "256" : "1024") + " Fibonacci normals of |E - E_ref| / E_ref (Rec.709 luminance), E_ref the "
        "brute-force integral of the map (`sh::bruteForceIrradiance`), E the model's irradiance (SH plus the "
        "extracted lights, exact) -- `sh::irradianceError`, as `envlight bake` reports it; `error_max` = worst |E - "
        "E_ref| over the mean E_ref. `ms` = extraction + projection + window (median), the error measurement not "
        "included. `lights=auto`: every source `sh::extractLights` finds, up to 4. Windows at the widths `envlight "
        "bake --window` uses (hann, lanczos: strength 1; gauss 0.01; auto: the weakest non-negative Gaussian).\n\n";
  for (const std::string& map : scenesOf(rows, "sh")) {
    const std::vector<std::size_t> all = select(rows, "sh", map);
    const std::vector<std::size_t> front = paretoFront(rows, all);
    md += "### " + map + "\n\nPareto front (error vs ms):\n\n| params | coeffs | lights | ms | error | error_max |\n|---|---|---|---|---|---|\n";
    for (std::size_t i : front) {
      const BenchRow& r = rows[i];
      md += "| " + r.params + " | " + std::to_string(r.coeffs) + " | " + std::to_string(r.lights) + " | " + f(r.ms, "%.2f") +
            " | " + f(100 * r.error, "%.3f") + " % | " + f(100 * r.errorMax, "%.3f") + " % |\n";
    }
    // Fewest coefficients that meet the bake's 1 % target (mean 1 %, max 5 %).
    const BenchRow* cheapest = nullptr;
    for (std::size_t i : all) {
      const BenchRow& r = rows[i];
      if (r.error <= 0.01 && r.errorMax <= 0.05 &&
          (!cheapest || r.coeffs + 4 * r.lights < cheapest->coeffs + 4 * cheapest->lights ||
           (r.coeffs == cheapest->coeffs && r.ms < cheapest->ms)))
        cheapest = &r;
    }
    md += "\nFewest coefficients meeting 1 % mean / 5 % max: " +
          (cheapest ? cheapest->params + " (" + std::to_string(cheapest->coeffs) + " coefficients, " +
                          std::to_string(cheapest->lights) + " lights, " + f(100 * cheapest->error, "%.3f") + " %)"
                    : std::string("none of the swept models")) +
          ".\n\n";
  }
}

void occlusionSection(std::string& md, const std::vector<BenchRow>& rows) {
  md += "## Occlusion: AO error against ms per frame\n\n"
        "Metric: `error` = mean over the welded vertices (disks) of |AO - AO_ref|, `error_p95` its 95th percentile. "
        "For the disk tree AO_ref is Embree at 256 rays per vertex (16 cells x 16 stratified rays, seed 1: the "
        "ground truth of the brief). For Embree itself AO_ref is Embree at 1024 rays per vertex (16 cells x 64 rays) "
        "with a different seed (2), since Embree at 256 rays against itself would read 0. `error_ref1024` is every "
        "method against that same 1024-ray reference; the fronts and the speed-up comparison below use it, so both "
        "methods are judged by one yardstick (its own noise is ~1/sqrt(1024) per cell before stratification, well "
        "below the errors compared). Embree with R rays per vertex uses min(R, 16) cells of R / cells rays "
        "(AO is the cell mean, cosine weighted either way). `ms` per frame, median: for the disk tree the disks of "
        "the pose, the tree refit (topology built once) and the traversal; for Embree the BVH build and the rays. "
        "`disk-gpu` is the OpenGL compute pass (`GpuOcclusion`, what shadeMesh's Gpu backend runs) with its "
        "program compiled once outside the timing; ms includes upload and read-back.\n\n";
  for (const std::string& scene : scenesOf(rows, "occlusion")) {
    const std::vector<std::size_t> all = select(rows, "occlusion", scene);
    const std::vector<std::size_t> front = paretoFront(rows, all, &BenchRow::errorRef1024);
    md += "### " + scene + " (" + std::to_string(rows[all.front()].vertices) + " vertices)\n\n"
          "Pareto front, all methods (error against the 1024-ray reference):\n\n"
          "| method | params | ms | error_ref1024 | error (vs 256) | p95 |\n|---|---|---|---|---|---|\n";
    for (std::size_t i : front) {
      const BenchRow& r = rows[i];
      md += "| " + r.method + " | " + r.params + " | " + f(r.ms, "%.1f") + " | " + f(r.errorRef1024) + " | " +
            f(r.error) + " | " + f(r.errorP95) + " |\n";
    }
    // Tree against Embree: for every disk configuration, the cheapest Embree at equal or lower error.
    std::vector<std::size_t> embree = select(rows, "occlusion", scene, "embree");
    const std::vector<std::size_t> disk = select(rows, "occlusion", scene, "disk");
    int fast = 0, comparable = 0;
    double bestSpeedup = 0.0;
    std::string bestWhat;
    for (std::size_t d : disk) {
      const BenchRow& r = rows[d];
      const BenchRow* e = nullptr;
      for (std::size_t i : embree) {
        if (rows[i].errorRef1024 <= r.errorRef1024 && (!e || rows[i].ms < e->ms)) e = &rows[i];
      }
      if (!e) continue;
      ++comparable;
      const double speedup = e->ms / r.ms;
      if (speedup >= 5.0) ++fast;
      if (speedup > bestSpeedup) {
        bestSpeedup = speedup;
        bestWhat = r.method + " " + r.params + " (" + f(r.ms, "%.1f") + " ms, error " + f(r.errorRef1024) +
                   ") vs embree " + e->params + " (" + f(e->ms, "%.1f") + " ms, error " + f(e->errorRef1024) + ")";
      }
    }
    double embreeBest = INFINITY;
    for (std::size_t i : embree) embreeBest = std::min(embreeBest, rows[i].errorRef1024);
    md += "\nTree vs Embree: " + std::to_string(disk.size()) + " disk configurations; " + std::to_string(comparable) +
          " have an Embree configuration (1..256 rays) of equal or lower error (the rest are more accurate than "
          "Embree's best here, " + f(embreeBest) + " at 256 rays, so no swept Embree matches them); against the "
          "cheapest such Embree the tree is >= 5x faster in **" +
          std::to_string(fast) + "** of them." +
          (comparable ? " Best speed-up " + f(bestSpeedup, "%.2f") + "x: " + bestWhat + "." : std::string()) + "\n\n";
    // The defaults against the disk front's knee.
    const std::vector<std::size_t> cpu = select(rows, "occlusion", scene, "disk-cpu");
    const std::vector<std::size_t> cpuFront = paretoFront(rows, cpu);
    const BenchRow* def = nullptr;
    for (std::size_t i : cpu) {
      const BenchRow& r = rows[i];
      if (paramValue(r, "lod") == "0.25" && paramValue(r, "dirs") == "16" && paramValue(r, "combine") == "multiply" &&
          !def)
        def = &r;
    }
    if (!cpuFront.empty()) {
      const BenchRow& k = rows[knee(rows, cpuFront)];
      const bool onFront = def && std::any_of(cpuFront.begin(), cpuFront.end(), [&](std::size_t i) { return &rows[i] == def; });
      md += "Defaults (lod 0.25, 16 dirs, multiply): " +
            (def ? f(def->ms, "%.1f") + " ms, error " + f(def->error) + (onFront ? " (on the disk-cpu front)" : " (not on the disk-cpu front)")
                 : std::string("not measured")) +
            "; knee of the disk-cpu front (farthest from the chord in log-log): " + k.params + ", " + f(k.ms, "%.1f") +
            " ms, error " + f(k.error) + ".\n\n";
    }
  }
}

void scalingSection(std::string& md, const std::vector<BenchRow>& rows) {
  const std::vector<std::size_t> all = select(rows, "scaling", "");
  if (all.empty()) return;
  md += "## Scaling: ms per frame against vertex count\n\nTori of 1k..1M vertices (uv tree, lod 0.25, 16 directions, "
        "multiply); brute force is every disk against every receiver; Embree at 64 rays per vertex (16 cells x 4). "
        "No error column: the scaling group measures time only.\n\n| vertices | disk-cpu ms | disk-brute ms | embree ms | embree / tree |\n|---|---|---|---|---|\n";
  std::map<long long, std::map<std::string, double>> t;
  for (std::size_t i : all) t[rows[i].vertices][rows[i].method] = rows[i].ms;
  for (const auto& [n, m] : t) {
    auto get = [&](const std::string& k) { auto it = m.find(k); return it == m.end() ? NAN : it->second; };
    md += "| " + std::to_string(n) + " | " + f(get("disk-cpu"), "%.1f") + " | " + f(get("disk-brute"), "%.1f") + " | " +
          f(get("embree"), "%.1f") + " | " + f(get("embree") / get("disk-cpu"), "%.2f") + " |\n";
  }
  // Log-log slope of the tree between the smallest and the largest size.
  const auto first = t.begin(), last = std::prev(t.end());
  if (first != last && first->second.count("disk-cpu") && last->second.count("disk-cpu")) {
    const double slope = std::log(last->second.at("disk-cpu") / first->second.at("disk-cpu")) /
                         std::log(double(last->first) / double(first->first));
    md += "\nTree: log-log slope " + f(slope, "%.2f") + " from " + std::to_string(first->first) + " to " +
          std::to_string(last->first) + " vertices (1 = linear, the ideal is n log n).\n";
  }
  md += "\n";
}

}  // namespace

std::string benchReport(const BenchRunInfo& info, const BenchSettings& settings, const std::vector<BenchRow>& rows,
                        const BenchNotes& notes) {
  std::string md = "# envlight bench" + std::string(settings.quick ? " --quick" : "") + "\n\n";
  md += "Command: `" + info.command + "`; " + std::to_string(rows.size()) + " rows in `results.csv`; " +
        std::to_string(info.jobsDone) + " of " + std::to_string(info.jobsTotal) + " jobs finished in " +
        f(info.seconds, "%.0f") + " s" + (info.interrupted ? " -- **interrupted (SIGINT); what finished is kept**" : "") +
        ".\n\n";
  md += "Machine: " + info.cpuModel + ", " + std::to_string(info.cores) + " hardware threads; GL renderer: " +
        (notes.glRenderer.empty() ? std::string("not used") : notes.glRenderer) +
        ". The machine is shared: timings are medians of up to " + std::to_string(settings.repeats) +
        " repeats (configurations over 2 s once), and other jobs may have run beside them.\n\n";
  md += "Charts: " + info.charts + "\n\n";
  shSection(md, rows, settings.quick);
  occlusionSection(md, rows);
  scalingSection(md, rows);
  if (!notes.notes.empty()) {
    md += "## Notes\n\n";
    for (const std::string& n : notes.notes) md += "- " + n + "\n";
  }
  return md;
}

}  // namespace envlight::cli
