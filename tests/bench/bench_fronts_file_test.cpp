// fronts.csv, what bench/bench_charts.py draws: on a hand-made sample with ties,
// duplicates, unmeasured rows, a quoted field and a GPU row, the fronts, knee, defaults
// and best speed-up it lists, worked out by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "bench/sweep/fronts_file.h"

namespace envlight::bench {
namespace {

BenchRow row(const std::string& group, const std::string& method, const std::string& scene,
             const std::string& params, double ms, double error, int coeffs = -1) {
  // error_ref1024, the column the occlusion fronts use, differs from error on purpose.
  return BenchRow{.group = group,
                  .method = method,
                  .scene = scene,
                  .params = params,
                  .ms = ms,
                  .error = error,
                  .errorRef1024 = group == "occlusion" ? error * 1.01 : kNoValue,
                  .coeffs = coeffs};
}

std::vector<BenchRow> sample() {
  const std::string d = "lod=0.25;dirs=16;tree=uv;combine=multiply;kernel=adaptive";
  return {
      row("sh", "sh", "city", "order=2;window=none;lights=0", 0.7, 0.0176, 9),      // 0
      row("sh", "sh", "city", "order=4;window=none;lights=auto", 2.0, 0.0051, 25),  // 1
      row("sh", "sh", "city", "order=4;window=hann;lights=auto", 2.0, 0.0051, 25),  // 2: duplicate
      row("sh", "sh", "city", "order=8;window=none;lights=0", 8.3, NAN, 81),        // 3: unmeasured
      row("occlusion", "embree", "torus", "rays=1", 1.7, 0.125),                    // 4
      row("occlusion", "embree", "torus", "rays=16", 11.0, 0.0238),                 // 5
      row("occlusion", "embree", "torus", "rays=256", 77.8, 0.0037),                // 6
      row("occlusion", "disk-cpu", "torus", d, 46.7, 0.0149),  // 7: the defaults
      row("occlusion", "disk-cpu", "torus", "lod=1;dirs=4;tree=uv;combine=multiply;kernel=adaptive",
          4.8, 0.023),
      row("occlusion", "disk-cpu", "torus",
          "lod=1;dirs=36;tree=uv;combine=multiply;kernel=adaptive", 23.3, 0.0115),
      row("occlusion", "disk-cpu", "torus", "lod=1;dirs=36;tree=uv;combine=multiply;kernel=cap",
          23.3, 0.0115),
      row("occlusion", "disk-cpu", "torus",
          "lod=0.1;dirs=36;tree=uv;combine=multiply;kernel=adaptive", 122, 0.0062),
      row("occlusion", "disk-cpu", "torus",
          "lod=0.5;dirs=16;tree=uv;combine=\"odd, quoted\";kernel=adaptive", 30, NAN),
      row("occlusion", "disk-gpu", "torus", "lod=1;dirs=4;tree=uv;combine=multiply;kernel=adaptive",
          4.0, 0.023),
      row("occlusion", "disk-brute", "torus",
          "lod=0;dirs=16;tree=uv;combine=multiply;kernel=adaptive", 1.0, 0.001),
      row("occlusion", "embree", "bunny", "rays=4", 3.3, 0.056),  // 15
      row("occlusion", "disk-cpu", "bunny",
          "lod=0.25;dirs=16;tree=spatial;combine=multiply;kernel=adaptive", 30,
          0.0128),  // 16
      row("occlusion", "disk-cpu", "bunny",
          "lod=2;dirs=4;tree=spatial;combine=multiply;kernel=adaptive", 5.0, 0.02),
  };
}

struct Parsed {
  std::string header;
  std::map<std::string, std::string> rows;                 // "group scene what" -> " i j ..."
  std::map<std::string, std::vector<std::string>> fields;  // of the last record of each key
};

// The sample has no quoted field on any front, so a plain split on commas reads it.
Parsed parse(const std::string& csv) {
  Parsed p;
  std::istringstream in(csv);
  std::getline(in, p.header);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    std::string v;
    while (std::getline(fields, v, ',')) f.push_back(v);
    if (line.back() == ',') f.push_back("");
    const std::string key = f[0] + " " + f[1] + " " + f[2];
    p.rows[key] += " " + f[3];
    p.fields[key] = f;
  }
  return p;
}

const DiskDefaults kDefaults{.lod = 0.25, .dirs = 16, .kernel = "adaptive", .combine = "multiply"};

TEST(BenchFrontsFile, ListsTheFrontsKneesDefaultsAndBestSpeedupsOfTheSample) {
  const Parsed p = parse(frontsCsv(sample(), kDefaults));
  EXPECT_EQ(p.header, "group,scene,what,row,method,params,x,error,speedup");
  // sh city against ms: 0 (0.7 ms), 1 (2.0 ms; 2 ties it and comes later), 3 unmeasured.
  EXPECT_EQ(p.rows.at("sh city front"), " 0 1");
  // Against coefficients the same two: 9 and 25 coefficients.
  EXPECT_EQ(p.rows.at("sh city front_coeffs"), " 0 1");
  EXPECT_EQ(p.fields.at("sh city front_coeffs")[6], "25");
  // torus disk-cpu: 8 (4.8 ms), 9 (23.3, the adaptive row of the tie with 10), 11 (most
  // accurate); 7 is beaten by 9; 12 unmeasured. The GPU row is not a disk-cpu row.
  EXPECT_EQ(p.rows.at("occlusion torus cpu_front"), " 8 9 11");
  EXPECT_EQ(p.rows.at("occlusion torus embree_front"), " 4 5 6");
  EXPECT_EQ(p.rows.at("occlusion torus knee"), " 9");
  EXPECT_EQ(p.fields.at("occlusion torus knee")[6], "23.3");
  EXPECT_EQ(p.fields.at("occlusion torus knee")[7], "0.011615");  // error_ref1024, not error
  EXPECT_EQ(p.rows.at("occlusion torus defaults"), " 7");
  // Best: Embree at 16 rays (11 ms, 0.024) against the GPU row at 4.0 ms: 2.75x.
  EXPECT_EQ(p.rows.at("occlusion torus best_tree"), " 13");
  EXPECT_EQ(p.rows.at("occlusion torus best_embree"), " 5");
  EXPECT_EQ(p.fields.at("occlusion torus best_tree")[8], "2.75");
  // bunny: two disk-cpu rows, both on the front; a 2-point front's knee is the cheaper.
  // No brute-force and no uv rows: its default tree is spatial, row 16.
  EXPECT_EQ(p.rows.at("occlusion bunny cpu_front"), " 17 16");
  EXPECT_EQ(p.rows.at("occlusion bunny knee"), " 17");
  EXPECT_EQ(p.rows.at("occlusion bunny defaults"), " 16");
  EXPECT_EQ(p.fields.at("occlusion bunny best_tree")[8], "0.66");  // 3.3 ms / 5.0 ms
  EXPECT_EQ(p.rows.count("occlusion bunny embree_front"), 1u);
}

}  // namespace
}  // namespace envlight::bench
