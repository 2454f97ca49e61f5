// Environment loading through envlight's loadImage (OpenEXR for EXR content, the
// OpenImageIO module for the rest), then the hygiene pass every map gets before projection.
// The first byte picks the file's extension. A load either gives a clean map (finite,
// non-negative) or throws envlight::Error(Input).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "envlight/sh/hygiene.h"
#include "fuzz_temp_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".exr", ".hdr", ".png"};
  const std::string ext = kExtensions[data[0] % (sizeof kExtensions / sizeof *kExtensions)];
  const std::string path = envlight::fuzz::writeFuzzFile(data + 1, size - 1, ext);
  try {
    envlight::LoadedImage loaded = envlight::loadImage(path);
    const bool fix = (data[0] & 0x80) != 0;  // both policies: fail on NaN/Inf, or repair
    envlight::sh::sanitiseEnvironment(loaded.image, path, fix);
    for (const glm::vec3& p : loaded.image.pixels) {
      for (int c = 0; c < 3; ++c) {
        if (!std::isfinite(p[c]) || p[c] < 0.0f) std::abort();  // hygiene promised a clean map
      }
    }
  } catch (const envlight::Error& e) {
    if (e.kind() != envlight::ErrorKind::Input) std::abort();
  }
  return 0;
}
