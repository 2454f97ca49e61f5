#include "envlight/core/image.h"

#include "envlight/core/huge_pages.h"

namespace envlight {

ImageRGB copyOnHugePages(const ImageRGB& image) {
  ImageRGB copy;
  copy.width = image.width;
  copy.height = image.height;
  reserveOnHugePages(copy.pixels, image.pixels.size());
  copy.pixels.assign(image.pixels.begin(), image.pixels.end());
  return copy;
}

}  // namespace envlight
