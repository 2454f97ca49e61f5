#include "envlight/core/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "envlight/core/atomic_file.h"
#include "envlight/core/error.h"
#include "envlight/core/huge_pages.h"
#include "image_file.h"
#include "oiio_module.h"

namespace envlight {

namespace {

// IEC 61966-2-1 sRGB EOTF.
float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

LoadedImage loadImage(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throwInputError(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throwInputError(path, "is a folder, not an image");
  const std::uintmax_t fileSize = std::filesystem::file_size(path, ec);
  if (!ec && fileSize == 0) throwInputError(path, "file is empty");

  const std::unique_ptr<detail::ImageReader> in = detail::openImage(path);
  const detail::ImageHeader& spec = in->header();
  if (spec.width <= 0 || spec.height <= 0 || spec.channels <= 0) {
    throwInputError(path, "image has no pixels (" + std::to_string(spec.width) + "x" +
                              std::to_string(spec.height) + ")");
  }
  if (spec.depth > 1)
    throwInputError(path,
                    "is a volume image (depth " + std::to_string(spec.depth) + "), not a map");
  const std::size_t pixelCount = std::size_t(spec.width) * std::size_t(spec.height);
  if (pixelCount > kMaxImagePixels) detail::throwTooLarge(path, spec.width, spec.height);

  // Decode straight into the RGB image (3 or more channels: the first three; 1 or 2:
  // the first, replicated), so the peak memory is the image plus at most one channel,
  // not the image twice.
  const int used = spec.channels >= 3 ? 3 : 1;
  LoadedImage result;
  result.image.width = spec.width;
  result.image.height = spec.height;
  reserveOnHugePages(result.image.pixels, pixelCount);
  result.image.pixels.resize(pixelCount);
  std::vector<float> grey(used == 1 ? pixelCount : 0);
  in->read(used, used == 3 ? &result.image.pixels[0].x : grey.data());

  result.format = spec.formatName;
  result.wasDisplayEncoded = spec.isSmallInteger && !spec.isLinear;
  if (result.wasDisplayEncoded) {
    result.warnings.push_back(path + ": " + std::to_string(spec.bitsPerSample) +
                              "-bit image read as sRGB and linearised; its dynamic range is "
                              "limited, prefer an HDR (EXR/HDR) map");
  }

  for (std::size_t p = 0; p < pixelCount; ++p) {
    glm::vec3& c = result.image.pixels[p];
    if (used == 1) c = glm::vec3(grey[p]);
    if (result.wasDisplayEncoded) c = {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b)};
  }
  return result;
}

namespace {

void writeAtomically(const std::string& path, const ImageRGB& image, detail::SampleType samples,
                     const float* rgb) {
  AtomicFile file(path);
  detail::writeImage(file.tempPath(), path, image.width, image.height, samples, rgb, false);
  file.commit();
}

}  // namespace

void writeLinearImage(const std::string& path, const ImageRGB& image) {
  writeAtomically(path, image, detail::SampleType::Half, &image.pixels[0].x);
}

void writeDisplayImage(const std::string& path, const ImageRGB& encoded) {
  std::vector<float> clamped(encoded.pixels.size() * 3);
  for (std::size_t i = 0; i < encoded.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) clamped[i * 3 + c] = std::clamp(encoded.pixels[i][c], 0.0f, 1.0f);
  }
  writeAtomically(path, encoded, detail::SampleType::UInt8, clamped.data());
}

OpenImageIoModule openImageIoModule() {
  const detail::OiioModule& module = detail::oiioModule("OpenImageIO");
  return {module.envlight_oiio_version(), module.path};
}

}  // namespace envlight
