// `envlight render` as a user meets it: PNG through OCIO views, EXR scene-linear, frame
// sequences, the camera, every shading mode, --sh from a bake folder, clear errors.
#include <gtest/gtest.h>

#include <cstdlib>

#include <cmath>
#include <fstream>
#include <map>

#include <glm/common.hpp>

#include "envlight/color/display_transform.h"
#include "envlight/core/image_io.h"
#include "tests/cli/cli_run.h"
#include "tests/image_metrics.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

using test::maxDifference;
using test::meanLuminance;
using test::runCli;

float srgbEncode(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// The PNG's 8-bit display values (loadImage linearises 8-bit sRGB; undo it exactly).
ImageRGB displayValues(const std::string& png) {
  ImageRGB image = loadImage(png).image;
  for (glm::vec3& p : image.pixels)
    p = glm::vec3(srgbEncode(p.x), srgbEncode(p.y), srgbEncode(p.z));
  return image;
}

// A fixed exposure: these tests compare against transforms at exposure 0 (auto exposure
// has its own test).
const std::string kSmall = " --scene torus --size 96x64 --backend cpu --exposure 0";

TEST(RenderCommand, PngIsTheOcioViewOfTheSceneLinearExr) {
  const auto dir = test::scratchDir();
  const std::string png = (dir / "aces.png").string(), exr = (dir / "aces.exr").string();
  const test::CliRun r =
      runCli("render" + kSmall + " --view 'ACES 1.0 SDR-video' -o " + png + " --exr " + exr);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("ACES 1.0 SDR-video"), std::string::npos) << r.output;
  const ImageRGB linear = loadImage(exr).image;
  const ImageRGB expected = color::applyDisplayTransform(color::ColorConfig::builtin(),
                                                         {.view = "ACES 1.0 SDR-video"}, linear);
  // 8-bit rounding (half a step) plus the EXR's half-float rounding.
  EXPECT_LE(maxDifference(displayValues(png), expected), 1.0 / 255.0);
}

TEST(RenderCommand, ViewsDifferAndRawIsUnencoded) {
  const auto dir = test::scratchDir();
  std::vector<ImageRGB> images;
  for (const std::string view : {"Standard (sRGB)", "ACES 1.0 SDR-video", "Raw"}) {
    const std::string png = (dir / "view.png").string();
    const test::CliRun r = runCli("render" + kSmall + " --view '" + view + "' -o " + png);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    images.push_back(displayValues(png));
  }
  EXPECT_GT(maxDifference(images[0], images[1]), 0.05);
  // Raw writes scene-linear values: darker than the sRGB-encoded view in the mid-tones.
  EXPECT_LT(meanLuminance(images[2]), meanLuminance(images[0]));
}

TEST(RenderCommand, EveryModeIsFiniteAndNotFlatAndAnisoIsDarkerThanNone) {
  const auto dir = test::scratchDir();
  std::map<std::string, double> mean;
  for (const std::string mode : {"none", "ao", "aniso", "reference"}) {
    const std::string exr = (dir / (mode + ".exr")).string();
    const test::CliRun r =
        runCli("render --scene shapes --size 96x64 --backend cpu --rays 4 --mode " + mode +
               " --camera 30,35 -o " + exr);
    ASSERT_EQ(r.exitCode, 0) << mode << "\n" << r.output;
    const ImageRGB image = loadImage(exr).image;
    float lo = 1e30f, hi = -1e30f;
    for (const glm::vec3& p : image.pixels) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << mode;
      lo = std::min(lo, p.y);
      hi = std::max(hi, p.y);
    }
    EXPECT_GT(hi - lo, 0.05f) << mode << " is flat";
    mean[mode] = meanLuminance(image);
  }
  EXPECT_LT(mean["aniso"], mean["none"] * 0.98);
  EXPECT_LT(mean["ao"], mean["none"] * 0.98);
  EXPECT_LT(mean["reference"], mean["none"] * 0.98);
}

// Relative to the brightest channel of `b`: the images' scale.
double relativeMaxDifference(const ImageRGB& a, const ImageRGB& b) {
  double peak = 0.0;
  for (const glm::vec3& p : b.pixels)
    peak = std::max({peak, double(p.x), double(p.y), double(p.z)});
  return maxDifference(a, b) / std::max(peak, 1e-30);
}

// The GPU backend draws the pipeline's own position and radiance buffers (no read-back):
// the image is the CPU backend's, to the shading's 1e-3 and the EXR's half floats. The
// skinned tube half bent: the pose comes from the GPU deform pass too.
TEST(RenderCommand, GpuPipelineBuffersDrawTheCpuImage) {
  const auto dir = test::scratchDir();
  std::map<std::string, ImageRGB> image;
  for (const std::string backend : {"cpu", "gpu"}) {
    const std::string exr = (dir / (backend + ".exr")).string();
    const test::CliRun r =
        runCli("render --scene bending-tube --frame 30 --size 96x64 --camera 20,25 --backend " +
               backend + " -o " + exr);
    ASSERT_EQ(r.exitCode, 0) << backend << "\n" << r.output;
    image[backend] = loadImage(exr).image;
  }
  EXPECT_LE(relativeMaxDifference(image["gpu"], image["cpu"]), 3e-3);
}

// The paper's lighting path (a radiance cube sampled per direction) against the SH path:
// the same image to the cube's interpolation error (tests/occlusion/cube_lighting_test:
// ~1e-3 at 32 texels), on both backends alike; a bad path is a usage error.
TEST(RenderCommand, CubeLightingPathMatchesTheShPath) {
  const auto dir = test::scratchDir();
  std::map<std::string, ImageRGB> image;
  for (const std::string run : {"sh cpu", "cube cpu", "cube gpu"}) {
    const std::string path = run.substr(0, run.find(' ')), backend = run.substr(run.find(' ') + 1);
    const std::string exr = (dir / (path + "-" + backend + ".exr")).string();
    const test::CliRun r = runCli("render --scene torus --size 96x64 --lighting " + path +
                                  " --backend " + backend + " -o " + exr);
    ASSERT_EQ(r.exitCode, 0) << run << "\n" << r.output;
    image[run] = loadImage(exr).image;
  }
  EXPECT_LE(relativeMaxDifference(image["cube cpu"], image["sh cpu"]), 5e-3);
  EXPECT_GT(relativeMaxDifference(image["cube cpu"], image["sh cpu"]), 0.0)
      << "the cube was not used";
  EXPECT_LE(relativeMaxDifference(image["cube gpu"], image["cube cpu"]), 3e-3);
  const test::CliRun bad =
      runCli("render --scene torus --lighting probes -o " + (dir / "x.png").string());
  EXPECT_EQ(bad.exitCode, 1) << bad.output;
  EXPECT_NE(bad.output.find("--lighting"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST(RenderCommand, FramesWriteANumberedSequenceOfTheAnimation) {
  const auto dir = test::scratchDir();
  const test::CliRun r = runCli(
      "render --scene twisting-torus --size 64x48 --backend cpu --frame 2 --frames 3 --stats -o " +
      (dir / "seq.###.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("frames/s"), std::string::npos) << r.output;
  EXPECT_EQ(test::filesIn(dir),
            (std::vector<std::string>{"seq.002.png", "seq.003.png", "seq.004.png"}));
  EXPECT_GT(maxDifference(displayValues((dir / "seq.002.png").string()),
                          displayValues((dir / "seq.004.png").string())),
            0.02);
}

TEST(RenderCommand, CameraMovesTheViewAndShFolderLights) {
  const auto dir = test::scratchDir();
  ASSERT_EQ(runCli("bake " + test::sourcePath("envmaps/sky.exr") + " --order 3 --out " +
                   (dir / "bake").string())
                .exitCode,
            0);
  const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string();
  const test::CliRun ra =
      runCli("render" + kSmall + " --sh " + (dir / "bake").string() + " -o " + a);
  ASSERT_EQ(ra.exitCode, 0) << ra.output;
  ASSERT_EQ(runCli("render" + kSmall + " --sh " + (dir / "bake").string() +
                   " --camera 200,-30,60 -o " + b)
                .exitCode,
            0);
  EXPECT_GT(maxDifference(displayValues(a), displayValues(b)), 0.1);
}

TEST(RenderCommand, BadViewCameraOrConfigFailClearlyAndWriteNothing) {
  const auto dir = test::scratchDir();
  const std::string out = " -o " + (dir / "out.png").string();
  struct Case {
    std::string args;
    int exitCode;
    std::string message;
    std::string environment = {};
  };
  const std::string broken = (dir / "broken.ocio").string();
  std::ofstream(broken) << "ocio_profile_version: 2.1\nroles: [\n";
  for (const Case& c : std::vector<Case>{
           {"render" + kSmall + " --view Filmic" + out, 1,
            "valid: 'ACES 1.0 SDR-video', 'Standard (sRGB)', 'Raw'"},
           {"render" + kSmall + " --display P3" + out, 1, "unknown OCIO display 'P3'"},
           {"render" + kSmall + " --look Punchy" + out, 1, "unknown OCIO look"},
           {"render" + kSmall + " --camera 10" + out, 1, "--camera"},
           {"render" + kSmall + " --camera 10,95" + out, 1, "elevation"},
           {"render" + kSmall + " --camera a,b" + out, 1, "--camera"},
           {"render" + kSmall + " --gamma 0" + out, 1, "--gamma"},
           {"render" + kSmall + " --frames 3" + out, 1, "'#'"},
           {"render" + kSmall + " --backend cuda" + out, 1, "--backend"},
           {"render" + kSmall + out, 2, "broken.ocio", "OCIO=" + broken},
       }) {
    const test::CliRun r = runCli(c.args, false, c.environment);
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(test::filesIn(dir), std::vector<std::string>{"broken.ocio"}) << c.args;
  }
}

TEST(RenderCommand, QualityChoosesAndReportsTheCheapestConfiguration) {
  const auto dir = test::scratchDir();
  const test::CliRun r =
      runCli("render --scene torus --size 64x48 --backend cpu --env " +
             test::sourcePath("envmaps/sky.exr") + " --quality 5% -o " + (dir / "q.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("lit as `envlight bake --tolerance 5%` would bake it: SH order"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("quality 5%: occlusion"), std::string::npos) << r.output;
  const test::CliRun both =
      runCli("render" + kSmall + " --quality 2% --lod 1 -o " + (dir / "x.png").string());
  EXPECT_EQ(both.exitCode, 1) << both.output;
  EXPECT_NE(both.output.find("--quality"), std::string::npos) << both.output;
  const test::CliRun bad =
      runCli("render" + kSmall + " --quality 200% -o " + (dir / "x.png").string());
  EXPECT_EQ(bad.exitCode, 1) << bad.output;
  EXPECT_EQ(test::filesIn(dir), std::vector<std::string>{"q.png"});
}

// On an animation, --quality also chooses how often to re-shade (the update interval)
// and the CPU loop shades exactly that often.
TEST(RenderCommand, QualityChoosesTheUpdateIntervalOfAnAnimation) {
  const auto dir = test::scratchDir();
  const test::CliRun r = runCli(
      "render --scene twisting-torus --quality 40% --frames 8 --stats --size 64x48 "
      "--backend cpu -o " +
      (dir / "f.#.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::size_t at = r.output.find("updates shade every ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const int every = std::atoi(r.output.c_str() + at + std::string("updates shade every ").size());
  ASSERT_GE(every, 2) << "a 40 % tolerance allows reuse on the slowly twisting torus\n" << r.output;
  const int shaded = (8 + every - 1) / every;
  EXPECT_NE(r.output.find("shaded " + std::to_string(shaded) + " of 8 frames (every " +
                          std::to_string(every) + ")"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(test::filesIn(dir).size(), 8u);
}

TEST(RenderCommand, InfoWritesTheOcioConfigForOtherTools) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "envlight.ocio").string();
  const test::CliRun r = runCli("info --write-ocio-config " + path);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const color::ColorConfig written = color::ColorConfig::fromFile(path);
  EXPECT_EQ(written.views("sRGB"), color::ColorConfig::builtin().views("sRGB"));
  // And $OCIO pointing at it is what `info` then reports.
  const test::CliRun info = runCli("info", false, "OCIO=" + path);
  EXPECT_NE(info.output.find("OCIO config " + path), std::string::npos) << info.output;
}

// The number after `key` in the command's output ("auto exposure: -2.2 EV").
double numberAfter(const std::string& output, const std::string& key) {
  const std::size_t at = output.find(key);
  return at == std::string::npos ? std::nan("") : std::atof(output.c_str() + at + key.size());
}

// Auto exposure puts the lit mesh's log-average at mid-grey: the same scene under a map
// four times as bright is the same picture, two stops darker in EV.
TEST(RenderCommand, AutoExposureGivesTheSameImageUnderAMapScaledByFour) {
  const auto dir = test::scratchDir();
  ImageRGB map = loadImage(test::sourcePath("envmaps/studio.exr")).image;
  for (glm::vec3& p : map.pixels) p *= 4.0f;
  const std::string bright = (dir / "studio4.exr").string();
  writeLinearImage(bright, map);
  const std::string base = " --scene torus --size 96x64 --backend cpu --stats";
  const test::CliRun a =
      runCli("render" + base + " --env " + test::sourcePath("envmaps/studio.exr") + " -o " +
             (dir / "a.png").string());
  const test::CliRun b =
      runCli("render" + base + " --env " + bright + " -o " + (dir / "b.png").string());
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  const double evA = numberAfter(a.output, "auto exposure: "),
               evB = numberAfter(b.output, "auto exposure: ");
  EXPECT_NEAR(evB - evA, -2.0, 1e-3) << a.output << b.output;
  // The same display image, to the 8-bit rounding (and the map's half-float rounding).
  EXPECT_LE(maxDifference(displayValues((dir / "a.png").string()),
                          displayValues((dir / "b.png").string())),
            1.5 / 255.0);
  // And not blown out: the mesh's key is mid-grey, so the mean is well inside the range.
  const double mean = meanLuminance(displayValues((dir / "a.png").string()));
  EXPECT_GT(mean, 0.05);
  EXPECT_LT(mean, 0.7);
}

// A lighting turntable: the occlusion of a static mesh once, each frame re-shaded from it
// (the turned lights queried again), equal to single renders at the frames' angles.
TEST(RenderCommand, TurntableFramesEqualSingleRendersAtTheSameAngles) {
  const auto dir = test::scratchDir();
  const test::CliRun tt = runCli("render" + kSmall + " --env-rotate 0:90 --frames 3 --stats -o " +
                                 (dir / "tt.#.exr").string());
  ASSERT_EQ(tt.exitCode, 0) << tt.output;
  EXPECT_NE(tt.output.find("occlusion: computed once for all 3 frames"), std::string::npos)
      << tt.output;
  EXPECT_EQ(test::filesIn(dir), (std::vector<std::string>{"tt.0.exr", "tt.1.exr", "tt.2.exr"}));
  for (const auto& [frame, degrees] : {std::pair{0, "0"}, {1, "30"}, {2, "60"}}) {
    const std::string single = (dir / ("single" + std::to_string(frame) + ".exr")).string();
    const test::CliRun r = runCli("render" + kSmall + " --env-rotate " + degrees + " -o " + single);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_LE(
        maxDifference(loadImage((dir / ("tt." + std::to_string(frame) + ".exr")).string()).image,
                      loadImage(single).image),
        1e-4)
        << "frame " << frame;
  }
  // The GPU pipeline's turntable (relit live: setLighting, reshade) draws the same frames
  // as the CPU's, as its single frames do (GpuPipelineBuffersDrawTheCpuImage).
  const test::CliRun gpu = runCli(
      "render --scene torus --size 96x64 --backend gpu --exposure 0 --env-rotate 0:90 "
      "--frames 3 --stats -o " +
      (dir / "gpu.#.exr").string());
  ASSERT_EQ(gpu.exitCode, 0) << gpu.output;
  EXPECT_NE(gpu.output.find("computed once for all frames; 2 frames relit"), std::string::npos)
      << gpu.output;
  for (int frame = 0; frame < 3; ++frame) {
    const ImageRGB cpu = loadImage((dir / ("tt." + std::to_string(frame) + ".exr")).string()).image;
    const ImageRGB onGpu =
        loadImage((dir / ("gpu." + std::to_string(frame) + ".exr")).string()).image;
    EXPECT_LE(relativeMaxDifference(onGpu, cpu), 3e-3) << "frame " << frame;
  }
  // The frames differ: the environment does turn.
  EXPECT_GT(maxDifference(loadImage((dir / "tt.0.exr").string()).image,
                          loadImage((dir / "tt.2.exr").string()).image),
            0.01);
  const test::CliRun bad =
      runCli("render" + kSmall + " --env-rotate 10:x -o " + (dir / "bad.png").string());
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("--env-rotate: '10:x' is not A or A:B in degrees"), std::string::npos)
      << bad.output;
  const test::CliRun skinned =
      runCli("render --scene bending-tube --size 16x16 --ground -o " + (dir / "bad.png").string());
  EXPECT_EQ(skinned.exitCode, 1);
  EXPECT_NE(skinned.output.find("--ground"), std::string::npos) << skinned.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
}

}  // namespace
}  // namespace envlight
