// The command line as a user meets it: exit codes, messages, outputs, nothing left behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include "envlight/core/image_io.h"
#include "envlight/sh/sh_json.h"
#include "tests/cli/cli_run.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

using test::CliRun;

CliRun run(const std::string& args, bool stdoutOnly = false) {
  return test::runCli(args, stdoutOnly);
}

TEST(Cli, VersionAndHelp) {
  const CliRun v = run("--version");
  EXPECT_EQ(v.exitCode, 0);
  EXPECT_NE(v.output.find("envlight 0."), std::string::npos) << v.output;
  EXPECT_EQ(run("--help").exitCode, 0);
  EXPECT_EQ(run("render --help").exitCode, 0);
}

TEST(Cli, InfoReportsAnOpenGL45Context) {
  const CliRun r = run("info");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("OpenGL 4."), std::string::npos) << r.output;
  for (const char* lib : {"OpenImageIO", "OpenColorIO", "Embree", "assimp", "threads"}) {
    EXPECT_NE(r.output.find(lib), std::string::npos) << lib;
  }
}

TEST(Cli, RenderWritesAPngAndSaysWhatAndHowLong) {
  const auto dir = test::scratchDir();
  const std::string out = (dir / "torus.png").string(), exr = (dir / "torus.exr").string();
  const CliRun r = run("render --scene torus --env " + test::sourcePath("envmaps/city.exr") +
                       " --size 160x90 -o " + out + " --exr " + exr);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + out), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" ms"), std::string::npos) << r.output;
  EXPECT_EQ(test::filesIn(dir), (std::vector<std::string>{"torus.exr", "torus.png"}));
  const ImageRGB png = loadImage(out).image;
  EXPECT_EQ(png.width, 160);
  EXPECT_EQ(png.height, 90);
  // Not flat: the torus and the environment differ.
  float lo = 1.0f, hi = 0.0f;
  for (const glm::vec3& p : png.pixels) lo = std::min(lo, p.g), hi = std::max(hi, p.g);
  EXPECT_GT(hi - lo, 0.05f);
}

TEST(Cli, BundledDefaultsRender) {
  const auto dir = test::scratchDir();
  const CliRun r = run("render --size 64x64 -o " + (dir / "bunny.png").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("1839 vertices"), std::string::npos) << r.output;
}

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Cli, BakeOfTheWhiteFurnaceGivesSqrtFourPiAndEvalGivesPi) {
  const auto dir = test::scratchDir();
  const CliRun r = run("bake " + test::sourcePath("envmaps/furnace.exr") +
                       " --order 4 --format latlong --size 8 -o " + (dir / "bake").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("sh.json"), std::string::npos) << r.output;
  const sh::ShFile file = sh::readShJson(readText(dir / "bake" / "sh.json"), "sh.json");
  const sh::ShRgb& c = file.model.residual;
  ASSERT_EQ(c.order, 4);
  EXPECT_NEAR(c.coeffs[0].r, std::sqrt(4.0 * M_PI), 1e-6);
  for (std::size_t k = 1; k < c.coeffs.size(); ++k) EXPECT_NEAR(c.coeffs[k].g, 0.0, 1e-6) << k;
  EXPECT_EQ(test::filesIn(dir / "bake"),
            (std::vector<std::string>{"irradiance.exr", "radiance.exr", "sh.json"}));
  // The irradiance map of the furnace is pi everywhere, the radiance map 1.
  for (const glm::vec3& p : loadImage((dir / "bake" / "irradiance.exr").string()).image.pixels) {
    EXPECT_NEAR(p.g, M_PI, 2e-3);  // half float
  }
  // sh eval: radiance 1 and irradiance pi in any direction, one line each.
  std::ofstream((dir / "dirs.txt").string()) << "0 1 0\n1 0 0\n\n0 0 -2\n";
  const CliRun e = run("sh eval " + (dir / "bake" / "sh.json").string() + " --irradiance --dirs " +
                       (dir / "dirs.txt").string());
  ASSERT_EQ(e.exitCode, 0) << e.output;
  std::istringstream lines(e.output);
  int count = 0;
  for (double r1, g1, b1; lines >> r1 >> g1 >> b1; ++count) EXPECT_NEAR(g1, M_PI, 1e-6);
  EXPECT_EQ(count, 3);
  const CliRun exact = run("sh eval --exact --env " + test::sourcePath("envmaps/furnace.exr") +
                           " --irradiance --dirs " + (dir / "dirs.txt").string());
  ASSERT_EQ(exact.exitCode, 0) << exact.output;
  std::istringstream exactLines(exact.output);
  double r2, g2, b2;
  ASSERT_TRUE(exactLines >> r2 >> g2 >> b2);
  EXPECT_NEAR(g2, M_PI, 1e-5);  // horizon texels are supersampled
}

TEST(Cli, EvalMatchesTheExactIntegralWithinTheBakeReport) {
  // Order 8 on a soft map: SH irradiance agrees with the brute-force integral to a few percent.
  const auto dir = test::scratchDir();
  const std::string env = test::sourcePath("envmaps/city.exr");
  ASSERT_EQ(run("bake " + env + " --order 8 --format latlong --size 8 --normals 64 -q -o " +
                (dir / "b").string())
                .exitCode,
            0);
  std::ofstream((dir / "dirs.txt").string())
      << "0 1 0\n0 -1 0\n1 0 0\n-1 0 0\n0 0 1\n0 0 -1\n0.5 0.5 0.5\n";
  const CliRun fromSh = run("sh eval " + (dir / "b" / "sh.json").string() +
                                " --irradiance --dirs " + (dir / "dirs.txt").string(),
                            true);
  const CliRun exact = run(
      "sh eval --exact --env " + env + " --irradiance --dirs " + (dir / "dirs.txt").string(), true);
  ASSERT_EQ(fromSh.exitCode, 0) << fromSh.output;
  ASSERT_EQ(exact.exitCode, 0) << exact.output;
  std::istringstream a(fromSh.output), b(exact.output);
  int count = 0;
  for (glm::dvec3 x, y; a >> x.r >> x.g >> x.b && b >> y.r >> y.g >> y.b; ++count) {
    EXPECT_NEAR(x.g, y.g, 0.03 * y.g) << count;
  }
  EXPECT_EQ(count, 7);
}

TEST(Cli, OcclusionJsonHasEveryFieldAndBackendsAgreeOnAConvexMesh) {
  // A plane occludes nothing: every backend gives AO 1 and visibility 1 everywhere.
  const auto dir = test::scratchDir();
  const std::string mesh = (dir / "plane.obj").string();
  {
    std::ofstream obj(mesh);
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i) obj << "v " << i << " 0 " << -j << "\n";
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const int a = j * 5 + i + 1;
        obj << "f " << a << " " << a + 1 << " " << a + 6 << "\nf " << a << " " << a + 6 << " "
            << a + 5 << "\n";
      }
  }
  for (const char* backend : {"cpu", "brute", "reference"}) {
    const std::string out = (dir / (std::string(backend) + ".json")).string();
    const CliRun r = run("occlusion --mesh " + mesh + " --backend " + backend + " --rays 4 --env " +
                         test::sourcePath("envmaps/furnace.exr") + " --albedo 1 -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(readText(out));
    for (const char* field : {"vertices", "positions", "normals", "directions", "weights",
                              "visibility", "ao", "shading", "timing_ms", "stats"}) {
      EXPECT_TRUE(j.contains(field)) << backend << " " << field;
    }
    EXPECT_EQ(j["vertices"], 25);
    EXPECT_EQ(j["directions"].size(), 16u);
    EXPECT_TRUE(j["timing_ms"].contains("total"));
    for (const auto& a : j["ao"]) EXPECT_GE(a.get<double>(), 0.999) << backend;
    // White furnace: albedo 1 under radiance 1, nothing occluding: exit radiance 1.
    for (const auto& c : j["shading"]) EXPECT_NEAR(c[1].get<double>(), 1.0, 2e-3) << backend;
  }
}

TEST(Cli, CubemapInputsBakeFromTheirOwnTexels) {
  // The furnace baked to an EXR cube and to six face files, each baked again: a constant
  // cube projects onto L00 = sqrt(4 pi) exactly (exact texel solid angles), zero elsewhere.
  const auto dir = test::scratchDir();
  const std::string furnace = test::sourcePath("envmaps/furnace.exr");
  ASSERT_EQ(
      run("bake " + furnace + " --order 0 --format cube --size 8 -q -o " + (dir / "a").string())
          .exitCode,
      0);
  ASSERT_EQ(
      run("bake " + furnace + " --order 0 --format faces --size 8 -q -o " + (dir / "f").string())
          .exitCode,
      0);
  for (const std::string& input :
       {(dir / "a" / "radiance.exr").string(), (dir / "f" / "radiance_%s.exr").string()}) {
    const CliRun r =
        run("bake '" + input + "' --order 2 --format latlong --size 4 -o " + (dir / "b").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("cubemap of 8 px faces"), std::string::npos) << r.output;
    const sh::ShFile file = sh::readShJson(readText(dir / "b" / "sh.json"), "sh.json");
    EXPECT_NEAR(file.model.residual.coeffs[0].g, std::sqrt(4.0 * M_PI),
                1e-6);  // 1 is exact in half float
    for (std::size_t k = 1; k < file.model.residual.coeffs.size(); ++k)
      EXPECT_NEAR(file.model.residual.coeffs[k].g, 0.0, 1e-6);
    std::filesystem::remove_all(dir / "b");
  }
}

TEST(Cli, TheBakeRecordsItsMapByAnAbsolutePath) {
  // sh.json's source.file is how the viewer finds the bake's map (docs/viewer.md): a map
  // given by a relative path is recorded absolute, so that it is found from any directory.
  const auto dir = test::scratchDir();
  std::filesystem::create_directories(dir / "maps");
  std::filesystem::copy_file(test::sourcePath("envmaps/furnace.exr"), dir / "maps" / "furnace.exr");
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const CliRun r = run("bake maps/../maps/furnace.exr --order 0 --size 4 -q -o out");
  std::filesystem::current_path(before);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sh::ShFile file = sh::readShJson(readText(dir / "out" / "sh.json"), "sh.json");
  const std::filesystem::path recorded(file.sourceFile);
  EXPECT_TRUE(recorded.is_absolute()) << file.sourceFile;
  EXPECT_EQ(recorded, recorded.lexically_normal()) << file.sourceFile;
  EXPECT_TRUE(std::filesystem::equivalent(recorded, dir / "maps" / "furnace.exr"))
      << file.sourceFile;
}

// A map given to occlusion or render is lit as `envlight bake` at its defaults bakes it
// (docs/cli.md, Occlusion, "Lighting"), so that a render, the viewer and the bake agree;
// the order and extraction given by hand are what they say.
TEST(Cli, OcclusionAndRenderLightAMapAsItsBakeDoes) {
  const auto dir = test::scratchDir();
  const std::string studio = test::sourcePath("envmaps/studio.exr");
  ASSERT_EQ(run("bake " + studio + " -q -o " + (dir / "bake").string()).exitCode, 0);
  const nlohmann::json bake = nlohmann::json::parse(readText(dir / "bake" / "sh.json"));
  const int order = bake["order"].get<int>();
  const std::size_t lights = bake["lights"].size();
  ASSERT_GT(lights, 0u);  // studio's softbox and lamp: the choice is not the plain projection
  const std::string occlusion = "occlusion --scene torus --mode aniso --env " + studio;
  const CliRun r = run(occlusion + " -o " + (dir / "auto.json").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const nlohmann::json a = nlohmann::json::parse(readText(dir / "auto.json"));
  EXPECT_EQ(a["sh_order"].get<int>(), order);
  EXPECT_EQ(a["lights"].get<std::size_t>(), lights);
  const std::string chosen =
      "lit as `envlight bake` would bake it: SH order " + std::to_string(order);
  EXPECT_NE(r.output.find(chosen), std::string::npos) << r.output;
  ASSERT_EQ(
      run(occlusion + " --order 4 --extract-lights 1 -o " + (dir / "fixed.json").string()).exitCode,
      0);
  const nlohmann::json f = nlohmann::json::parse(readText(dir / "fixed.json"));
  EXPECT_EQ(f["sh_order"].get<int>(), 4);
  EXPECT_EQ(f["lights"].get<std::size_t>(), 1u);
  // Given options too are the bake's with them: the same shading as a render of that bake.
  ASSERT_EQ(
      run("bake " + studio + " --order 4 --extract-lights 1 -q -o " + (dir / "fixed-bake").string())
          .exitCode,
      0);
  ASSERT_EQ(run("occlusion --scene torus --mode aniso --sh " + (dir / "fixed-bake").string() +
                " -o " + (dir / "baked.json").string())
                .exitCode,
            0);
  const nlohmann::json b = nlohmann::json::parse(readText(dir / "baked.json"));
  ASSERT_EQ(b["shading"].size(), f["shading"].size());
  for (std::size_t i = 0; i < b["shading"].size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(f["shading"][i][c].get<double>(), b["shading"][i][c].get<double>(),
                  1e-6 * (1.0 + std::abs(b["shading"][i][c].get<double>())))
          << "vertex " << i;
  const CliRun render = run("render --scene torus --size 32x24 --backend cpu --env " + studio +
                            " -o " + (dir / "r.png").string());
  ASSERT_EQ(render.exitCode, 0) << render.output;
  EXPECT_NE(render.output.find(chosen), std::string::npos) << render.output;
  EXPECT_EQ(run(occlusion + " --extract-lights 5 -o " + (dir / "x.json").string()).exitCode, 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
}

TEST(Cli, FixNonFiniteLetsABrokenMapBake) {
  const auto dir = test::scratchDir();
  ImageRGB image(8, 4, glm::vec3(1.0f));
  image.at(3, 2).g = NAN;
  writeLinearImage((dir / "nan.exr").string(), image);
  const CliRun r =
      run("bake " + (dir / "nan.exr").string() +
          " --fix-nonfinite --order 1 --format latlong --size 4 -o " + (dir / "b").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("replaced 1 non-finite"), std::string::npos) << r.output;
  const sh::ShFile file = sh::readShJson(readText(dir / "b" / "sh.json"), "sh.json");
  EXPECT_NEAR(file.model.residual.coeffs[0].g, std::sqrt(4.0 * M_PI),
              1e-6);  // the constant map is whole again
}

TEST(Cli, AutoBakeDeringsWhereTheWindowCostsTheTolerance) {
  // city under the default window: the weakest Gaussian costs 2 % of mean irradiance error,
  // so the bake derings by the least irradiance change (sh/dering.h; 0.73 % against 0.78 %
  // with bands 0..2 kept) and meets 1 % with 25 coefficients; sh.json says so in "window"
  // and its factors are all ones.
  const auto dir = test::scratchDir();
  const CliRun r = run("bake " + test::sourcePath("envmaps/city.exr") +
                       " --order auto --extract-lights auto --format latlong --size 8 -q -o " +
                       (dir / "b").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("deringed by the least irradiance change"), std::string::npos)
      << r.output;
  const nlohmann::json j = nlohmann::json::parse(readText(dir / "b" / "sh.json"));
  EXPECT_EQ(j["window"]["kind"], "auto");
  EXPECT_EQ(j["window"]["deringed"], "least_irradiance_change");
  EXPECT_FALSE(j["window"].contains("deringed_above_band"));
  for (const auto& f : j["window"]["factors"]) EXPECT_EQ(f.get<double>(), 1.0);
  EXPECT_LE(j["report"]["irradiance_error"]["mean_relative"].get<double>(), 0.01);
  EXPECT_LE(j["report"]["irradiance_error"]["max_over_mean_irradiance"].get<double>(), 0.05);
  EXPECT_LE(j["window"]["factors"].size(), 5u);  // order <= 4: <= 25 coefficients
}

TEST(Cli, BatchBakesEachMapIntoItsFolderAndSkipsTheBrokenOnes) {
  // Two good maps (the furnace, radiance 1, and a constant 2) among a file that is no image
  // and a map with a NaN pixel: the good ones bake into OUT/<stem>/ with their closed-form
  // L00 = sqrt(4 pi) L, the bad ones are named, get no folder, and the exit code is 2.
  const auto dir = test::scratchDir();
  writeLinearImage((dir / "bright.exr").string(), ImageRGB(16, 8, glm::vec3(2.0f)));
  ImageRGB nan(16, 8, glm::vec3(1.0f));
  nan.at(3, 2).g = NAN;
  writeLinearImage((dir / "holes.exr").string(), nan);
  { std::ofstream((dir / "broken.exr").string()) << "not an image"; }
  const std::string out = (dir / "out").string();
  const CliRun r =
      run("bake " + test::sourcePath("envmaps/furnace.exr") + " " + (dir / "broken.exr").string() +
          " " + (dir / "bright.exr").string() + " " + (dir / "holes.exr").string() +
          " --order 0 --format latlong --size 4 --normals 64 -o " + out);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_EQ(test::filesIn(out), (std::vector<std::string>{"bright", "furnace"})) << r.output;
  for (const auto& [stem, radiance] : {std::pair{"furnace", 1.0}, std::pair{"bright", 2.0}}) {
    EXPECT_EQ(test::filesIn(dir / "out" / stem),
              (std::vector<std::string>{"irradiance.exr", "radiance.exr", "sh.json"}));
    const sh::ShFile file = sh::readShJson(readText(dir / "out" / stem / "sh.json"), "sh.json");
    EXPECT_NEAR(file.model.residual.coeffs[0].g, radiance * std::sqrt(4.0 * M_PI), 1e-6) << stem;
  }
  // The summary names every map; the failures say which file and what is wrong.
  EXPECT_NE(r.output.find("map "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("failed: " + (dir / "broken.exr").string()), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("failed: " + (dir / "holes.exr").string()), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("non-finite"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 of 4 maps baked"), std::string::npos) << r.output;

  // Two maps that would share a folder: a usage error before anything is baked.
  const CliRun same = run("bake " + (dir / "bright.exr").string() + " " +
                          (dir / "out" / "bright" / "radiance.exr").string() + " " +
                          (dir / "out" / "furnace" / "radiance.exr").string() + " --order 0 -o " +
                          (dir / "again").string());
  EXPECT_EQ(same.exitCode, 1) << same.output;
  EXPECT_NE(same.output.find("same file stem"), std::string::npos) << same.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "again"));
}

TEST(Cli, ALatLongMapThatIsNot2To1IsReadWithAWarningNamingItsSize) {
  const auto dir = test::scratchDir();
  writeLinearImage((dir / "wide.exr").string(), ImageRGB(10, 2, glm::vec3(1.0f)));
  const CliRun r = run("bake " + (dir / "wide.exr").string() +
                       " --order 0 --format latlong --size 4 -o " + (dir / "b").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("wide.exr: warning: 10x2 is not a 2:1 lat-long map"), std::string::npos)
      << r.output;
  // A 2:1 map gets none.
  writeLinearImage((dir / "right.exr").string(), ImageRGB(8, 4, glm::vec3(1.0f)));
  const CliRun ok = run("bake " + (dir / "right.exr").string() +
                        " --order 0 --format latlong --size 4 -o " + (dir / "c").string());
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_EQ(ok.output.find("2:1"), std::string::npos) << ok.output;
}

TEST(Cli, RectLightsAreEvaluatedBySHEval) {
  // A rect of radiance 2 filling all but a sliver of the sky above a black map, facing down:
  // sh eval --exact adds its exact irradiance, pi L up to the sliver at the horizon, and 0
  // facing away. (occlusion and render shade rect lights: polygon_light_cli_test.cpp.)
  const auto dir = test::scratchDir();
  writeLinearImage((dir / "black.exr").string(), ImageRGB(16, 8, glm::vec3(0.0f)));
  std::ofstream((dir / "rect.json").string())
      << R"({"lights": [{"type": "rect", "center": [0, 1, 0],)"
         R"( "axes": [[1000, 0, 0], [0, 0, 1000]], "intensity": 2}]})";
  std::ofstream((dir / "dirs.txt").string()) << "0 1 0\n0 -1 0\n";
  const CliRun e =
      run("sh eval --exact --env " + (dir / "black.exr").string() + " --lights " +
          (dir / "rect.json").string() + " --irradiance --dirs " + (dir / "dirs.txt").string());
  ASSERT_EQ(e.exitCode, 0) << e.output;
  std::istringstream lines(e.output);
  double r, g, b;
  ASSERT_TRUE(lines >> r >> g >> b);
  EXPECT_NEAR(g, 2.0 * M_PI, 2.0 * M_PI * 2e-3);  // all but 1e-3 sr of the sky
  ASSERT_TRUE(lines >> r >> g >> b);
  EXPECT_EQ(g, 0.0);  // facing down: below the horizon
}

TEST(Cli, InterruptedBakeLeavesNothingAndExits130) {
  // A long bake (auto order and lights over 4096 brute-force reference normals) interrupted once it
  // has started working (its first progress line, so a slow start-up under load cannot
  // race the signal): exit code 128 + SIGINT, a message, and no folder or temporary left.
  const auto dir = test::scratchDir();
  const std::string err = (dir / "err.txt").string();
  const std::string script =
      std::string(ENVLIGHT_CLI) + " bake " + test::sourcePath("envmaps/sky.exr") +
      " --order auto --extract-lights auto --normals 4096 --reference brute -o " +
      (dir / "out").string() + " 2>" + err + " & pid=$!; for i in $(seq 300); do [ -s " + err +
      " ] && break; sleep 0.05; done; sleep 0.2; kill -INT $pid; wait $pid; echo $?";
  FILE* pipe = popen(script.c_str(), "r");
  char buf[64] = {0};
  ASSERT_NE(std::fgets(buf, sizeof buf, pipe), nullptr);
  pclose(pipe);
  EXPECT_EQ(std::atoi(buf), 130);
  EXPECT_NE(readText(dir / "err.txt").find("interrupted"), std::string::npos);
  EXPECT_EQ(test::filesIn(dir), std::vector<std::string>{"err.txt"});
}

struct BadCase {
  std::string args;
  int exitCode;
  std::string message;
};

TEST(Cli, BadRequestsFailClearlyAndWriteNothing) {
  const auto dir = test::scratchDir();
  const std::string nanExr = (dir / "nan.exr").string();
  {
    ImageRGB image(8, 4, glm::vec3(1.0f));
    image.at(3, 2).g = NAN;
    writeLinearImage(nanExr, image);
  }
  const std::string tinyExr = (dir / "tiny.exr").string();
  writeLinearImage(tinyExr, ImageRGB(4, 2, glm::vec3(1.0f)));
  const std::string out = " -o " + (dir / "out.png").string();
  const std::vector<BadCase> cases = {
      {"frobnicate", 1, "frobnicate"},
      {"render --size 0x-5" + out, 1, "--size"},
      {"render --size 12" + out, 1, "WIDTHxHEIGHT"},
      {"render --albedo 3" + out, 1, "--albedo"},
      {"render --scene teapot" + out, 1, "teapot"},
      {"render -o " + (dir / "out.jpg").string(), 1, ".png"},
      {"render --env " + (dir / "missing.exr").string() + out, 2, "missing.exr: no such file"},
      {"render --env " + nanExr + out, 2, "non-finite"},
      {"render --mesh " + (dir / "missing.obj").string() + out, 2, "missing.obj"},
      {"render --frame 5 --size 8x8" + out, 1, "--frame"},
      {"render --size 8x8 -o " + (dir / "no/such/dir/out.png").string(), 3, "does not exist"},
      {"bake " + test::sourcePath("envmaps/furnace.exr") + " --order -3 -o " + (dir / "b").string(),
       1, "--order"},
      {"bake " + test::sourcePath("envmaps/furnace.exr") + " --order x -o " + (dir / "b").string(),
       1, "--order"},
      {"bake " + test::sourcePath("envmaps/furnace.exr") + " --window wobbly -o " +
           (dir / "b").string(),
       1, "--window"},
      {"bake " + test::sourcePath("envmaps/furnace.exr") + " --tolerance 200% -o " +
           (dir / "b").string(),
       1, "--tolerance"},
      {"bake " + test::sourcePath("envmaps/furnace.exr") + " --size 0 -o " + (dir / "b").string(),
       1, "--size"},
      {"bake " + tinyExr + " --order 8 -o " + (dir / "b").string(), 2, "highest it supports is 1"},
      {"bake " + nanExr + " -o " + (dir / "b").string(), 2, "non-finite"},
      {"bake " + test::sourcePath("envmaps/furnace.exr") + " --lights " +
           (dir / "none.json").string() + " -o " + (dir / "b").string(),
       2, "none.json: no such file"},
      {"bake " + test::sourcePath("envmaps/furnace.exr") + " --format latlong -o " +
           (dir / "no/such/b").string(),
       3, "no/such/b"},
      {"sh eval " + (dir / "missing.json").string() + " --dirs " + (dir / "d.txt").string(), 2,
       "no such file"},
      {"sh eval --exact --dirs x", 1, "--exact --env"},
      {"occlusion --scene torus --dirs 10 -o " + (dir / "o.json").string(), 1, "--dirs"},
      {"occlusion --scene torus --combine maybe -o " + (dir / "o.json").string(), 1, "--combine"},
      {"occlusion --scene torus --backend magic -o " + (dir / "o.json").string(), 1, "--backend"},
      {"occlusion --mesh " + (dir / "none.obj").string() + " -o " + (dir / "o.json").string(), 2,
       "none.obj"},
      {"occlusion --scene torus -o " + (dir / "no/such/o.json").string(), 3, "does not exist"},
      // An output that names a folder says so (it read "cannot write: Success").
      {"occlusion --scene torus -o " + dir.string(), 3, dir.string() + ": is a folder"},
  };
  for (const BadCase& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find("envlight: error: "), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_EQ(test::filesIn(dir), (std::vector<std::string>{"nan.exr", "tiny.exr"}));
}

}  // namespace
}  // namespace envlight
