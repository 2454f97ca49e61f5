// Loading an environment map for a command: read, then the input policy of envlight
// (non-finite pixels are an error, negative pixels from lossy compression are clamped
// to zero and reported). Messages for the user are returned, not printed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "envlight/core/cubemap.h"
#include "envlight/core/image.h"

namespace envlight::cli {

struct EnvironmentInput {
  ImageRGB image;                  // lat-long (a cubemap input resampled to 4N x 2N)
  std::optional<Cubemap> cube;     // the cubemap itself, cleaned, when the input was one
  std::vector<std::string> notes;  // warnings to show the user
  // The map's absolute path, as a bake records it (sh.json's source.file), so that the
  // bake finds its map from any working directory; empty for an in-memory image.
  std::string sourcePath;
  std::size_t clampedNegatives = 0;
  double clampedEnergyShare = 0.0;  // |negative energy| / |all energy|
};

EnvironmentInput loadEnvironment(const std::string& path, bool fixNonFinite = false);

// How a map becomes lighting, as `envlight bake` reads it: `--order auto|N` (0..maxOrder)
// and `--extract-lights auto|N` (0..maxLights), -1 for auto, else the number; Error(Usage)
// naming `option` for anything else. The bake, the Python bake and the commands that light
// a mesh from --env read them alike.
int parseOrderChoice(const std::string& text, int maxOrder, const std::string& option = "--order");
int parseLightsChoice(const std::string& text, int maxLights,
                      const std::string& option = "--extract-lights");

// Parses "WIDTHxHEIGHT" (each 1..16384); throws Error(Usage) naming `option` otherwise.
void parseSize(const std::string& text, const std::string& option, int& width, int& height);

}  // namespace envlight::cli
