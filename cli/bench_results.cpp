#include "bench_results.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "envlight/core/atomic_file.h"

namespace envlight::cli {

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string integer(long long v) { return v < 0 ? "" : std::to_string(v); }

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string paramValue(const BenchRow& row, const std::string& key) {
  std::istringstream in(row.params);
  std::string item;
  while (std::getline(in, item, ';')) {
    const auto eq = item.find('=');
    if (eq != std::string::npos && item.substr(0, eq) == key) return item.substr(eq + 1);
  }
  return "";
}

void ResultsTable::add(const BenchRow& row) {
  rows_.push_back(row);
  flush();
}

void ResultsTable::flush() const {
  std::string csv = "group,method,scene,params,ms,error,error_p95,error_max,error_ref1024,vertices,rays,coeffs,lights,repeats\n";
  for (const BenchRow& r : rows_) {
    csv += r.group + "," + r.method + "," + quoted(r.scene) + "," + quoted(r.params) + "," + number(r.ms) + "," +
           number(r.error) + "," + number(r.errorP95) + "," + number(r.errorMax) + "," + number(r.errorRef1024) +
           "," + integer(r.vertices) + "," + integer(r.rays) + "," + integer(r.coeffs) + "," + integer(r.lights) +
           "," + std::to_string(r.repeats) + "\n";
  }
  writeTextFileAtomically(path_, csv);
}

std::vector<std::size_t> paretoFront(const std::vector<BenchRow>& rows, const std::vector<std::size_t>& candidates,
                                     double BenchRow::*error) {
  std::vector<std::size_t> valid;
  for (std::size_t i : candidates) {
    if (std::isfinite(rows[i].ms) && std::isfinite(rows[i].*error)) valid.push_back(i);
  }
  std::sort(valid.begin(), valid.end(), [&](std::size_t a, std::size_t b) {
    return rows[a].ms != rows[b].ms ? rows[a].ms < rows[b].ms : rows[a].*error < rows[b].*error;
  });
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (std::size_t i : valid) {
    if (rows[i].*error < best) {
      front.push_back(i);
      best = rows[i].*error;
    }
  }
  return front;
}

}  // namespace envlight::cli
