#include "fronts_file.h"

#include "findings.h"
#include "report_util.h"

namespace envlight::bench {

namespace {

struct Writer {
  const std::vector<BenchRow>& rows;
  std::string csv;

  void add(const std::string& what, std::size_t i, double x, double error,
           double speedup = kNoValue) {
    const BenchRow& r = rows[i];
    csv += csvField(r.group) + "," + csvField(r.scene) + "," + what + "," + std::to_string(i) +
           "," + csvField(r.method) + "," + csvField(r.params) + "," + csvNumber(x) + "," +
           csvNumber(error) + "," + csvNumber(speedup) + "\n";
  }
  void addFront(const std::string& what, const std::vector<std::size_t>& front, ErrorColumn error) {
    for (std::size_t i : front) add(what, i, rows[i].ms, rows[i].*error);
  }
};

// The sh rows' front against their coefficient count: paretoFront on copies of the rows
// whose ms is the count, so the one front implementation judges both axes.
std::vector<std::size_t> coefficientFront(const std::vector<BenchRow>& rows,
                                          const std::vector<std::size_t>& sel) {
  std::vector<BenchRow> byCoeffs = rows;
  for (std::size_t i : sel)
    byCoeffs[i].ms = rows[i].coeffs >= 0 ? double(rows[i].coeffs) : kNoValue;
  return paretoFront(byCoeffs, sel);
}

}  // namespace

const std::vector<std::string>& frontsColumns() {
  static const std::vector<std::string> columns = {"group",  "scene", "what",  "row",    "method",
                                                   "params", "x",     "error", "speedup"};
  return columns;
}

std::string frontsCsv(const std::vector<BenchRow>& rows, const DiskDefaults& defaults) {
  Writer w{rows, {}};
  for (std::size_t c = 0; c < frontsColumns().size(); ++c)
    w.csv += (c ? "," : "") + frontsColumns()[c];
  w.csv += "\n";
  for (const std::string& map : report::scenesOf(rows, "sh")) {
    const std::vector<std::size_t> sel = report::select(rows, "sh", map);
    w.addFront("front", paretoFront(rows, sel), &BenchRow::error);
    for (std::size_t i : coefficientFront(rows, sel))
      w.add("front_coeffs", i, rows[i].coeffs, rows[i].error);
  }
  for (const std::string& scene : report::scenesOf(rows, "occlusion")) {
    const SceneFindings s = findings(rows, scene, defaults);
    w.addFront("cpu_front", s.front, kYardstick);
    w.addFront("embree_front", s.embreeFront, kYardstick);
    if (s.knee != kNoRow) w.add("knee", s.knee, rows[s.knee].ms, rows[s.knee].*kYardstick);
    if (s.def != kNoRow) w.add("defaults", s.def, rows[s.def].ms, rows[s.def].*kYardstick);
    if (s.best) {
      w.add("best_tree", *s.best->tree, rows[*s.best->tree].ms, rows[*s.best->tree].*kYardstick,
            s.best->speedup);
      w.add("best_embree", s.best->embree, rows[s.best->embree].ms,
            rows[s.best->embree].*kYardstick, s.best->speedup);
    }
  }
  return w.csv;
}

}  // namespace envlight::bench
