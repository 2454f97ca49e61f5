// No OpenGL (simulated with ENVLIGHT_GL_DISABLE=1, which gl/src/egl_context.cpp honours):
// `occlusion --backend gpu` falls back to the CPU with a note, GL-only commands fail with
// exit 3 and a message naming OpenGL, and `bake` needs no GL at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/cli_run.h"
#include "tests/test_paths.h"

namespace envlight::test {
namespace {

namespace fs = std::filesystem;
const char kNoGl[] = "ENVLIGHT_GL_DISABLE=1";

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GlFault, GpuOcclusionFallsBackToCpuWithANote) {
  const fs::path dir = scratchDir();
  const CliRun r =
      runCli("occlusion --scene torus --backend gpu -o " + (dir / "o.json").string(), false, kNoGl);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("envlight: note: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ENVLIGHT_GL_DISABLE"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("falls back to cpu"), std::string::npos) << r.output;
  const std::string json = readAll(dir / "o.json");
  EXPECT_NE(json.find("\"backend\":\"cpu\""), std::string::npos);
  EXPECT_NE(json.find("\"backend_requested\":\"gpu\""), std::string::npos);
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"o.json"});
}

TEST(GlFault, RenderWithoutGlFailsWithExit3AndWritesNothing) {
  const fs::path dir = scratchDir();
  const CliRun r = runCli("render --scene torus --size 16x16 -o " + (dir / "r.png").string() +
                              " --exr " + (dir / "r.exr").string(),
                          false, kNoGl);
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("envlight: error: OpenGL: cannot create a headless OpenGL"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{});
}

TEST(GlFault, InfoWithoutGlSaysWhy) {
  const CliRun r = runCli("info", false, kNoGl);
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("ENVLIGHT_GL_DISABLE"), std::string::npos) << r.output;
}

TEST(GlFault, BakeNeedsNoGl) {
  const fs::path dir = scratchDir();
  const CliRun r = runCli("bake " + sourcePath("envmaps/furnace.exr") +
                              " --order 1 --format latlong --size 4 -q -o " + (dir / "b").string(),
                          false, kNoGl);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(filesIn(dir / "b"),
            (std::vector<std::string>{"irradiance.exr", "radiance.exr", "sh.json"}));
}

}  // namespace
}  // namespace envlight::test
