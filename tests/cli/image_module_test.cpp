// The OpenImageIO module (core/oiio/envlight_oiio_abi.h) from the user's side: EXR work
// never needs it, and when it cannot be loaded a non-EXR image fails with a runtime error
// (exit 3) naming the image and the module, writes nothing, and `envlight info` still runs.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "envlight/core/cubemap_io.h"
#include "envlight/core/image_io.h"
#include "tests/cli/cli_run.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

const std::string kNoModule = "ENVLIGHT_OIIO_MODULE=/nonexistent/envlight_oiio.so";

TEST(ImageModule, ExrWorkNeedsNoOpenImageIoModule) {
  const auto dir = test::scratchDir();
  const test::CliRun r =
      test::runCli("bake " + test::sourcePath("envmaps/furnace.exr") +
                       " --order 1 --format cube --size 4 -o " + (dir / "b").string(),
                   false, kNoModule);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(test::filesIn(dir / "b"),
            (std::vector<std::string>{"irradiance.exr", "radiance.exr", "sh.json"}));
  EXPECT_EQ(readEnvmapAttribute((dir / "b" / "radiance.exr").string()), EnvmapAttribute::Cube);
}

TEST(ImageModule, AMissingModuleFailsReadingAPngNamingItAndTheModule) {
  const auto dir = test::scratchDir();
  const std::string png = (dir / "map.png").string();
  writeDisplayImage(png, ImageRGB(8, 4, glm::vec3(0.5f)));  // this process has the module
  const test::CliRun r =
      test::runCli("bake " + png + " --order 1 -o " + (dir / "b").string(), false, kNoModule);
  EXPECT_EQ(r.exitCode, 3) << r.output;
  for (const char* text : {"map.png: ", "OpenImageIO module", "envlight_oiio.so",
                           "ENVLIGHT_OIIO_MODULE", "/nonexistent/envlight_oiio.so (absent)"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << text << "\n" << r.output;
  }
  EXPECT_EQ(test::filesIn(dir), std::vector<std::string>{"map.png"});  // no output folder
}

TEST(ImageModule, AMissingModuleFailsWritingAPngAndLeavesNoFile) {
  const auto dir = test::scratchDir();
  const std::string out = (dir / "r.png").string();
  const test::CliRun r =
      test::runCli("render --scene torus --size 8x8 -o " + out, false, kNoModule);
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("r.png: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("OpenImageIO module"), std::string::npos) << r.output;
  EXPECT_TRUE(test::filesIn(dir).empty());
}

TEST(ImageModule, InfoSaysWhenTheModuleIsMissing) {
  const test::CliRun with = test::runCli("info", true);
  EXPECT_EQ(with.exitCode, 0) << with.output;
  const OpenImageIoModule oiio = openImageIoModule();
  EXPECT_NE(with.output.find("OpenImageIO " + oiio.version + " (" + oiio.path + ")"),
            std::string::npos)
      << with.output;
  const test::CliRun without = test::runCli("info", true, kNoModule);
  EXPECT_EQ(without.exitCode, 0) << without.output;
  EXPECT_NE(without.output.find("OpenImageIO not available"), std::string::npos) << without.output;
}

}  // namespace
}  // namespace envlight
