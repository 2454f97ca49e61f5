// A lights.json rect light as a user meets it in `envlight occlusion` and `envlight render`:
// a floor under a square light gets the light's exact irradiance (a closed form), and a
// plate between them shadows it, on every backend.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "envlight/core/image.h"
#include "envlight/core/image_io.h"
#include "tests/cli/cli_run.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

using test::runCli;

constexpr double kRadiance = 3.0, kHalf = 0.25, kHeight = 2.0;

// Irradiance under the centre of a parallel square of half side a at height h facing the
// receiver: four corner rectangles' form factors (Howell's catalogue, C-11), E = pi L F.
double squareIrradiance(double radiance, double a, double h) {
  const double x = a / h, s = std::sqrt(1.0 + x * x);
  return 4.0 * radiance * x / s * std::atan(x / s);
}

// An n x n grid of quads over [-1, 1]^2 at height y facing +Y (OBJ, 1-based), appended.
void grid(std::ostream& obj, int n, double half, double y, int& base) {
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      obj << "v " << half * (2.0 * i / n - 1.0) << " " << y << " " << half * (1.0 - 2.0 * j / n)
          << "\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = base + j * (n + 1) + i;
      obj << "f " << a << " " << a + 1 << " " << a + n + 2 << "\nf " << a << " " << a + n + 2 << " "
          << a + n + 1 << "\n";
    }
  base += (n + 1) * (n + 1);
}

// The floor (8 x 8 quads over [-1, 1]^2), with a 1.2 x 1.2 plate at height 0.5 or not.
std::string writeScene(const std::filesystem::path& dir, bool plate) {
  const std::string path = (dir / (plate ? "plate.obj" : "floor.obj")).string();
  std::ofstream obj(path);
  int base = 1;
  grid(obj, 8, 1.0, 0.0, base);
  if (plate) grid(obj, 6, 0.6, 0.5, base);
  return path;
}

std::string writeRect(const std::filesystem::path& dir) {
  const std::string path = (dir / "rect.json").string();
  std::ofstream(path) << R"({"lights": [{"type": "rect", "center": [0, 2, 0],)"
                         R"( "axes": [[0.25, 0, 0], [0, 0, 0.25]], "intensity": 3}]})";
  return path;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The green shading of the occlusion output's vertex at the origin.
double shadingAtOrigin(const nlohmann::json& j) {
  for (std::size_t v = 0; v < j["positions"].size(); ++v) {
    const auto& p = j["positions"][v];
    if (p[0] == 0.0 && p[1] == 0.0 && p[2] == 0.0) return j["shading"][v][1].get<double>();
  }
  ADD_FAILURE() << "no vertex at the origin";
  return -1.0;
}

TEST(PolygonLightCli, OcclusionShadesARectLightExactlyAndItsShadowOnEveryBackend) {
  const auto dir = test::scratchDir();
  const std::string rect = writeRect(dir);
  const double open = squareIrradiance(kRadiance, kHalf, kHeight) / std::numbers::pi;  // albedo 1
  for (const char* backend : {"cpu", "gpu", "reference"}) {
    const std::string base =
        std::string(" --backend ") + backend + " --lights " + rect + " --albedo 1 --rays 256 -o ";
    const std::string a = (dir / (std::string(backend) + "-open.json")).string();
    const test::CliRun r = runCli("occlusion --mesh " + writeScene(dir, false) + base + a);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Nothing occludes: the exact irradiance times visibility 1 (the JSON's floats).
    EXPECT_NEAR(shadingAtOrigin(nlohmann::json::parse(readText(a))), open, 1e-6 * open) << backend;
    const std::string b = (dir / (std::string(backend) + "-plate.json")).string();
    const test::CliRun s = runCli("occlusion --mesh " + writeScene(dir, true) + base + b);
    ASSERT_EQ(s.exitCode, 0) << s.output;
    EXPECT_LE(shadingAtOrigin(nlohmann::json::parse(readText(b))), 0.02 * open) << backend;
  }
}

TEST(PolygonLightCli, RenderDrawsTheFloorUnderARectLightAtItsExactRadiance) {
  const auto dir = test::scratchDir();
  writeLinearImage((dir / "black.exr").string(), ImageRGB(16, 8, glm::vec3(0.0f)));
  const std::string rect = writeRect(dir), floor = writeScene(dir, false);
  // Straight down at the floor, lit by the rect alone: its brightest pixel is about the
  // centre vertex's exit radiance (a E / pi), which no interpolated pixel exceeds.
  const double open = 0.8 * squareIrradiance(kRadiance, kHalf, kHeight) / std::numbers::pi;
  for (const char* backend : {"cpu", "gpu"}) {
    const std::string exr = (dir / (std::string(backend) + ".exr")).string();
    const test::CliRun r = runCli(
        "render --mesh " + floor + " --env " + (dir / "black.exr").string() + " --lights " + rect +
        " --camera 0,89,30 --size 64x64 --exposure 0 --backend " + backend + " -o " + exr);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const ImageRGB image = loadImage(exr).image;
    float brightest = 0.0f;
    for (const glm::vec3& p : image.pixels) brightest = std::max(brightest, p.g);
    EXPECT_LE(brightest, open * 1.001) << backend;
    EXPECT_GE(brightest, open * 0.98) << backend;
  }
}

// The GPU packs 8 corners a polygon: a lights.json holding a 9-corner one is refused on
// --backend gpu naming the file, the light and the way out, and writes nothing; the same
// file shades on --backend cpu.
TEST(PolygonLightCli, TheGpuPathRefusesANineCornerPolygonNamingTheFileAndTheLight) {
  const auto dir = test::scratchDir();
  const std::string lights = (dir / "nine.json").string();
  {
    std::ofstream out(lights);
    out << R"({"lights": [{"type": "rect", "center": [0, 2, 0],)"
           R"( "axes": [[0.25, 0, 0], [0, 0, 0.25]], "intensity": 3},)"
           R"( {"type": "polygon", "intensity": 2, "vertices": [)";
    for (int i = 0; i < 9; ++i) {  // a regular nonagon at y = 2, facing down
      const double a = -2.0 * std::numbers::pi * i / 9.0;
      out << (i ? ", " : "") << "[" << 0.3 * std::cos(a) << ", 2, " << 0.3 * std::sin(a) << "]";
    }
    out << "]}]}";
  }
  const std::string floor = writeScene(dir, false);
  const std::string gpuOut = (dir / "gpu.json").string(), exr = (dir / "gpu.exr").string();
  for (const std::string& command :
       {"occlusion --mesh " + floor + " --backend gpu --lights " + lights + " -o " + gpuOut,
        "render --mesh " + floor + " --backend gpu --lights " + lights +
            " --size 32x32 --exposure 0 -o " + exr}) {
    const test::CliRun r = runCli(command);
    EXPECT_EQ(r.exitCode, 1) << r.output;  // a usage error
    const std::string parts[] = {lights + ": lights[1]: a polygon light of 9 corners", "at most 8",
                                 "--backend cpu"};
    for (const std::string& part : parts)
      EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(gpuOut));
  EXPECT_FALSE(std::filesystem::exists(exr));
  const std::string cpuOut = (dir / "cpu.json").string();
  const test::CliRun r =
      runCli("occlusion --mesh " + floor + " --backend cpu --lights " + lights + " -o " + cpuOut);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(cpuOut));
}

}  // namespace
}  // namespace envlight
