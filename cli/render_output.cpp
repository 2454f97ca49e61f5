#include "render_output.h"

#include <cstdio>
#include <filesystem>

#include "envlight/color/display_transform.h"
#include "envlight/core/error.h"
#include "envlight/core/file_extension.h"
#include "envlight/core/image_io.h"

namespace envlight::cli {

RenderFormat renderFormatFor(const std::string& path) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".png") return RenderFormat::Png;
  if (ext == ".exr") return RenderFormat::Exr;
  throwUsageError(
      "--out",
      "'" + path + "' must end in .png (display-referred, through OCIO) or .exr (scene-linear)");
}

bool isFramePattern(const std::string& pattern) {
  return std::filesystem::path(pattern).filename().string().find('#') != std::string::npos;
}

std::string framePath(const std::string& pattern, int frame) {
  const std::size_t first = pattern.find('#');
  if (first == std::string::npos) return pattern;
  std::size_t last = first;
  while (last < pattern.size() && pattern[last] == '#') ++last;
  char digits[32];
  std::snprintf(digits, sizeof digits, "%0*d", int(last - first), frame);
  return pattern.substr(0, first) + digits + pattern.substr(last);
}

void writeRender(const std::string& path, const ImageRGB& linear, const color::ColorConfig& config,
                 const color::ViewSettings& view) {
  if (renderFormatFor(path) == RenderFormat::Exr) {
    writeLinearImage(path, linear);
  } else {
    writeDisplayImage(path, color::applyDisplayTransform(config, view, linear));
  }
}

}  // namespace envlight::cli
