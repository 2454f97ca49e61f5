// OpenEXR files read through OpenEXR itself (core/src/exr_file.cpp), checked against files
// written here with OpenEXR's own API: the sample types, channel sets and data windows
// OpenImageIO read before keep their values, and the content, not the name, picks the
// reader.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "envlight/core/cubemap_io.h"
#include "envlight/core/image_io.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

namespace fs = std::filesystem;

// Writes float channels (each width * height values, row-major over `window`) with
// OpenEXR; the file's channels are named by the map's keys.
void writeFloatExr(const std::string& path, const Imath::Box2i& window,
                   const std::map<std::string, std::vector<float>>& channels,
                   Imf::Envmap envmap = Imf::NUM_ENVMAPTYPES) {
  const int width = window.max.x - window.min.x + 1;
  Imf::Header header(window, window);
  if (envmap != Imf::NUM_ENVMAPTYPES) Imf::addEnvmap(header, envmap);
  Imf::FrameBuffer frame;
  for (const auto& [name, values] : channels) {
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    char* origin = const_cast<char*>(reinterpret_cast<const char*>(values.data()));
    const std::ptrdiff_t offset =
        (std::ptrdiff_t(window.min.y) * width + window.min.x) * std::ptrdiff_t(sizeof(float));
    frame.insert(name, Imf::Slice(Imf::FLOAT, origin - offset, sizeof(float),
                                  sizeof(float) * std::size_t(width)));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(window.max.y - window.min.y + 1);
}

const Imath::Box2i kTwoByOne(Imath::V2i(0, 0), Imath::V2i(1, 0));

TEST(ExrFile, FloatSamplesAreReadExactlyInRgbOrder) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "rgba.exr").string();
  // 1.0001 and 3e-9 have no half; the file stores A, B, G, R (alphabetical).
  writeFloatExr(
      path, kTwoByOne,
      {{"R", {1.0001f, 5.0f}}, {"G", {3e-9f, 6.0f}}, {"B", {-2.5f, 7.0f}}, {"A", {0.5f, 0.25f}}});
  const LoadedImage loaded = loadImage(path);
  EXPECT_EQ(loaded.format, "openexr");
  EXPECT_FALSE(loaded.wasDisplayEncoded);
  ASSERT_EQ(loaded.image.width, 2);
  ASSERT_EQ(loaded.image.height, 1);
  EXPECT_EQ(loaded.image.at(0, 0), glm::vec3(1.0001f, 3e-9f, -2.5f));
  EXPECT_EQ(loaded.image.at(1, 0), glm::vec3(5.0f, 6.0f, 7.0f));
}

TEST(ExrFile, LuminanceOnlyIsReadAsGrey) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "y.exr").string();
  writeFloatExr(path, kTwoByOne, {{"Y", {0.125f, 4.0f}}});
  const ImageRGB image = loadImage(path).image;
  EXPECT_EQ(image.at(0, 0), glm::vec3(0.125f));
  EXPECT_EQ(image.at(1, 0), glm::vec3(4.0f));
}

TEST(ExrFile, AnOffsetDataWindowIsReadFromItsFirstPixel) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "offset.exr").string();
  const Imath::Box2i window(Imath::V2i(-3, 10), Imath::V2i(-1, 11));  // 3 x 2
  std::vector<float> r(6), g(6), b(6);
  for (int i = 0; i < 6; ++i)
    r[std::size_t(i)] = float(i), g[std::size_t(i)] = 10.0f + float(i),
    b[std::size_t(i)] = 20.0f + float(i);
  writeFloatExr(path, window, {{"R", r}, {"G", g}, {"B", b}});
  const ImageRGB image = loadImage(path).image;
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.at(0, 0), glm::vec3(0.0f, 10.0f, 20.0f));
  EXPECT_EQ(image.at(2, 1), glm::vec3(5.0f, 15.0f, 25.0f));
}

TEST(ExrFile, TheEnvmapAttributeIsReported) {
  const auto dir = test::scratchDir();
  const std::string latlong = (dir / "latlong.exr").string(), cube = (dir / "cube.exr").string();
  const Imath::Box2i oneBySix(Imath::V2i(0, 0), Imath::V2i(0, 5));
  const std::vector<float> six(6, 1.0f);
  writeFloatExr(latlong, kTwoByOne, {{"R", {1, 1}}, {"G", {1, 1}}, {"B", {1, 1}}},
                Imf::ENVMAP_LATLONG);
  writeFloatExr(cube, oneBySix, {{"R", six}, {"G", six}, {"B", six}}, Imf::ENVMAP_CUBE);
  EXPECT_EQ(readEnvmapAttribute(latlong), EnvmapAttribute::LatLong);
  EXPECT_EQ(readEnvmapAttribute(cube), EnvmapAttribute::Cube);
  EXPECT_TRUE(detectCubemapLayout(latlong).latLong);
  EXPECT_EQ(detectCubemapLayout(cube).layout, CubeLayout::Stacked);
}

TEST(ExrFile, TheContentNotTheNamePicksTheReader) {
  const auto dir = test::scratchDir();
  ImageRGB image(2, 1);
  image.at(0, 0) = {0.5f, 2.0f, 8.0f};
  image.at(1, 0) = {1.0f, 0.0f, 0.25f};
  writeLinearImage((dir / "a.exr").string(), image);
  fs::copy_file(dir / "a.exr", dir / "exr-named.png");
  const LoadedImage exr = loadImage((dir / "exr-named.png").string());
  EXPECT_EQ(exr.format, "openexr");
  EXPECT_EQ(exr.image.pixels, image.pixels);

  // 8-bit 0 and 255 are 0 and 1 after linearisation, exactly.
  ImageRGB encoded(2, 1);
  encoded.at(0, 0) = {0.0f, 1.0f, 1.0f};
  encoded.at(1, 0) = {1.0f, 0.0f, 0.0f};
  writeDisplayImage((dir / "b.png").string(), encoded);
  fs::copy_file(dir / "b.png", dir / "png-named.exr");
  const LoadedImage png = loadImage((dir / "png-named.exr").string());
  EXPECT_EQ(png.format, "png");
  EXPECT_TRUE(png.wasDisplayEncoded);
  EXPECT_EQ(png.image.pixels, encoded.pixels);
}

TEST(ExrFile, AnyCaseOfTheExtensionWritesOpenExr) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "UPPER.EXR").string();
  writeLinearImage(path, ImageRGB(3, 2, glm::vec3(0.75f)));
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {};
  in.read(reinterpret_cast<char*>(magic), 4);
  EXPECT_EQ(magic[0], 0x76);  // OpenEXR's magic number, 20000630 little-endian
  EXPECT_EQ(magic[1], 0x2f);
  EXPECT_EQ(magic[2], 0x31);
  EXPECT_EQ(magic[3], 0x01);
  EXPECT_EQ(loadImage(path).image.pixels, std::vector<glm::vec3>(6, glm::vec3(0.75f)));
}

}  // namespace
}  // namespace envlight
