#include "screenshot.h"

#include <chrono>
#include <ctime>
#include <filesystem>

#include "envlight/core/image_io.h"

namespace envlight::view {

ScreenshotPaths screenshotPaths(const std::string& requested) {
  std::filesystem::path png(requested);
  if (png.extension() != ".png") png += ".png";
  std::filesystem::path exr = png;
  exr.replace_extension(".exr");
  return {png.string(), exr.string()};
}

std::string defaultScreenshotPath() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char name[64];
  std::strftime(name, sizeof name, "envlight-view-%Y%m%d-%H%M%S.png", &utc);
  return name;
}

void writeScreenshot(const ScreenshotPaths& paths, const ImageRGB& display,
                     const ImageRGB& linear) {
  writeDisplayImage(paths.png, display);
  if (!linear.empty()) writeLinearImage(paths.exr, linear);
}

}  // namespace envlight::view
