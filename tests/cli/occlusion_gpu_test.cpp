// `envlight occlusion --backend gpu` runs the whole per-frame GPU pipeline (deform,
// disks, refit, occlusion, shade) and writes the JSON the CPU backend writes, to the
// GPU's tolerance: a static scene, and an animated mesh at a posed keyframe (the pose
// must be the one the CPU backend shades). The fallback without GL is gl_fault_test's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_run.h"
#include "tests/test_paths.h"

namespace envlight::test {
namespace {

namespace fs = std::filesystem;

constexpr double kPositionTolerance = 1e-4;   // the disks pass sums in double, as buildDisks does
constexpr double kOcclusionTolerance = 1e-3;  // the GPU occlusion pass's bound (gpu_occlusion_test)
// Shading's absolute error is the visibilities' times albedo and radiance: they agree to
// ~1e-4 (6e-5 measured on shapes), so 1e-4 on the city map (mean exit radiance 0.57);
// a receiver in deep shadow (1e-3) differs by ~1 % of its own value at that floor.
constexpr double kShadingRelative = 1e-3, kShadingFloor = 1e-4;

nlohmann::json occlusionJson(const std::string& args, const fs::path& out,
                             const std::string& backend) {
  const CliRun r = runCli("occlusion " + args + " --backend " + backend + " --env " +
                          sourcePath("envmaps/city.exr") + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

// Per vertex, per component (or per direction): |a - b| within `absolute` + `relative` |b|.
void expectArraysNear(const nlohmann::json& a, const nlohmann::json& b, double absolute,
                      double relative, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t v = 0; v < a.size(); ++v) {
    if (a[v].is_array()) {
      ASSERT_EQ(a[v].size(), b[v].size()) << what << " " << v;
      for (std::size_t k = 0; k < a[v].size(); ++k) {
        const double x = a[v][k].get<double>(), y = b[v][k].get<double>();
        ASSERT_NEAR(x, y, absolute + relative * std::abs(y))
            << what << " vertex " << v << " [" << k << "]";
      }
    } else {
      const double x = a[v].get<double>(), y = b[v].get<double>();
      ASSERT_NEAR(x, y, absolute + relative * std::abs(y)) << what << " vertex " << v;
    }
  }
}

// The gpu JSON (into `gpuOut`) against the cpu JSON of the same command line.
void expectGpuEqualsCpu(const std::string& args, const fs::path& dir, const std::string& name,
                        nlohmann::json& gpuOut) {
  const nlohmann::json cpu = occlusionJson(args, dir / "cpu.json", "cpu");
  gpuOut = occlusionJson(args, dir / "gpu.json", "gpu");
  const nlohmann::json& gpu = gpuOut;
  ASSERT_EQ(gpu["backend"], "gpu") << name << ": the pipeline did not run (no GL?)";
  EXPECT_EQ(gpu["vertices"], cpu["vertices"]) << name;
  EXPECT_EQ(gpu["directions"], cpu["directions"]) << name;
  EXPECT_EQ(gpu["weights"], cpu["weights"]) << name;
  expectArraysNear(gpu["positions"], cpu["positions"], kPositionTolerance, 0.0,
                   name + " positions");
  expectArraysNear(gpu["normals"], cpu["normals"], kPositionTolerance, 0.0, name + " normals");
  expectArraysNear(gpu["visibility"], cpu["visibility"], kOcclusionTolerance, 0.0,
                   name + " visibility");
  expectArraysNear(gpu["ao"], cpu["ao"], kOcclusionTolerance, 0.0, name + " ao");
  expectArraysNear(gpu["shading"], cpu["shading"], kShadingFloor, kShadingRelative,
                   name + " shading");
  EXPECT_EQ(gpu["lights"], cpu["lights"]) << name;

  // The pipeline ran, every disk a receiver, none cut short; the same tree.
  const nlohmann::json& s = gpu["stats"];
  EXPECT_EQ(s["pipeline"], "frame") << name;
  EXPECT_EQ(s["receivers"], cpu["stats"]["disks"]) << name;
  EXPECT_EQ(s["truncated_receivers"], 0) << name;
  EXPECT_TRUE(s.contains("gpu")) << name;
  for (const char* field : {"disks", "degenerate_triangles", "tree", "tree_depth", "tree_nodes"}) {
    EXPECT_EQ(s[field], cpu["stats"][field]) << name << " stats." << field;
  }
  const double nodes = cpu["stats"]["nodes_visited"].get<double>();
  EXPECT_NEAR(s["nodes_visited"].get<double>(), nodes, 1e-3 * nodes) << name;
  const nlohmann::json& t = gpu["timing_ms"];
  for (const char* pass :
       {"total", "setup", "frame", "deform", "disks", "refit", "occlusion", "shade"}) {
    ASSERT_TRUE(t.contains(pass)) << name << " timing_ms." << pass;
    EXPECT_GE(t[pass].get<double>(), 0.0) << name << " timing_ms." << pass;
  }
  for (const char* pass : {"disks", "refit", "occlusion", "shade"}) {
    EXPECT_GT(t[pass].get<double>(), 0.0) << name << " " << pass << " did not run";
  }
  EXPECT_LE(t["occlusion"].get<double>(), t["frame"].get<double>()) << name;
}

TEST(OcclusionGpu, TorusEqualsTheCpuBackend) {
  nlohmann::json gpu;
  expectGpuEqualsCpu("--scene torus", scratchDir(), "torus", gpu);
  EXPECT_EQ(gpu["timing_ms"]["deform"].get<double>(), 0.0) << "a static mesh is not deformed";
}

// Keyframe 3 of the MD2: the pipeline's deform pass poses it at the time of that
// keyframe, which must be the CPU backend's pose (MeshInput::positions), not the rest.
TEST(OcclusionGpu, AnimatedMeshAtAKeyframeEqualsTheCpuBackend) {
  const std::string args = "--mesh " + sourcePath("meshes/sydney.md2") + " --frame 3";
  const fs::path dir = scratchDir();
  nlohmann::json gpu;
  expectGpuEqualsCpu(args, dir, "sydney frame 3", gpu);
  if (HasFatalFailure()) return;
  EXPECT_GT(gpu["timing_ms"]["deform"].get<double>(), 0.0) << "an animated mesh is deformed";
  // Not the rest pose: some vertex moved between keyframes 0 and 3.
  const nlohmann::json rest =
      occlusionJson("--mesh " + sourcePath("meshes/sydney.md2"), dir / "rest.json", "cpu");
  double moved = 0.0;
  for (std::size_t v = 0; v < rest["positions"].size(); ++v) {
    for (int c = 0; c < 3; ++c) {
      moved = std::max(moved, std::abs(gpu["positions"][v][c].get<double>() -
                                       rest["positions"][v][c].get<double>()));
    }
  }
  EXPECT_GT(moved, 0.01);
}

// The skinned tube half bent (frame 30 = 1 s, 70 degrees): the deform pass skins on the
// GPU what poseAtFrame skins on the CPU.
TEST(OcclusionGpu, SkinnedMeshAtAFrameEqualsTheCpuBackend) {
  nlohmann::json gpu;
  expectGpuEqualsCpu("--scene bending-tube --frame 30", scratchDir(), "bending-tube frame 30", gpu);
  if (HasFatalFailure()) return;
  EXPECT_GT(gpu["timing_ms"]["deform"].get<double>(), 0.0) << "a skinned mesh is deformed";
}

// --near-field exact on the GPU (occlusion.comp.glsl's copy of near_field.h): shapes,
// where it matters, with its spatial tree and 4 directions to keep llvmpipe's time low.
TEST(OcclusionGpu, ExactNearFieldEqualsTheCpuBackend) {
  nlohmann::json gpu;
  expectGpuEqualsCpu("--scene shapes --tree spatial --dirs 4 --near-field exact", scratchDir(),
                     "shapes near field", gpu);
  if (HasFatalFailure()) return;
  EXPECT_EQ(gpu["settings"]["near_field"], "exact");
}

// An option the pipeline refuses is a usage error naming it, and nothing is written.
TEST(OcclusionGpu, UnsupportedLightIsAUsageError) {
  const fs::path dir = scratchDir();
  {
    std::ofstream lights(dir / "lights.json");
    lights << R"({"lights": [{"type": "hemisphere", "intensity": 1}]})";
  }
  const CliRun r = runCli("occlusion --scene torus --backend gpu --lights " +
                          (dir / "lights.json").string() + " -o " + (dir / "o.json").string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("envlight: error: --lights: hemisphere"), std::string::npos) << r.output;
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"lights.json"});
  const CliRun bad =
      runCli("occlusion --scene torus --near-field approximate -o " + (dir / "n.json").string());
  EXPECT_EQ(bad.exitCode, 1) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "n.json"));
}

}  // namespace
}  // namespace envlight::test
