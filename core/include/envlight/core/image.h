// A float RGB image in memory: scene-linear, Rec.709 primaries, row 0 at the top
// (docs/conventions.md). Plain data so every module can share it without pulling in I/O.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace envlight {

struct ImageRGB {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> pixels;  // width * height, row-major, row 0 = top

  ImageRGB() = default;
  ImageRGB(int w, int h, glm::vec3 fill = glm::vec3(0.0f))
      : width(w),
        height(h),
        pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}

  glm::vec3& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const glm::vec3& at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * width + x];
  }
  bool empty() const { return pixels.empty(); }
};

// A copy of `image` whose pixels the kernel is advised to back with huge pages, for large
// working copies (a bake's residual): fresh memory's first touch is a fault per 4 KiB page,
// which on a virtual machine costs more than the copy (docs/design.md, "Image I/O and
// start-up").
ImageRGB copyOnHugePages(const ImageRGB& image);

}  // namespace envlight
