// Whether an OpenGL renderer string names a software rasteriser (Mesa's llvmpipe,
// softpipe, swrast): there the CPU disk tree beats the same traversal as compute shaders
// (docs/results.md), so `envlight render --backend auto` and envlight-view pick the CPU
// path, and the per-frame GPU pipeline everywhere else.
#pragma once

#include <string>

namespace envlight::viewer {

inline bool isSoftwareRenderer(const std::string& renderer) {
  return renderer.find("llvmpipe") != std::string::npos ||
         renderer.find("softpipe") != std::string::npos ||
         renderer.find("swrast") != std::string::npos;
}

}  // namespace envlight::viewer
