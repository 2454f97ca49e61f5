#include "envlight/core/image_io.h"

#include <gtest/gtest.h>

#include <fstream>

#include "envlight/core/error.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

TEST(ImageIo, BundledFurnaceIsConstantOne) {
  const LoadedImage loaded = loadImage(test::sourcePath("envmaps/furnace.exr"));
  EXPECT_EQ(loaded.format, "openexr");
  EXPECT_FALSE(loaded.wasDisplayEncoded);
  ASSERT_EQ(loaded.image.width, 64);
  ASSERT_EQ(loaded.image.height, 32);
  for (const glm::vec3& p : loaded.image.pixels) EXPECT_EQ(p, glm::vec3(1.0f));
}

TEST(ImageIo, BundledEnvironmentsLoad) {
  for (const char* name : {"studio", "sky", "city", "park"}) {
    const LoadedImage loaded = loadImage(test::sourcePath(std::string("envmaps/") + name + ".exr"));
    EXPECT_EQ(loaded.image.width, 512) << name;
    EXPECT_EQ(loaded.image.height, 256) << name;
  }
}

TEST(ImageIo, ExrRoundTripsHalfPrecision) {
  const auto dir = test::scratchDir();
  ImageRGB image(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) image.at(x, y) = {0.25f * x, 1024.0f * y, -0.5f};
  writeLinearImage((dir / "a.exr").string(), image);
  const ImageRGB back = loadImage((dir / "a.exr").string()).image;
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    EXPECT_EQ(back.pixels[i], image.pixels[i]);                      // exact in half
  EXPECT_EQ(test::filesIn(dir), std::vector<std::string>{"a.exr"});  // no temporary left
}

TEST(ImageIo, PngIsReadAsSrgbAndLinearisedWithAWarning) {
  const auto dir = test::scratchDir();
  ImageRGB encoded(2, 1);
  encoded.at(0, 0) = glm::vec3(0.0f);
  encoded.at(1, 0) = glm::vec3(1.0f);
  writeDisplayImage((dir / "a.png").string(), encoded);
  const LoadedImage loaded = loadImage((dir / "a.png").string());
  EXPECT_TRUE(loaded.wasDisplayEncoded);
  EXPECT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.image.at(1, 0), glm::vec3(1.0f));
}

TEST(ImageIo, MissingTruncatedAndGarbageFilesAreInputErrors) {
  const auto dir = test::scratchDir();
  EXPECT_EQ(test::errorKindOf([&] { loadImage((dir / "missing.exr").string()); }),
            ErrorKind::Input);
  {
    std::ifstream in(test::sourcePath("envmaps/studio.exr"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream((dir / "truncated.exr").string(), std::ios::binary)
        << bytes.substr(0, bytes.size() / 3);
    std::ofstream((dir / "garbage.exr").string(), std::ios::binary) << "not an image at all";
  }
  EXPECT_EQ(test::errorKindOf([&] { loadImage((dir / "truncated.exr").string()); }),
            ErrorKind::Input);
  EXPECT_EQ(test::errorKindOf([&] { loadImage((dir / "garbage.exr").string()); }),
            ErrorKind::Input);
  try {
    loadImage((dir / "garbage.exr").string());
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), (dir / "garbage.exr").string());
  }
}

TEST(ImageIo, UnwritableFolderIsARuntimeErrorAndWritesNothing) {
  const auto dir = test::scratchDir();
  EXPECT_EQ(test::errorKindOf([&] {
              writeLinearImage((dir / "no" / "such" / "a.exr").string(), ImageRGB(1, 1));
            }),
            ErrorKind::Runtime);
  EXPECT_TRUE(test::filesIn(dir).empty());
}

}  // namespace
}  // namespace envlight
