// Links envlight::core only: an EXR written and read back through OpenEXR (half values
// round-trip exactly), and a PNG through the installed OpenImageIO module
// (run_consumer.cmake points ENVLIGHT_OIIO_MODULE at the installed file): 8-bit 0 and 255
// read back as 0 and 1 after linearisation.
#include <cstdio>
#include <exception>
#include <string>

#include <envlight/core/error.h>
#include <envlight/core/image_io.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::printf("usage: image_consumer FOLDER\n");
    return 2;
  }
  const std::string dir = argv[1];
  envlight::ImageRGB image(4, 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) image.at(x, y) = {0.25f * float(x), float(y), 1024.0f};
  }
  int failures = 0;
  try {
    envlight::writeLinearImage(dir + "/a.exr", image);
    const envlight::LoadedImage exr = envlight::loadImage(dir + "/a.exr");
    if (exr.format != "openexr" || exr.image.pixels != image.pixels) {
      std::printf("a.exr: read back as %s with other pixels\n", exr.format.c_str());
      ++failures;
    }
    envlight::ImageRGB encoded(2, 1);
    encoded.at(0, 0) = {0.0f, 1.0f, 0.0f};
    encoded.at(1, 0) = {1.0f, 0.0f, 1.0f};
    envlight::writeDisplayImage(dir + "/b.png", encoded);
    const envlight::LoadedImage png = envlight::loadImage(dir + "/b.png");
    if (png.format != "png" || png.image.pixels != encoded.pixels) {
      std::printf("b.png: read back as %s with other pixels\n", png.format.c_str());
      ++failures;
    }
    std::printf("image_consumer: OpenImageIO %s from %s\n",
                envlight::openImageIoModule().version.c_str(),
                envlight::openImageIoModule().path.c_str());
  } catch (const std::exception& e) {
    std::printf("image_consumer: %s\n", e.what());
    return 1;
  }
  std::printf("image_consumer: %s\n", failures ? "FAILED" : "EXR and PNG round trips exact");
  return failures ? 1 : 0;
}
