#include "environment_input.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include "envlight/core/cubemap.h"
#include "envlight/core/cubemap_io.h"
#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "envlight/sh/hygiene.h"

namespace envlight::cli {

namespace {

// Cubemap inputs (six face files, a stacked EXR cube, a cross) are resampled to a
// lat-long map of 4N x 2N, about the cube's resolution at the equator, so every later
// step works on one kind of map.
ImageRGB cubeToLatLong(const Cubemap& cube, const std::string& path, const char* layout,
                       std::vector<std::string>& notes) {
  const int h = 2 * cube.size;
  notes.push_back(path + ": read as a " + layout + " cubemap of " + std::to_string(cube.size) +
                  " px faces, resampled to a " + std::to_string(2 * h) + "x" + std::to_string(h) +
                  " lat-long map");
  return latLongFromCubemap(cube, 2 * h, h);
}

}  // namespace

EnvironmentInput loadEnvironment(const std::string& path, bool fixNonFinite) {
  EnvironmentInput result;
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  result.sourcePath = ec ? path : absolute.lexically_normal().string();
  const char* cubeLayout = nullptr;
  if (isCubeFacePattern(path)) {
    LoadedCubemap cube = readCubemap(path, CubeLayout::FaceFiles);
    result.notes = std::move(cube.warnings);
    result.cube = std::move(cube.cube);
    cubeLayout = "six-file";
  } else {
    LoadedImage loaded = loadImage(path);
    result.notes = std::move(loaded.warnings);
    const int w = loaded.image.width, h = loaded.image.height;
    if (w * 6 == h || w * 3 == h * 4 || w * 4 == h * 3) {
      const CubeLayout layout = w * 6 == h       ? CubeLayout::Stacked
                                : w * 3 == h * 4 ? CubeLayout::HorizontalCross
                                                 : CubeLayout::VerticalCross;
      result.cube = splitCubemapImage(loaded.image, layout, path);
      cubeLayout = cubeLayoutName(layout);
    } else {
      // docs/conventions.md: a lat-long map is W = 2H. Another size is read with the same
      // mapping (u over 360 degrees, v over 180), so its texels are not square: likely a
      // crop or a wrong file, worth a warning, not an error.
      if (w != 2 * h)
        result.notes.push_back(
            path + ": warning: " + std::to_string(w) + "x" + std::to_string(h) +
            " is not a 2:1 lat-long map; read as one all the same (360 degrees over its " +
            std::to_string(w) + " columns, 180 over its " + std::to_string(h) + " rows)");
      result.image = std::move(loaded.image);
    }
  }
  // The same policy for every texel the input has: a cube's faces, else the map.
  sh::HygieneReport report;
  double negativeEnergy = 0.0, totalEnergy = 0.0;  // over all faces, for the share
  auto clean = [&](ImageRGB& image) {
    double total = 0.0;
    for (const glm::vec3& p : image.pixels)
      for (int c = 0; c < 3; ++c)
        if (std::isfinite(p[c])) total += std::abs(p[c]);
    const sh::HygieneReport r = sh::sanitiseEnvironment(image, path, fixNonFinite);
    negativeEnergy += r.clampedEnergyShare * total;
    totalEnergy += total;
    report.clampedNegatives += r.clampedNegatives;
    report.fixedNonFinite += r.fixedNonFinite;
  };
  if (result.cube) {
    for (ImageRGB& face : result.cube->faces) clean(face);
    result.image = cubeToLatLong(*result.cube, path, cubeLayout, result.notes);
  } else {
    clean(result.image);
  }
  report.clampedEnergyShare = negativeEnergy / std::max(totalEnergy, 1e-300);
  result.clampedNegatives = report.clampedNegatives;
  result.clampedEnergyShare = report.clampedEnergyShare;
  if (const std::string d = sh::describe(report); !d.empty())
    result.notes.push_back(path + ": " + d);
  return result;
}

namespace {

// "auto" (-1) or an integer in [lo, hi].
int parseAutoOrCount(const std::string& text, const std::string& option, int lo, int hi,
                     const std::string& what) {
  if (text == "auto") return -1;
  int value = 0;
  try {
    std::size_t used = 0;
    value = std::stoi(text, &used);
    if (used != text.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throwUsageError(option, "'" + text + "' is not " + what + " or 'auto'");
  }
  if (value < lo || value > hi)
    throwUsageError(option, std::to_string(value) + " is out of range " + std::to_string(lo) +
                                ".." + std::to_string(hi));
  return value;
}

}  // namespace

int parseOrderChoice(const std::string& text, int maxOrder, const std::string& option) {
  return parseAutoOrCount(text, option, 0, maxOrder, "an integer");
}

int parseLightsChoice(const std::string& text, int maxLights, const std::string& option) {
  return parseAutoOrCount(text, option, 0, maxLights, "0.." + std::to_string(maxLights));
}

void parseSize(const std::string& text, const std::string& option, int& width, int& height) {
  static const std::regex pattern(R"((\d{1,6})x(\d{1,6}))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern)) {
    throwUsageError(option, "'" + text + "' is not WIDTHxHEIGHT (e.g. 960x540)");
  }
  width = std::stoi(m[1]);
  height = std::stoi(m[2]);
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throwUsageError(option, "'" + text + "': width and height must be 1 to 16384");
  }
  // The render holds about 16 bytes per pixel on the CPU (linear RGB float and the 8-bit
  // output) plus the GL framebuffer: cap the count as loadImage caps inputs.
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  if (pixels > kMaxImagePixels) {
    char need[32];
    std::snprintf(need, sizeof need, "%.1f", double(pixels) * 16.0 / double(1 << 30));
    throwUsageError(option, "'" + text + "' is " + std::to_string(pixels) +
                                " pixels, needing about " + need + " GiB; the limit is " +
                                std::to_string(kMaxImagePixels) + " (16384x8192)");
  }
}

}  // namespace envlight::cli
