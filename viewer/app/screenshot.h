// Screenshots: a display-referred PNG (what the window shows, without the UI) and a
// scene-linear EXR beside it, both written atomically by core/image_io.h.
#pragma once

#include <string>

#include "envlight/core/image.h"

namespace envlight::view {

struct ScreenshotPaths {
  std::string png, exr;
};

// "out/x.png" -> {out/x.png, out/x.exr}; a path without .png gets it appended.
ScreenshotPaths screenshotPaths(const std::string& requested);
// envlight-view-YYYYMMDD-HHMMSS.png in the working directory (UTC).
std::string defaultScreenshotPath();

// `linear` may be empty (an error map has no scene-linear meaning): then no EXR.
void writeScreenshot(const ScreenshotPaths& paths, const ImageRGB& display, const ImageRGB& linear);

}  // namespace envlight::view
