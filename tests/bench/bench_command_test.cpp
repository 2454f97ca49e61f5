// `envlight bench` end to end on the smallest scene: the csv's columns, the kernel axis
// (methods disk-*, params naming the kernel) around the library's defaults, and a report
// that states the knee and the defaults, and fronts.csv beside it.
#include <gtest/gtest.h>

#include <cmath>

#include <fstream>
#include <set>
#include <sstream>

#include "bench/sweep/front.h"
#include "envlight/occlusion/mesh_shading.h"
#include "tests/cli/cli_run.h"
#include "tests/test_paths.h"

namespace envlight::bench {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(BenchCommand, QuickSydneyFrameSweepsTheKernelsAroundTheDefaults) {
  const std::filesystem::path out = test::scratchDir();
  const test::CliRun r =
      test::runCli("bench --quick --scenes sydney-f0 --repeats 1 --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string csv = slurp(out / "results.csv");
  std::string header;
  for (const std::string& c : resultsColumns()) {
    if (!header.empty()) header += ',';
    header += c;
  }
  EXPECT_EQ(csv.substr(0, csv.find('\n')), header);
  const std::vector<BenchRow> rows = parseResultsCsv(csv, "results.csv");
  ASSERT_FALSE(rows.empty());

  const MeshShadingOptions lib;
  const DiskDefaults d{.lod = lib.occlusion.lod,
                       .dirs = lib.directions,
                       .kernel = coverageKernelName(lib.occlusion.kernel),
                       .combine = combineModeName(lib.occlusion.combine),
                       .nearField = lib.occlusion.exactNearField ? "exact" : "off"};
  // The tree `auto` picks, which the sweep's brute-force rows name.
  std::string autoTree;
  for (const BenchRow& row : rows)
    if (row.method == "disk-brute") autoTree = paramValue(row, "tree");
  ASSERT_FALSE(autoTree.empty());
  std::set<std::string> kernelsAtDefaults, methods;
  for (const BenchRow& row : rows) {
    EXPECT_EQ(row.group, "occlusion");
    EXPECT_EQ(row.scene, "sydney-f0");
    methods.insert(row.method);
    if (row.method == "embree") {
      EXPECT_TRUE(std::isnan(row.nodesPerReceiver)) << row.params;
      continue;
    }
    // Occluders per receiver: some, and by brute force every disk.
    EXPECT_GT(row.nodesPerReceiver, 0.0) << row.params;
    if (row.method == "disk-brute") {
      EXPECT_EQ(row.nodesPerReceiver, double(row.vertices)) << row.params;
    }
    EXPECT_EQ(row.method.rfind("disk", 0), 0u) << row.method;
    const std::string kernel = paramValue(row, "kernel");
    EXPECT_TRUE(kernel == "union" || kernel == "adaptive" || kernel == "subcells" ||
                kernel == "cap")
        << row.params;
    DiskDefaults withKernel = d;
    withKernel.kernel = kernel;
    if (row.method == "disk-cpu" && isDefaultRow(row, withKernel, autoTree)) {
      kernelsAtDefaults.insert(kernel);
      // The tree's reason to be: it evaluates a fraction of the disks.
      EXPECT_LT(row.nodesPerReceiver, 0.5 * double(row.vertices)) << row.params;
    }
  }
  EXPECT_EQ(kernelsAtDefaults, (std::set<std::string>{"adaptive", "cap", "subcells", "union"}));
  EXPECT_TRUE(methods.count("disk-cpu") && methods.count("disk-brute") && methods.count("embree"));

  // The fronts the charts draw, written by the bench itself.
  const std::string fronts = slurp(out / "fronts.csv");
  EXPECT_EQ(fronts.substr(0, fronts.find('\n')),
            "group,scene,what,row,method,params,x,error,speedup");
  EXPECT_NE(fronts.find("\nocclusion,sydney-f0,cpu_front,"), std::string::npos) << fronts;
  EXPECT_NE(fronts.find("\nocclusion,sydney-f0,knee,"), std::string::npos) << fronts;

  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("### sydney-f0"), std::string::npos);
  EXPECT_NE(md.find("Knee: `"), std::string::npos) << md;
  // The defaults as the library has them, found among the rows and judged.
  EXPECT_NE(md.find("Defaults: `lod="), std::string::npos) << md;
  EXPECT_NE(md.find("kernel " + d.kernel + ", combine " + d.combine), std::string::npos) << md;
}

}  // namespace
}  // namespace envlight::bench
