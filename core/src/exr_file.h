// OpenEXR files through OpenEXR's own library (Imf), without OpenImageIO: the backend of
// image_file.h for EXR. Internal to core.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "image_file.h"

namespace envlight::detail {

// True when `path` starts with OpenEXR's magic number (20000630, little-endian).
bool hasExrSignature(const std::string& path);

// True for the extensions OpenEXR files are written with: .exr, .sxr, .mxr (any case).
bool hasExrExtension(const std::string& path);

// Refuses, before OpenEXR sees it, a header that declares more than the file holds or
// an image over kMaxImagePixels (image_io.h). Throws Error(Input) naming `path`.
void checkExrHeader(const std::string& path, std::uintmax_t fileSize);

std::unique_ptr<ImageReader> openExr(const std::string& path);

// Half RGB, ZIP compression (what OpenImageIO wrote before), scanlines; envmap = cube
// when `cubeEnvmap` (cubemap_io.h, Stacked).
void writeExr(const std::string& file, const std::string& target, int width, int height,
              const float* rgb, bool cubeEnvmap);

}  // namespace envlight::detail
