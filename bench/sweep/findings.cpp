#include "findings.h"

#include <algorithm>

#include "report_util.h"

namespace envlight::bench {

namespace {

using report::select;

// The tree rows: the CPU traversal and the GPU pass (brute force is the kernel without the tree).
std::vector<std::size_t> treeRows(const std::vector<BenchRow>& rows, const std::string& scene) {
  std::vector<std::size_t> t = select(rows, "occlusion", scene, "disk-cpu");
  for (std::size_t i : select(rows, "occlusion", scene, "disk-gpu")) t.push_back(i);
  std::sort(t.begin(), t.end());  // row order: of equally cheap matches the first row
  return t;
}

}  // namespace

std::string defaultTree(const std::vector<BenchRow>& rows, const std::vector<std::size_t>& cpu,
                        const std::vector<std::size_t>& brute) {
  if (!brute.empty()) return paramValue(rows[brute.front()], "tree");
  for (std::size_t i : cpu)
    if (paramValue(rows[i], "tree") == "uv") return "uv";
  return "spatial";
}

SceneFindings findings(const std::vector<BenchRow>& rows, const std::string& scene,
                       const DiskDefaults& defaults) {
  SceneFindings s;
  s.cpu = select(rows, "occlusion", scene, "disk-cpu");
  s.unmeasured = s.cpu.size() - measuredRows(rows, s.cpu, kYardstick).size();
  s.front = paretoFront(rows, s.cpu, kYardstick);
  s.knee = kneeOfFront(rows, s.front, kYardstick);
  const std::vector<std::size_t> embree = select(rows, "occlusion", scene, "embree");
  s.embreeFront = paretoFront(rows, embree, kYardstick);
  const std::string tree = defaultTree(rows, s.cpu, select(rows, "occlusion", scene, "disk-brute"));
  for (std::size_t i : s.cpu)
    if (s.def == kNoRow && isDefaultRow(rows[i], defaults, tree)) s.def = i;
  if (s.def != kNoRow) {
    s.defOnFront = std::find(s.front.begin(), s.front.end(), s.def) != s.front.end();
    s.beatenBy = dominatingFrontRow(rows, s.front, s.def, kYardstick);
  }
  s.matches = treeAgainstEmbree(rows, treeRows(rows, scene), embree, kYardstick);
  s.best = bestSpeedup(s.matches);
  return s;
}

}  // namespace envlight::bench
