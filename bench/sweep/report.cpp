#include "report.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "report_util.h"

namespace envlight::bench {

namespace {

using report::f;
using report::scenesOf;
using report::select;

void shSection(std::string& md, const std::vector<BenchRow>& rows, bool quick) {
  md +=
      "## SH: irradiance error against bake time and coefficients\n\n"
      "Metric: `error` = mean over " +
      std::string(quick ? "256" : "1024") +
      " Fibonacci normals of |E - E_ref| / E_ref (Rec.709 luminance), E_ref the "
      "exact integral of the map (`sh::hierarchicalIrradiance`, within 1e-4 of the brute force), E "
      "the model's irradiance (SH plus the "
      "extracted lights, exact) -- `sh::irradianceError`, as `envlight bake` reports it; "
      "`error_max` = worst |E - "
      "E_ref| over the mean E_ref. `ms` = extraction + projection + window (the fastest of the "
      "repeats), the error measurement not "
      "included. `lights=auto`: every source `sh::extractLights` finds, up to 4. Windows at the "
      "widths `envlight "
      "bake --window` uses (hann, lanczos: strength 1; gauss 0.01; auto: the weakest non-negative "
      "Gaussian).\n\n";
  for (const std::string& map : scenesOf(rows, "sh")) {
    const std::vector<std::size_t> all = select(rows, "sh", map);
    const std::vector<std::size_t> front = paretoFront(rows, all);
    md += "### " + map +
          "\n\nPareto front (error vs ms):\n\n| params | coeffs | lights | ms | error | error_max "
          "|\n|---|---|---|---|---|---|\n";
    for (std::size_t i : front) {
      const BenchRow& r = rows[i];
      md += "| " + r.params + " | " + std::to_string(r.coeffs) + " | " + std::to_string(r.lights) +
            " | " + f(r.ms, "%.2f") + " | " + f(100 * r.error, "%.3f") + " % | " +
            f(100 * r.errorMax, "%.3f") + " % |\n";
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
          (cheapest ? cheapest->params + " (" + std::to_string(cheapest->coeffs) +
                          " coefficients, " + std::to_string(cheapest->lights) + " lights, " +
                          f(100 * cheapest->error, "%.3f") + " %)"
                    : std::string("none of the swept models")) +
          ".\n\n";
  }
}

void scalingSection(std::string& md, const std::vector<BenchRow>& rows, const DiskDefaults& d) {
  const std::vector<std::size_t> all = select(rows, "scaling", "");
  if (all.empty()) return;
  md +=
      "## Scaling: ms per frame against vertex count\n\nTori of 1k..1M vertices (uv tree, the "
      "defaults: lod " +
      f(d.lod, "%g") + ", " + std::to_string(d.dirs) + " directions, kernel " + d.kernel +
      ", combine " + d.combine +
      "); brute force is every disk against every receiver; Embree at 64 rays per vertex (16 cells "
      "x 4). "
      "No error column: the scaling group measures time only.\n\n| vertices | disk-cpu ms | "
      "disk-brute ms | embree ms | embree / tree |\n|---|---|---|---|---|\n";
  std::map<long long, std::map<std::string, double>> t;
  for (std::size_t i : all) t[rows[i].vertices][rows[i].method] = rows[i].ms;
  for (const auto& [n, m] : t) {
    auto get = [&](const std::string& k) {
      auto it = m.find(k);
      return it == m.end() ? NAN : it->second;
    };
    md += "| " + std::to_string(n) + " | " + f(get("disk-cpu"), "%.1f") + " | " +
          f(get("disk-brute"), "%.1f") + " | " + f(get("embree"), "%.1f") + " | " +
          f(get("embree") / get("disk-cpu"), "%.2f") + " |\n";
  }
  // Log-log slope of the tree between the smallest and the largest size.
  const auto first = t.begin(), last = std::prev(t.end());
  if (first != last && first->second.count("disk-cpu") && last->second.count("disk-cpu")) {
    const double slope = std::log(last->second.at("disk-cpu") / first->second.at("disk-cpu")) /
                         std::log(double(last->first) / double(first->first));
    md += "\nTree: log-log slope " + f(slope, "%.2f") + " from " + std::to_string(first->first) +
          " to " + std::to_string(last->first) + " vertices (1 = linear, the ideal is n log n).\n";
  }
  md += "\n";
}

}  // namespace

std::string benchReport(const BenchRunInfo& info, const BenchSettings& settings,
                        const std::vector<BenchRow>& rows, const BenchNotes& notes) {
  std::string md = "# envlight bench" + std::string(settings.quick ? " --quick" : "") + "\n\n";
  md += "Command: `" + info.command + "`; " + std::to_string(rows.size()) +
        " rows in `results.csv`; " + std::to_string(info.jobsDone) + " of " +
        std::to_string(info.jobsTotal) + " jobs finished in " + f(info.seconds, "%.0f") + " s" +
        (info.interrupted ? " -- **interrupted (SIGINT); what finished is kept**" : "") + ".\n\n";
  md += "Machine: " + info.cpuModel + ", " + std::to_string(info.cores) +
        " hardware threads; GL renderer: " +
        (notes.glRenderer.empty() ? std::string("not used") : notes.glRenderer) +
        ". The machine is shared: `ms` is the fastest of up to " +
        std::to_string(settings.repeats) +
        " repeats (configurations over 2 s once; other jobs only ever add time), and other jobs "
        "ran beside them: "
        "1-minute load average " +
        (info.loadStart.empty() ? "-" : info.loadStart) + " at the start, " +
        (info.loadEnd.empty() ? "-" : info.loadEnd) +
        " at the end. Compare rows of one scene (measured minutes "
        "apart at most), not runs.\n\n";
  md += "Charts: " + info.charts + "\n\n";
  shSection(md, rows, settings.quick);
  occlusionSection(md, rows, info.defaults);
  scalingSection(md, rows, info.defaults);
  if (!notes.notes.empty()) {
    md += "## Notes\n\n";
    for (const std::string& n : notes.notes) md += "- " + n + "\n";
  }
  return md;
}

}  // namespace envlight::bench
