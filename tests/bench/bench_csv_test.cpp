// results.csv both ways: the column set docs/cli.md names, RFC 4180 quoting, and the
// reader's errors on malformed text.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bench/sweep/results.h"
#include "envlight/core/error.h"
#include "tests/test_paths.h"

namespace envlight::bench {
namespace {

// Designated initializers: GCC 12's -Wrestrict misfires on assigning a literal to a
// default-constructed string member.
BenchRow occlusionRow() {
  return BenchRow{.group = "occlusion",
                  .method = "disk-cpu",
                  .scene = "torus",
                  .params = "lod=0.25;dirs=16",
                  .ms = 12.5,
                  .error = 0.015,
                  .errorP95 = 0.0547,
                  .errorRef1024 = 0.0149,
                  .vertices = 1320,
                  .repeats = 2,
                  .nodesPerReceiver = 287.5};
}

void expectSameNumber(double a, double b, const char* what) {
  if (std::isnan(a)) {
    EXPECT_TRUE(std::isnan(b)) << what;
  } else {
    EXPECT_DOUBLE_EQ(a, b) << what;
  }
}

void expectSameRow(const BenchRow& a, const BenchRow& b) {
  EXPECT_EQ(a.group, b.group);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.scene, b.scene);
  EXPECT_EQ(a.params, b.params);
  expectSameNumber(a.ms, b.ms, "ms");
  expectSameNumber(a.error, b.error, "error");
  expectSameNumber(a.errorP95, b.errorP95, "error_p95");
  expectSameNumber(a.errorMax, b.errorMax, "error_max");
  expectSameNumber(a.errorRef1024, b.errorRef1024, "error_ref1024");
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.rays, b.rays);
  EXPECT_EQ(a.coeffs, b.coeffs);
  EXPECT_EQ(a.lights, b.lights);
  EXPECT_EQ(a.repeats, b.repeats);
  expectSameNumber(a.nodesPerReceiver, b.nodesPerReceiver, "nodes_per_receiver");
}

TEST(BenchCsv, HeaderIsTheDocumentedColumnSet) {
  const std::vector<std::string> expected = {
      "group", "method",    "scene",     "params",        "ms",
      "error", "error_p95", "error_max", "error_ref1024", "vertices",
      "rays",  "coeffs",    "lights",    "repeats",       "nodes_per_receiver"};
  EXPECT_EQ(resultsColumns(), expected);
  EXPECT_EQ(resultsCsv({}),
            "group,method,scene,params,ms,error,error_p95,error_max,error_ref1024,vertices,rays,"
            "coeffs,lights,repeats,nodes_per_receiver\n");
}

TEST(BenchCsv, WritesAKnownRecord) {
  BenchRow r = occlusionRow();
  r.params = "note=a,b;say=\"hi\"";
  const std::string csv = resultsCsv({r});
  const std::string record = csv.substr(csv.find('\n') + 1);
  // Quoted where a comma or quote occurs, quotes doubled; missing numbers empty.
  EXPECT_EQ(record,
            "occlusion,disk-cpu,torus,\"note=a,b;say=\"\"hi\"\"\",12.5,0.015,0.0547,,0.0149,1320,,,"
            ",2,287.5\n");
}

TEST(BenchCsv, RoundTripKeepsCommasQuotesNewlinesAndMissingValues) {
  BenchRow a = occlusionRow();
  a.scene = "scene, with a comma";
  a.params = "label=\"quoted, twice\";x=1\nsecond line";
  const BenchRow b{.group = "sh",
                   .method = "sh",
                   .scene = "city",
                   .params = "order=4;window=none;lights=auto",
                   .ms = 2.01,
                   .error = 0.00508,
                   .errorMax = 0.0098,
                   .coeffs = 25,
                   .lights = 0,
                   .repeats = 3};
  BenchRow c = occlusionRow();  // an unmeasured error: written empty, read as NaN
  c.error = kNoValue;
  c.errorRef1024 = INFINITY;  // not finite: written empty as well
  const std::vector<BenchRow> rows = parseResultsCsv(resultsCsv({a, b, c}), "test");
  ASSERT_EQ(rows.size(), 3u);
  expectSameRow(rows[0], a);
  expectSameRow(rows[1], b);
  c.errorRef1024 = kNoValue;
  expectSameRow(rows[2], c);
}

TEST(BenchCsv, ReadsColumnsByNameInAnyOrderWithCrLfAndNoFinalNewline) {
  const std::string text =
      "ms,scene,extra,group,error,params,method\r\n"
      "3.5,torus,ignored,occlusion,0.02,\"lod=1;dirs=4\",embree\r\n"
      "\r\n"
      "7,bunny,,occlusion,,rays=4,embree";
  const std::vector<BenchRow> rows = parseResultsCsv(text, "test");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].scene, "torus");
  EXPECT_EQ(rows[0].method, "embree");
  EXPECT_EQ(rows[0].params, "lod=1;dirs=4");
  EXPECT_DOUBLE_EQ(rows[0].ms, 3.5);
  EXPECT_DOUBLE_EQ(rows[0].error, 0.02);
  EXPECT_TRUE(std::isnan(rows[0].errorRef1024));  // absent column
  EXPECT_EQ(rows[0].vertices, -1);
  EXPECT_EQ(rows[1].scene, "bunny");
  EXPECT_DOUBLE_EQ(rows[1].ms, 7.0);
  EXPECT_TRUE(std::isnan(rows[1].error));
}

TEST(BenchCsv, MalformedTextIsAnInputError) {
  const std::string header = "group,method,scene,params,ms,error\n";
  for (const std::string& bad :
       {std::string("group,method,scene,params,ms\n"),           // no error column
        header + "occlusion,embree,torus,rays=1,1.5\n",          // a field short
        header + "occlusion,embree,torus,rays=1,fast,0.1\n",     // not a number
        header + "occlusion,embree,torus,\"rays=1,1.5,0.1\n",    // unterminated quote
        header + "occlusion,embree,torus,\"rays\"=1,1.5,0.1\n",  // text after a quote
        std::string()}) {
    try {
      parseResultsCsv(bad, "bad.csv");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input) << bad;
      EXPECT_EQ(e.subject(), "bad.csv");
    }
  }
}

TEST(BenchCsv, ParamValueFindsKeysExactly) {
  BenchRow r;
  r.params = "lod=0.25;dirs=16;kernel=cap";
  EXPECT_EQ(paramValue(r, "lod"), "0.25");
  EXPECT_EQ(paramValue(r, "kernel"), "cap");
  EXPECT_EQ(paramValue(r, "dir"), "");  // a prefix of a key is not the key
  EXPECT_EQ(paramValue(r, "combine"), "");
}

TEST(BenchCsv, TableKeepsTheFileCurrentAfterEveryRow) {
  const std::string path = (test::scratchDir() / "results.csv").string();
  ResultsTable table(path);
  table.add(occlusionRow());
  BenchRow second = occlusionRow();
  second.method = "embree";
  table.add(second);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), resultsCsv({occlusionRow(), second}));
  EXPECT_EQ(parseResultsCsv(text.str(), path).size(), 2u);
}

}  // namespace
}  // namespace envlight::bench
