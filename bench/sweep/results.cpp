#include "results.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "envlight/core/atomic_file.h"
#include "envlight/core/error.h"

namespace envlight::bench {

std::string csvNumber(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

namespace {

std::string integer(long long v) {
  return v < 0 ? "" : std::to_string(v);
}

// The records of a csv text, each a list of fields (RFC 4180: a quoted field may hold
// commas, doubled quotes and newlines; \r\n ends a record as \n does).
std::vector<std::vector<std::string>> records(const std::string& text, const std::string& source) {
  std::vector<std::vector<std::string>> out;
  std::vector<std::string> record;
  std::string field;
  bool inQuotes = false, quotedField = false;
  auto endField = [&] {
    record.push_back(field);
    field.clear();
    quotedField = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inQuotes) {
      if (c != '"') {
        field += c;
      } else if (i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else {
        inQuotes = false;
      }
    } else if (c == '"' && field.empty() && !quotedField) {
      inQuotes = quotedField = true;
    } else if (c == ',') {
      endField();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      endField();
      out.push_back(std::move(record));
      record.clear();
    } else {
      if (quotedField)
        throwInputError(source,
                        "text after a closing quote in record " + std::to_string(out.size() + 1));
      field += c;
    }
  }
  if (inQuotes)
    throwInputError(source, "unterminated quote in record " + std::to_string(out.size() + 1));
  if (!field.empty() || quotedField || !record.empty()) {  // a last record without its newline
    endField();
    out.push_back(std::move(record));
  }
  return out;
}

double toNumber(const std::string& s, const std::string& source, const std::string& column) {
  if (s.empty()) return kNoValue;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size())
    throwInputError(source, "column " + column + ": not a number: '" + s + "'");
  return v;
}

long long toInteger(const std::string& s, const std::string& source, const std::string& column) {
  const double v = toNumber(s, source, column);
  return std::isfinite(v) ? (long long)v : -1;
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

const std::vector<std::string>& resultsColumns() {
  static const std::vector<std::string> columns = {
      "group", "method",    "scene",     "params",        "ms",
      "error", "error_p95", "error_max", "error_ref1024", "vertices",
      "rays",  "coeffs",    "lights",    "repeats",       "nodes_per_receiver"};
  return columns;
}

std::string resultsCsv(const std::vector<BenchRow>& rows) {
  std::string csv;
  for (const std::string& c : resultsColumns()) csv += (csv.empty() ? "" : ",") + c;
  csv += "\n";
  for (const BenchRow& r : rows) {
    csv += csvField(r.group) + "," + csvField(r.method) + "," + csvField(r.scene) + "," +
           csvField(r.params) + "," + csvNumber(r.ms) + "," + csvNumber(r.error) + "," +
           csvNumber(r.errorP95) + "," + csvNumber(r.errorMax) + "," + csvNumber(r.errorRef1024) +
           "," + integer(r.vertices) + "," + integer(r.rays) + "," + integer(r.coeffs) + "," +
           integer(r.lights) + "," + std::to_string(r.repeats) + "," +
           csvNumber(r.nodesPerReceiver) + "\n";
  }
  return csv;
}

std::vector<BenchRow> parseResultsCsv(const std::string& text, const std::string& source) {
  const std::vector<std::vector<std::string>> recs = records(text, source);
  if (recs.empty()) throwInputError(source, "no header");
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < recs[0].size(); ++i) col[recs[0][i]] = i;
  for (const char* required : {"group", "method", "scene", "params", "ms", "error"})
    if (!col.count(required)) throwInputError(source, std::string("no column '") + required + "'");
  std::vector<BenchRow> rows;
  for (std::size_t n = 1; n < recs.size(); ++n) {
    const std::vector<std::string>& rec = recs[n];
    if (rec.size() == 1 && rec[0].empty()) continue;  // a blank line
    if (rec.size() != recs[0].size())
      throwInputError(source, "record " + std::to_string(n + 1) + " has " +
                                  std::to_string(rec.size()) + " fields, the header " +
                                  std::to_string(recs[0].size()));
    auto get = [&](const char* name) {
      const auto it = col.find(name);
      return it == col.end() ? std::string() : rec[it->second];
    };
    auto real = [&](const char* name) { return toNumber(get(name), source, name); };
    auto whole = [&](const char* name) { return toInteger(get(name), source, name); };
    BenchRow r;
    r.group = get("group");
    r.method = get("method");
    r.scene = get("scene");
    r.params = get("params");
    r.ms = real("ms");
    r.error = real("error");
    r.errorP95 = real("error_p95");
    r.errorMax = real("error_max");
    r.errorRef1024 = real("error_ref1024");
    r.vertices = whole("vertices");
    r.rays = whole("rays");
    r.coeffs = int(whole("coeffs"));
    r.lights = int(whole("lights"));
    r.repeats = int(std::max(0LL, whole("repeats")));
    r.nodesPerReceiver = real("nodes_per_receiver");
    rows.push_back(std::move(r));
  }
  return rows;
}

void ResultsTable::add(const BenchRow& row) {
  rows_.push_back(row);
  flush();
}

void ResultsTable::flush() const {
  writeTextFileAtomically(path_, resultsCsv(rows_));
}

}  // namespace envlight::bench
