#include "bake_batch.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>

#include "envlight/core/error.h"
#include "exit_codes.h"

namespace envlight::cli {

int runBakeBatch(const std::vector<std::string>& maps, const std::string& dir, bool quiet,
                 const BakeOne& bake) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> stems;  // stem -> the map that has it
  for (const std::string& m : maps) {
    const std::string stem = fs::path(m).stem().string();
    if (stem.empty()) throwUsageError(m, "has no file name to name its folder by");
    const auto [it, fresh] = stems.emplace(stem, m);
    if (!fresh)
      throwUsageError(
          m, "has the same file stem as " + it->second + ": both would bake into " + stem + "/");
  }
  std::error_code ec;
  const bool created = !fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throwRuntimeError(dir, "cannot create output folder: " + ec.message());

  std::mutex io;
  std::vector<BakeSummary> rows(maps.size());
  // One map per task: each bake is itself parallel (projection, reference), so the maps
  // and their inner loops share the cores through one TBB scheduler.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, maps.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k < r.end(); ++k) {
                        const std::string stem = fs::path(maps[k]).stem().string();
                        const auto progress = [&](const std::string& line) {
                          const std::lock_guard<std::mutex> lock(io);
                          std::cerr << "envlight: " << stem << ": " << line << "\n";
                        };
                        BakeSummary& row = rows[k];
                        try {
                          row = bake(maps[k], (fs::path(dir) / stem).string(),
                                     quiet ? std::function<void(const std::string&)>()
                                           : std::function<void(const std::string&)>(progress));
                        } catch (const Error& e) {
                          row.error = (e.subject().empty() ? "" : e.subject() + ": ") + e.what();
                        } catch (const std::bad_alloc&) {
                          row.error = maps[k] + ": out of memory";
                        } catch (const std::exception& e) {
                          row.error = maps[k] + ": " + e.what();
                        }
                        row.map = maps[k];
                        if (!row.ok) {
                          const std::lock_guard<std::mutex> lock(io);
                          std::cerr << "envlight: error: " << row.error << " (skipped)\n";
                        }
                      }
                    });

  std::size_t failed = 0;
  for (const BakeSummary& row : rows) failed += row.ok ? 0 : 1;
  if (failed == maps.size() && created) fs::remove(dir, ec);  // nothing baked: leave nothing
  std::fputs(formatBakeTable(rows).c_str(), stdout);
  std::printf("%zu of %zu maps baked into %s%s\n", maps.size() - failed, maps.size(), dir.c_str(),
              failed ? "; the failed ones have no folder" : "");
  return failed ? kInput : kSuccess;
}

std::string formatBakeTable(const std::vector<BakeSummary>& rows) {
  std::size_t width = 3;
  for (const BakeSummary& r : rows) width = std::max(width, r.map.size());
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-*s  %5s  %6s  %6s  %8s  %8s  %9s  %s\n", int(width), "map",
                "order", "coeffs", "lights", "mean err", "max err", "time", "status");
  out += buf;
  for (const BakeSummary& r : rows) {
    if (r.ok) {
      std::snprintf(buf, sizeof buf, "%-*s  %5d  %6d  %6d  %7.3f%%  %7.3f%%  %7.0f ms  %s\n",
                    int(width), r.map.c_str(), r.order, (r.order + 1) * (r.order + 1), r.lights,
                    100.0 * r.meanError, 100.0 * r.maxError, r.ms,
                    r.met ? "ok" : "ok (tolerance not met: the most accurate)");
    } else {
      std::snprintf(buf, sizeof buf, "%-*s  %5s  %6s  %6s  %8s  %8s  %9s  failed: %s\n", int(width),
                    r.map.c_str(), "-", "-", "-", "-", "-", "-", r.error.c_str());
    }
    out += buf;
  }
  return out;
}

}  // namespace envlight::cli
