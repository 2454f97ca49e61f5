#include "envlight/core/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "envlight/core/atomic_file.h"
#include "envlight/core/error.h"

namespace envlight {

namespace {

// IEC 61966-2-1 sRGB EOTF.
float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

std::string oiioError(const OIIO::ImageInput* in) {
  std::string msg = in ? in->geterror() : OIIO::geterror();
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  return msg.empty() ? "unknown OpenImageIO error" : msg;
}

void writeWithOiio(const std::string& path, int width, int height, OIIO::TypeDesc storage,
                   const float* rgb) {
  AtomicFile file(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throwRuntimeError(path, "no image writer for this file extension: " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, 3, storage);
  if (!out->open(file.tempPath(), spec)) throwRuntimeError(path, out->geterror());
  if (!out->write_image(OIIO::TypeDesc::FLOAT, rgb)) throwRuntimeError(path, out->geterror());
  if (!out->close()) throwRuntimeError(path, out->geterror());
  file.commit();
}

[[noreturn]] void throwTooLarge(const std::string& path, std::int64_t width, std::int64_t height) {
  // What loading it would take: the RGB float image (the file's other channels are never
  // held in memory, see loadImage).
  const double gib = double(width) * double(height) * sizeof(glm::vec3) / double(1 << 30);
  char need[32];
  std::snprintf(need, sizeof need, "%.1f", gib);
  throwInputError(path, "image is " + std::to_string(width) + "x" + std::to_string(height) +
                            ", needing " + need + " GiB; the limit is " +
                            std::to_string(kMaxImagePixels) + " pixels (16384x8192)");
}

// OpenEXR 3.1 allocates (and clears) whatever size a header attribute declares before
// reading it, so a 100-byte file declaring a 2 GB string takes seconds and gigabytes.
// The attribute sizes are checked against the file first: name\0 type\0 int32 size
// (little-endian, as OpenEXR writes) then the value; a header ends with an empty name.
// Anything else odd is left to OpenEXR to report.
void checkExrHeader(const std::string& path, std::uintmax_t fileSize) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), sizeof head)) return;
  if (head[0] != 0x76 || head[1] != 0x2f || head[2] != 0x31 || head[3] != 0x01)
    return;                                      // not OpenEXR
  const bool multipart = (head[5] & 0x10) != 0;  // version flag bit 12
  auto readName = [&](std::string& s) {
    s.clear();
    for (char c; in.get(c);) {
      if (c == '\0') return true;
      if (s.size() >= 255) return false;
      s += c;
    }
    return false;
  };
  for (int header = 0; header < 1000; ++header) {
    for (int attribute = 0; attribute < 10000; ++attribute) {
      std::string name, type;
      if (!readName(name)) return;
      if (name.empty()) break;  // the end of this header
      unsigned char bytes[4];
      if (!readName(type) || !in.read(reinterpret_cast<char*>(bytes), 4)) return;
      const std::int64_t size =
          std::int32_t(std::uint32_t(bytes[0]) | std::uint32_t(bytes[1]) << 8 |
                       std::uint32_t(bytes[2]) << 16 | std::uint32_t(bytes[3]) << 24);
      const std::int64_t left = std::int64_t(fileSize) - std::int64_t(in.tellg());
      if (size < 0 || size > left) {
        throwInputError(path, "OpenEXR header attribute '" + name + "' declares " +
                                  std::to_string(size) + " bytes, more than the file's " +
                                  std::to_string(fileSize) + " bytes hold");
      }
      if (name == "dataWindow" && type == "box2i" && size == 16) {
        // OpenEXR sizes its chunk table from this before reading any pixel: refuse a
        // huge declared image here, with the same message as below.
        std::int32_t box[4];
        if (!in.read(reinterpret_cast<char*>(box), sizeof box)) return;
        const std::int64_t w = std::int64_t(box[2]) - box[0] + 1,
                           h = std::int64_t(box[3]) - box[1] + 1;
        if (w > 0 && h > 0 && double(w) * double(h) > double(kMaxImagePixels))
          throwTooLarge(path, w, h);
        continue;
      }
      in.seekg(size, std::ios::cur);
    }
    if (!multipart || in.peek() == 0 || in.peek() == EOF) return;
  }
}

}  // namespace

LoadedImage loadImage(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throwInputError(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throwInputError(path, "is a folder, not an image");
  const std::uintmax_t fileSize = std::filesystem::file_size(path, ec);
  if (!ec && fileSize == 0) throwInputError(path, "file is empty");
  if (!ec) checkExrHeader(path, fileSize);

  auto in = OIIO::ImageInput::open(path);
  if (!in) throwInputError(path, "cannot read image: " + oiioError(nullptr));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throwInputError(path, "image has no pixels (" + std::to_string(spec.width) + "x" +
                              std::to_string(spec.height) + ")");
  }
  if (spec.depth > 1)
    throwInputError(path,
                    "is a volume image (depth " + std::to_string(spec.depth) + "), not a map");
  const std::size_t pixelCount = std::size_t(spec.width) * std::size_t(spec.height);
  if (pixelCount > kMaxImagePixels) throwTooLarge(path, spec.width, spec.height);

  // Decode straight into the RGB image (3 or more channels: the first three; 1 or 2:
  // the first, replicated), so the peak memory is the image plus at most one channel,
  // not the image twice.
  const int channels = spec.nchannels;
  const int used = channels >= 3 ? 3 : 1;
  LoadedImage result;
  result.image = ImageRGB(spec.width, spec.height);
  std::vector<float> grey(used == 1 ? pixelCount : 0);
  float* target = used == 3 ? &result.image.pixels[0].x : grey.data();
  if (!in->read_image(0, 0, 0, used, OIIO::TypeDesc::FLOAT, target)) {
    throwInputError(path, "cannot decode pixels: " + oiioError(in.get()));
  }

  result.format = in->format_name();
  const std::string colorSpace = spec.get_string_attribute("oiio:ColorSpace");
  const bool integer = spec.format.basetype == OIIO::TypeDesc::UINT8 ||
                       spec.format.basetype == OIIO::TypeDesc::UINT16;
  const bool linear = colorSpace == "Linear" || colorSpace == "linear" ||
                      colorSpace == "scene_linear" || colorSpace == "lin_rec709";
  result.wasDisplayEncoded = integer && !linear;
  if (result.wasDisplayEncoded) {
    result.warnings.push_back(path + ": " + std::to_string(spec.format.size() * 8) +
                              "-bit image read as sRGB and linearised; its dynamic range is "
                              "limited, prefer an HDR (EXR/HDR) map");
  }
  in->close();

  for (std::size_t p = 0; p < pixelCount; ++p) {
    glm::vec3& c = result.image.pixels[p];
    if (used == 1) c = glm::vec3(grey[p]);
    if (result.wasDisplayEncoded) c = {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b)};
  }
  return result;
}

void writeLinearImage(const std::string& path, const ImageRGB& image) {
  writeWithOiio(path, image.width, image.height, OIIO::TypeDesc::HALF, &image.pixels[0].x);
}

void writeDisplayImage(const std::string& path, const ImageRGB& encoded) {
  std::vector<float> clamped(encoded.pixels.size() * 3);
  for (std::size_t i = 0; i < encoded.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) clamped[i * 3 + c] = std::clamp(encoded.pixels[i][c], 0.0f, 1.0f);
  }
  writeWithOiio(path, encoded.width, encoded.height, OIIO::TypeDesc::UINT8, clamped.data());
}

}  // namespace envlight
