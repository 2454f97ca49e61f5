// Image files through the OpenImageIO module (oiio_module.h): the backend of image_file.h
// for every format but OpenEXR. Internal to core.
#pragma once

#include <memory>
#include <string>

#include "image_file.h"

namespace envlight::detail {

std::unique_ptr<ImageReader> openWithOiio(const std::string& path);

// `file` is written; errors name `target`. `samples` is half or 8-bit.
void writeWithOiio(const std::string& file, const std::string& target, int width, int height,
                   SampleType samples, const float* rgb);

}  // namespace envlight::detail
