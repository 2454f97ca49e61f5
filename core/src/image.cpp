#include "envlight/core/image.h"

#include "huge_pages.h"

namespace envlight {

ImageRGB copyOnHugePages(const ImageRGB& image) {
  ImageRGB copy;
  copy.width = image.width;
  copy.height = image.height;
  copy.pixels.reserve(image.pixels.size());  // allocated, not yet touched
  detail::adviseHugePages(copy.pixels.data(), image.pixels.size() * sizeof(glm::vec3));
  copy.pixels.assign(image.pixels.begin(), image.pixels.end());
  return copy;
}

}  // namespace envlight
