// One image file, read or written by whichever backend its format needs: OpenEXR files
// through OpenEXR itself (exr_file.cpp), every other format through the OpenImageIO module
// (oiio_file.cpp), so that EXR-only work never loads OpenImageIO (docs/design.md, "Image
// I/O and start-up"). Internal to core: image_io.cpp and cubemap_io.cpp build on it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "envlight/core/cubemap_io.h"

namespace envlight::detail {

// What a file's header says (its first image; MIP level 0).
struct ImageHeader {
  int width = 0;
  int height = 0;
  int depth = 1;  // > 1 for volume images
  int channels = 0;
  int bitsPerSample = 32;       // of the file's samples
  bool isSmallInteger = false;  // 8- or 16-bit unsigned integer samples
  bool isLinear = false;        // the file says its colour space is scene-linear
  EnvmapAttribute envmap = EnvmapAttribute::None;
  std::string formatName;  // "openexr", "hdr", "png", ... (OpenImageIO's names)
};

class ImageReader {
 public:
  virtual ~ImageReader() = default;
  virtual const ImageHeader& header() const = 0;
  // Decodes the first `channels` (1 or 3) of the file's channels, in OpenImageIO's order
  // (R, G, B, A first), as float into `pixels` (width * height * channels floats).
  // Throws Error(Input) naming the file.
  virtual void read(int channels, float* pixels) = 0;
};

// Opens `path` by its content: OpenEXR when it starts with OpenEXR's magic number,
// whatever its name; the OpenImageIO module otherwise. First refuses a header or chunk
// that declares more bytes than the file holds (checkExrHeader, checkPngChunks), which the
// libraries would allocate before reading. Throws Error(Input) naming `path`
// ("cannot read image: ...") when no reader accepts it, Error(Runtime) when the module it
// needs cannot be loaded.
std::unique_ptr<ImageReader> openImage(const std::string& path);

// Throws Error(Input) naming `path`: "image is WxH, needing N GiB; the limit is ..."
// (kMaxImagePixels, image_io.h).
[[noreturn]] void throwTooLarge(const std::string& path, std::int64_t width, std::int64_t height);

enum class SampleType { Half, UInt8 };

// Writes interleaved RGB floats to `file` (an AtomicFile's temporary) in the format the
// extension of `target` names: OpenEXR (.exr, .sxr, .mxr, any case) directly, with the
// envmap = cube attribute when `cubeEnvmap`; anything else through the OpenImageIO module
// (`cubeEnvmap` has no meaning there). Errors are Error(Runtime) naming `target`.
void writeImage(const std::string& file, const std::string& target, int width, int height,
                SampleType samples, const float* rgb, bool cubeEnvmap);

}  // namespace envlight::detail
