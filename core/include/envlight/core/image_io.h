// Reading and writing images: OpenEXR files through OpenEXR, every other format OpenImageIO
// reads (HDR, PNG, JPEG, TIFF, ...) through envlight's OpenImageIO module, loaded only when
// such a file is met (docs/design.md, "Image I/O and start-up"). Files are told apart by
// their content when read (an EXR named .png is still read) and by their extension when
// written. Outputs are written atomically: to a temporary name beside the target, renamed
// on success, so a failure never leaves a half-written file.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "envlight/core/image.h"

namespace envlight {

struct LoadedImage {
  ImageRGB image;
  std::string format;                 // OIIO's format name, e.g. "openexr"
  bool wasDisplayEncoded = false;     // 8/16-bit sRGB input that was linearised
  std::vector<std::string> warnings;  // for the caller to show; libraries never print
};

// Largest image accepted, in pixels (a 16k x 8k map). Larger files are an input error
// that states the memory they would need.
constexpr std::size_t kMaxImagePixels = std::size_t(16384) * 8192;

// Reads any OpenEXR or OIIO image as scene-linear RGB: its first three channels in OIIO's
// order (R, G, B before A and others; one or two channels: the first, replicated to grey),
// the others dropped, 8/16-bit sRGB data is linearised (with a warning).
// Throws Error(Input) naming `path` when the file is missing, unreadable, truncated or
// too large, Error(Runtime) when it is not OpenEXR and the OpenImageIO module cannot be
// loaded. Non-finite pixels are passed through; callers decide their policy.
LoadedImage loadImage(const std::string& path);

// Writes scene-linear RGB as 16-bit half EXR (or any float-capable format by extension).
void writeLinearImage(const std::string& path, const ImageRGB& image);

// Writes display-referred 8-bit RGB (values already encoded for the display, [0, 1]),
// e.g. PNG. Values are clamped and rounded.
void writeDisplayImage(const std::string& path, const ImageRGB& encoded);

// The OpenImageIO module non-EXR formats go through, loaded if it was not yet: the
// OpenImageIO version it was built with and the file it was loaded from. Throws
// Error(Runtime) saying where it was looked for when it cannot be loaded.
struct OpenImageIoModule {
  std::string version;  // e.g. "2.4.7"
  std::string path;
};
OpenImageIoModule openImageIoModule();

}  // namespace envlight
