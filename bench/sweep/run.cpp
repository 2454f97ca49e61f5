#include "run.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "envlight/core/atomic_file.h"
#include "envlight/core/data_paths.h"
#include "envlight/core/error.h"
#include "fronts_file.h"
#include "occlusion_scene.h"
#include "plan.h"
#include "report.h"

namespace envlight::bench {

namespace {

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

// The 1-minute load average, as /proc/loadavg gives it ("" where it cannot be read).
std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string first;
  in >> first;
  return first;
}

std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// bench/bench_charts.py next to the source tree (bundledPath), else beside an installed
// binary (PREFIX/share/envlight/bench_charts.py).
std::string chartScript() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path source = bundledPath("bench/bench_charts.py");
  if (fs::exists(source, ec)) return source.string();
  const fs::path installed = fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path() /
                             "share/envlight/bench_charts.py";
  if (!ec && fs::exists(installed, ec)) return installed.string();
  return {};
}

// Draws the charts from OUT/results.csv and OUT/fronts.csv (the script's output goes to
// stderr); returns what report.md says of them.
std::string makeCharts(const std::string& outDir) {
  const std::string python = "/usr/bin/python3";
  const std::string script = chartScript();
  if (script.empty())
    return "skipped: bench/bench_charts.py was not found (set ENVLIGHT_DATA to the source tree)";
  if (::access(python.c_str(), X_OK) != 0)
    return "skipped: " + python + " is missing (apt-get install python3-matplotlib)";
  if (std::system((python + " -c 'import matplotlib' 2>/dev/null").c_str()) != 0)
    return "skipped: " + python + " has no matplotlib (apt-get install python3-matplotlib)";
  const int rc = std::system(
      (python + " " + shellQuoted(script) + " " + shellQuoted(outDir) + " >&2").c_str());
  if (rc != 0)
    return "skipped: " + script + " failed (exit " + std::to_string(rc) +
           "); results.csv and report.md are complete";
  std::vector<std::string> pngs;
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(outDir, ec))
    if (e.path().extension() == ".png") pngs.push_back(e.path().filename().string());
  std::sort(pngs.begin(), pngs.end());
  std::string list;
  for (const std::string& p : pngs) list += (list.empty() ? "`" : ", `") + p + "`";
  return list +
         " by `bench/bench_charts.py` from `fronts.csv` (sh: irradiance error vs bake ms and vs "
         "coefficients; "
         "occlusion: AO error vs ms per frame, disk tree and Embree, the disk-cpu front's knee and "
         "the defaults "
         "marked, and Embree's front at 1/5 of its ms: a tree point left of that line would be >= "
         "5x faster at "
         "equal or lower error; scaling: log-log ms vs vertices); Pareto fronts drawn as lines.";
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

}  // namespace

SweepSummary runSweep(const SweepRequest& o, const SweepHooks& hooks) {
  namespace fs = std::filesystem;
  auto progress = [&](const std::string& text) {
    if (hooks.progress) hooks.progress(text);
  };
  auto interrupted = [&] { return hooks.interrupts && *hooks.interrupts > 0; };
  BenchSettings settings;
  settings.quick = o.quick;
  settings.repeats = o.repeats > 0 ? o.repeats : 3;
  if (o.repeats < 0 || o.repeats > 100) throwUsageError("--repeats", "must be 1..100");
  settings.scenes = splitList(o.scenes);
  settings.outDir = o.outDir;
  settings.glOptions = o.glOptions;
  // The groups and their scenes, the one list of what --scenes accepts.
  const std::vector<std::pair<std::string, std::vector<std::string>>> groups = {
      {"sh", {"city", "furnace", "park", "sky", "studio"}},
      {"occlusion",
       {"torus", "shapes", "room", "bunny", "sydney", "spider", "wuson", "torus-100k"}},
      {"scaling", {}}};
  std::vector<std::string> known;
  for (const auto& [group, names] : groups) {
    known.push_back(group);
    known.insert(known.end(), names.begin(), names.end());
  }
  for (const char* frame : {"sydney-f0", "sydney-f40", "sydney-f120"}) known.push_back(frame);
  for (const std::string& s : settings.scenes) {
    if (std::find(known.begin(), known.end(), s) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throwUsageError("--scenes", "unknown '" + s + "' (valid: " + list + ")");
    }
  }
  // A group name keeps the whole group: expand it to the scene names the sweeps match.
  for (const auto& [group, names] : groups) {
    if (std::find(settings.scenes.begin(), settings.scenes.end(), group) != settings.scenes.end())
      settings.scenes.insert(settings.scenes.end(), names.begin(), names.end());
  }
  std::error_code ec;
  fs::create_directories(o.outDir, ec);
  if (ec || !fs::is_directory(o.outDir, ec))
    throwRuntimeError(o.outDir, "cannot create the output folder");

  BenchNotes notes;
  std::vector<BenchJob> jobs;
  addShJobs(settings, jobs);
  addOcclusionJobs(settings, jobs, notes);
  addScalingJobs(settings, jobs, notes);
  if (jobs.empty()) throwUsageError("--scenes", "selects nothing to measure");

  ResultsTable table((fs::path(o.outDir) / "results.csv").string());
  table.flush();
  const std::string loadStart = loadAverage();
  const Stopwatch total;
  std::size_t done = 0;
  for (const BenchJob& job : jobs) {
    if (interrupted()) break;
    progress("[" + std::to_string(done + 1) + "/" + std::to_string(jobs.size()) + "] " + job.label);
    const Stopwatch sw;
    try {
      job.run(table);
      progress("  (" + std::to_string(int(sw.milliseconds())) + " ms)\n");
    } catch (const Error& e) {  // a missing mesh or map, no GL: note it, measure the rest
      const std::string what = (e.subject().empty() ? "" : e.subject() + ": ") + e.what();
      progress("  failed: " + what + "\n");
      notes.add("failed: " + job.label + ": " + what);
    }
    ++done;
  }
  BenchRunInfo info;
  info.command = "envlight bench" + std::string(o.quick ? " --quick" : "") +
                 (o.scenes.empty() ? "" : " --scenes " + o.scenes) + " --repeats " +
                 std::to_string(settings.repeats) + " --out " + o.outDir;
  info.cpuModel = cpuModel();
  info.cores = std::thread::hardware_concurrency();
  info.jobsDone = done;
  info.jobsTotal = jobs.size();
  info.interrupted = interrupted();
  info.defaults = libraryDefaults();
  info.loadStart = loadStart;
  info.loadEnd = loadAverage();
  info.seconds = total.milliseconds() / 1000.0;

  SweepSummary summary;
  summary.csvPath = table.path();
  summary.frontsPath = (fs::path(o.outDir) / "fronts.csv").string();
  summary.reportPath = (fs::path(o.outDir) / "report.md").string();
  writeTextFileAtomically(summary.frontsPath, frontsCsv(table.rows(), info.defaults));
  info.charts = "(being drawn)";
  writeTextFileAtomically(summary.reportPath, benchReport(info, settings, table.rows(),
                                                          notes));  // kept if charting fails
  info.charts = makeCharts(o.outDir);
  writeTextFileAtomically(summary.reportPath, benchReport(info, settings, table.rows(), notes));
  summary.rows = table.rows().size();
  summary.jobsDone = done;
  summary.jobsTotal = jobs.size();
  summary.seconds = info.seconds;
  summary.interrupted = info.interrupted;
  summary.charts = info.charts;
  return summary;
}

}  // namespace envlight::bench
