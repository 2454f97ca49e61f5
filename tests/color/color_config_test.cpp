// envlight's own OCIO config: the names the CLI and viewer promise, validation, $OCIO.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "envlight/color/color_config.h"
#include "envlight/core/error.h"
#include "tests/test_paths.h"

namespace envlight::color {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(ColorConfig, BuiltinHasTheSrgbDisplayAndItsViews) {
  const ColorConfig config = ColorConfig::builtin();
  EXPECT_EQ(config.source(), "envlight builtin");
  EXPECT_EQ(config.defaultDisplay(), "sRGB");
  const std::vector<std::string> views = config.views("sRGB");
  EXPECT_TRUE(contains(views, "ACES 1.0 SDR-video"));
  EXPECT_TRUE(contains(views, "Standard (sRGB)"));
  EXPECT_TRUE(contains(views, "Raw"));
  // The default rolls highlights off (a first picture that is not clipped).
  EXPECT_EQ(config.defaultView("sRGB"), "ACES 1.0 SDR-video");
  EXPECT_TRUE(contains(config.looks(), "ACES 1.3 Reference Gamut Compression"));
}

TEST(ColorConfig, ResolveFillsDefaultsAndRejectsUnknownNames) {
  const ColorConfig config = ColorConfig::builtin();
  const ViewSettings resolved = config.resolve({});
  EXPECT_EQ(resolved.display, "sRGB");
  EXPECT_EQ(resolved.view, "ACES 1.0 SDR-video");
  try {
    config.resolve({.display = "sRGB", .view = "Filmic"});
    FAIL() << "an unknown view must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(std::string(e.what()).find("ACES 1.0 SDR-video"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::errorKindOf([&] { config.resolve({.display = "P3"}); }), ErrorKind::Usage);
  EXPECT_EQ(test::errorKindOf([&] { config.resolve({.look = "Punchy"}); }), ErrorKind::Usage);
  EXPECT_EQ(test::errorKindOf([&] { config.resolve({.gamma = 0.0f}); }), ErrorKind::Usage);
}

TEST(ColorConfig, SerialisedConfigLoadsBackFromAFile) {
  const std::filesystem::path dir = test::scratchDir();
  const std::string path = (dir / "envlight.ocio").string();
  std::ofstream(path) << ColorConfig::builtin().serialize();
  const ColorConfig reloaded = ColorConfig::fromFile(path);
  EXPECT_EQ(reloaded.source(), path);
  EXPECT_EQ(reloaded.views("sRGB"), ColorConfig::builtin().views("sRGB"));
}

TEST(ColorConfig, OcioVariableReplacesTheBuiltinConfig) {
  const std::filesystem::path dir = test::scratchDir();
  const std::string path = (dir / "other.ocio").string();
  std::ofstream(path) << ColorConfig::builtin().serialize();
  ::setenv("OCIO", path.c_str(), 1);
  EXPECT_EQ(ColorConfig::fromEnvironment().source(), path);
  ::setenv("OCIO", "", 1);
  EXPECT_EQ(ColorConfig::fromEnvironment().source(), "envlight builtin");
  ::unsetenv("OCIO");
}

TEST(ColorConfig, MissingOrBrokenConfigIsAnInputErrorNamingTheFile) {
  const std::filesystem::path dir = test::scratchDir();
  const std::string missing = (dir / "missing.ocio").string();
  try {
    ColorConfig::fromFile(missing);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.subject(), missing);
  }
  const std::string broken = (dir / "broken.ocio").string();
  std::ofstream(broken) << "ocio_profile_version: 2.1\ncolorspaces: [this is not\n";
  EXPECT_EQ(test::errorKindOf([&] { ColorConfig::fromFile(broken); }), ErrorKind::Input);
}

}  // namespace
}  // namespace envlight::color
