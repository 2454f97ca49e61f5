#include "oiio_file.h"

#include "envlight/core/error.h"
#include "oiio_module.h"

namespace envlight::detail {

namespace {

constexpr std::size_t kErrorSize = 2048;

class OiioReader final : public ImageReader {
 public:
  explicit OiioReader(const std::string& path) : path_(path), module_(oiioModule(path)) {
    EnvlightOiioHeader h{};
    char error[kErrorSize] = "";
    input_ = module_.envlight_oiio_open(path.c_str(), &h, error, sizeof error);
    if (!input_) throwInputError(path, std::string("cannot read image: ") + error);
    header_.width = h.width;
    header_.height = h.height;
    header_.depth = h.depth;
    header_.channels = h.channels;
    header_.bitsPerSample = h.bitsPerSample;
    header_.isSmallInteger = h.isSmallInteger != 0;
    header_.isLinear = h.isLinear != 0;
    header_.envmap = h.envmap == 1   ? EnvmapAttribute::LatLong
                     : h.envmap == 2 ? EnvmapAttribute::Cube
                                     : EnvmapAttribute::None;
    header_.formatName = h.formatName;
  }
  ~OiioReader() override { module_.envlight_oiio_close(input_); }
  OiioReader(const OiioReader&) = delete;
  OiioReader& operator=(const OiioReader&) = delete;

  const ImageHeader& header() const override { return header_; }

  void read(int channels, float* pixels) override {
    char error[kErrorSize] = "";
    if (module_.envlight_oiio_read(input_, channels, pixels, error, sizeof error) != 0)
      throwInputError(path_, std::string("cannot decode pixels: ") + error);
  }

 private:
  std::string path_;
  const OiioModule& module_;
  EnvlightOiioInput* input_ = nullptr;
  ImageHeader header_;
};

}  // namespace

std::unique_ptr<ImageReader> openWithOiio(const std::string& path) {
  return std::make_unique<OiioReader>(path);
}

void writeWithOiio(const std::string& file, const std::string& target, int width, int height,
                   SampleType samples, const float* rgb) {
  const OiioModule& module = oiioModule(target);
  char error[kErrorSize] = "";
  const int bits = samples == SampleType::UInt8 ? 8 : 16;
  const int status =
      module.envlight_oiio_write(file.c_str(), width, height, bits, rgb, error, sizeof error);
  if (status == 1)
    throwRuntimeError(target, std::string("no image writer for this file extension: ") + error);
  if (status != 0) throwRuntimeError(target, error);
}

}  // namespace envlight::detail
