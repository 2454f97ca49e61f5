// SIGINT during long runs (occlusion with the Embree reference, a large render, a
// high-order bake): exit 130 (128 + SIGINT), a message saying what was interrupted, and
// no output or temporary file left. The bake at automatic order is already covered by
// tests/cli/cli_test.cpp (InterruptedBakeLeavesNothingAndExits130).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "generated_inputs.h"
#include "tests/test_paths.h"

namespace envlight::test {
namespace {

namespace fs = std::filesystem;

struct Interrupted {
  int exitCode = -1;
  std::string stderrText;
};

// Starts envlight with `args`, sends SIGINT after `seconds` (past start-up, which loads
// large libraries) and waits for it.
Interrupted interruptAfter(const std::string& args, double seconds, const fs::path& errFile) {
  const std::string script = std::string(ENVLIGHT_CLI) + " " + args + " 2>" + errFile.string() +
                             " >/dev/null & pid=$!; sleep " + std::to_string(seconds) +
                             "; kill -INT $pid; wait $pid; echo $?";
  Interrupted r;
  FILE* pipe = popen(script.c_str(), "r");
  char buf[64] = {0};
  if (std::fgets(buf, sizeof buf, pipe)) r.exitCode = std::atoi(buf);
  pclose(pipe);
  std::ifstream in(errFile);
  std::stringstream text;
  text << in.rdbuf();
  r.stderrText = text.str();
  return r;
}

void expectCleanInterrupt(const Interrupted& r, const std::string& command, const fs::path& out) {
  EXPECT_EQ(r.exitCode, 130) << r.stderrText;
  EXPECT_NE(r.stderrText.find("envlight: " + command + " interrupted"), std::string::npos)
      << r.stderrText;
  EXPECT_NE(r.stderrText.find("no output was left half-written"), std::string::npos)
      << r.stderrText;
  EXPECT_EQ(filesIn(out), std::vector<std::string>{});
}

TEST(Interrupt, OcclusionReferenceLeavesNothing) {
  const fs::path dir = scratchDir(), out = dir / "out";
  fs::create_directories(out);
  writeBigGrid(dir / "grid.obj");
  const Interrupted r = interruptAfter(
      "occlusion --mesh " + (dir / "grid.obj").string() + " --backend reference --rays 256 --env " +
          sourcePath("envmaps/sky.exr") + " -o " + (out / "o.json").string(),
      2.0, dir / "err.txt");
  expectCleanInterrupt(r, "occlusion", out);
}

TEST(Interrupt, LargeRenderLeavesNothing) {
  const fs::path dir = scratchDir(), out = dir / "out";
  fs::create_directories(out);
  writeBigGrid(dir / "grid.obj");
  const Interrupted r =
      interruptAfter("render --mesh " + (dir / "grid.obj").string() + " --dirs 64 --lod 0 --env " +
                         sourcePath("envmaps/sky.exr") + " --size 4096x4096 -o " +
                         (out / "r.png").string() + " --exr " + (out / "r.exr").string(),
                     2.0, dir / "err.txt");
  expectCleanInterrupt(r, "render", out);
}

TEST(Interrupt, HighOrderBakeLeavesNothing) {
  const fs::path dir = scratchDir();
  const Interrupted r = interruptAfter(
      "bake " + sourcePath("envmaps/sky.exr") +
          " --order 32 --window auto --normals 100000 --size 1024 -o " + (dir / "out").string(),
      2.0, dir / "err.txt");
  EXPECT_FALSE(fs::exists(dir / "out")) << "the bake folder was left behind";
  EXPECT_EQ(r.exitCode, 130) << r.stderrText;
  EXPECT_NE(r.stderrText.find("envlight: bake interrupted"), std::string::npos) << r.stderrText;
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"err.txt"});
}

}  // namespace
}  // namespace envlight::test
