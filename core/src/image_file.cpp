#include "image_file.h"

#include <cstdio>
#include <filesystem>

#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "exr_file.h"
#include "oiio_file.h"
#include "png_check.h"

namespace envlight::detail {

std::unique_ptr<ImageReader> openImage(const std::string& path) {
  // The guards in front of the libraries that allocate whatever a file declares, here
  // where every reader is opened (loadImage, readHeader).
  std::error_code ec;
  const std::uintmax_t fileSize = std::filesystem::file_size(path, ec);
  if (hasExrSignature(path)) {
    if (!ec) checkExrHeader(path, fileSize);
    return openExr(path);
  }
  if (!ec) checkPngChunks(path, fileSize);
  return openWithOiio(path);
}

void writeImage(const std::string& file, const std::string& target, int width, int height,
                SampleType samples, const float* rgb, bool cubeEnvmap) {
  // OpenEXR has no 8-bit samples: an 8-bit request to an EXR name is stored as half.
  if (hasExrExtension(target)) return writeExr(file, target, width, height, rgb, cubeEnvmap);
  writeWithOiio(file, target, width, height, samples, rgb);
}

[[noreturn]] void throwTooLarge(const std::string& path, std::int64_t width, std::int64_t height) {
  // What loading it would take: the RGB float image (the file's other channels are never
  // held in memory, see loadImage).
  const double gib = double(width) * double(height) * 3 * sizeof(float) / double(1 << 30);
  char need[32];
  std::snprintf(need, sizeof need, "%.1f", gib);
  throwInputError(path, "image is " + std::to_string(width) + "x" + std::to_string(height) +
                            ", needing " + need + " GiB; the limit is " +
                            std::to_string(kMaxImagePixels) + " pixels (16384x8192)");
}

}  // namespace envlight::detail
