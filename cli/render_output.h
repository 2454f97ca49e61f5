// Where `envlight render` writes: PNG display-referred through OCIO, EXR scene-linear,
// and frame sequences named by a run of '#' in the path.
#pragma once

#include <string>

#include "envlight/color/color_config.h"
#include "envlight/core/image.h"

namespace envlight::cli {

enum class RenderFormat { Png, Exr };

// From the extension (.png or .exr); anything else is Error(Usage, "--out").
RenderFormat renderFormatFor(const std::string& path);

// "out/frame.####.png" with frame 7 -> "out/frame.0007.png"; a path without '#' is
// returned unchanged.
std::string framePath(const std::string& pattern, int frame);
bool isFramePattern(const std::string& pattern);

// Writes `linear` atomically: EXR as is (half float), PNG through the display transform.
void writeRender(const std::string& path, const ImageRGB& linear, const color::ColorConfig& config,
                 const color::ViewSettings& view);

}  // namespace envlight::cli
