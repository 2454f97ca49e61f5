// envlight's OpenImageIO module: the C interface of envlight_oiio_abi.h over OIIO, for
// every format but OpenEXR (which core reads and writes through OpenEXR itself,
// core/src/exr_file.cpp). The policy (limits, linearisation, grey replication, messages
// naming the file) stays in core; this file only moves pixels.
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "envlight_oiio_abi.h"

namespace {

void setError(char* error, std::size_t size, std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  if (message.empty()) message = "unknown OpenImageIO error";
  if (error && size > 0) std::snprintf(error, size, "%s", message.c_str());
}

bool isLinearName(const std::string& colorSpace) {
  return colorSpace == "Linear" || colorSpace == "linear" || colorSpace == "scene_linear" ||
         colorSpace == "lin_rec709";
}

}  // namespace

struct EnvlightOiioInput {
  std::unique_ptr<OIIO::ImageInput> in;
};

extern "C" {

// Exported under these names; envlight_oiio_abi.h gives their types.
__attribute__((visibility("default"))) int envlight_oiio_abi_version(void) {
  return ENVLIGHT_OIIO_ABI_VERSION;
}

__attribute__((visibility("default"))) const char* envlight_oiio_version(void) {
  return OIIO_VERSION_STRING;
}

__attribute__((visibility("default"))) EnvlightOiioInput* envlight_oiio_open(
    const char* path, EnvlightOiioHeader* header, char* error, std::size_t errorSize) {
  try {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
      setError(error, errorSize, OIIO::geterror());
      return nullptr;
    }
    const OIIO::ImageSpec& spec = in->spec();
    *header = EnvlightOiioHeader{};
    header->width = spec.width;
    header->height = spec.height;
    header->depth = spec.depth;
    header->channels = spec.nchannels;
    header->bitsPerSample = int(spec.format.size() * 8);
    header->isSmallInteger = spec.format.basetype == OIIO::TypeDesc::UINT8 ||
                             spec.format.basetype == OIIO::TypeDesc::UINT16;
    header->isLinear = isLinearName(spec.get_string_attribute("oiio:ColorSpace"));
    const std::string texture = spec.get_string_attribute("textureformat");
    header->envmap = texture == "LatLong Environment"    ? 1
                     : texture == "CubeFace Environment" ? 2
                                                         : 0;
    std::snprintf(header->formatName, sizeof header->formatName, "%s", in->format_name());
    return new EnvlightOiioInput{std::move(in)};
  } catch (const std::exception& e) {
    setError(error, errorSize, e.what());
  } catch (...) {
    setError(error, errorSize, "");
  }
  return nullptr;
}

__attribute__((visibility("default"))) int envlight_oiio_read(EnvlightOiioInput* input,
                                                              int channels, float* pixels,
                                                              char* error, std::size_t errorSize) {
  try {
    if (input->in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels)) return 0;
    setError(error, errorSize, input->in->geterror());
  } catch (const std::exception& e) {
    setError(error, errorSize, e.what());
  } catch (...) {
    setError(error, errorSize, "");
  }
  return 1;
}

__attribute__((visibility("default"))) void envlight_oiio_close(EnvlightOiioInput* input) {
  if (!input) return;
  try {
    input->in->close();
  } catch (...) {  // closing a reader that failed must not throw across the C boundary
  }
  delete input;
}

__attribute__((visibility("default"))) int envlight_oiio_write(const char* path, int width,
                                                               int height, int storageBits,
                                                               const float* rgb, char* error,
                                                               std::size_t errorSize) {
  try {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
      setError(error, errorSize, OIIO::geterror());
      return 1;
    }
    const OIIO::TypeDesc storage = storageBits == 8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF;
    const OIIO::ImageSpec spec(width, height, 3, storage);
    if (out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, rgb) && out->close())
      return 0;
    setError(error, errorSize, out->geterror());
  } catch (const std::exception& e) {
    setError(error, errorSize, e.what());
  } catch (...) {
    setError(error, errorSize, "");
  }
  return 2;
}

}  // extern "C"
