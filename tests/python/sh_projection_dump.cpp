// sh_projection_dump RAW W H ORDER: projects a W x H float32 RGB image stored raw (row 0
// first, as numpy's tofile writes an H x W x 3 array) with envlight::sh::projectLatLong
// and prints one "r g b" line per coefficient at full precision, for test_sh.py to hold
// envlight.sh.project equal to the C++ library.
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "envlight/sh/project.h"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: sh_projection_dump RAW W H ORDER\n");
    return 2;
  }
  envlight::ImageRGB map(std::atoi(argv[2]), std::atoi(argv[3]));
  std::ifstream in(argv[1], std::ios::binary);
  in.read(reinterpret_cast<char*>(map.pixels.data()),
          std::streamsize(map.pixels.size() * sizeof(glm::vec3)));
  if (!in || map.empty()) {
    std::fprintf(stderr, "sh_projection_dump: cannot read %s as %s x %s RGB float32\n", argv[1],
                 argv[2], argv[3]);
    return 1;
  }
  const envlight::sh::ShRgb sh = envlight::sh::projectLatLong(map, std::atoi(argv[4]));
  for (const glm::dvec3& c : sh.coeffs) std::printf("%.17g %.17g %.17g\n", c.r, c.g, c.b);
  return 0;
}
