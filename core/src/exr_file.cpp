#include "exr_file.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "envlight/core/error.h"
#include "envlight/core/image_io.h"

namespace envlight::detail {

namespace {

// OpenEXR decodes and encodes a file's chunks on its global thread pool; OpenImageIO,
// which did this before, gave it every core. Set once, before the first file.
void useAllCoresForExr() {
  static std::once_flag once;
  std::call_once(once, [] { Imf::setGlobalThreadCount(int(std::thread::hardware_concurrency())); });
}

// OpenImageIO's channel order for OpenEXR (exrinput.cpp, ChanNameHolder): by layer (the
// name up to its last '.'), then R, G, B, Y, A and the like before other names, then the
// file's (alphabetical) order; so "A B G R" reads as R, G, B, A.
int specialRank(const std::string& suffix) {
  static const char* const kSpecial[] = {"R",    "Red",  "G",  "Green", "B",     "Blue", "Y",
                                         "real", "imag", "A",  "Alpha", "AR",    "RA",   "AG",
                                         "GA",   "AB",   "BA", "Z",     "Depth", "Zback"};
  for (int i = 0; i < int(std::size(kSpecial)); ++i) {
    if (std::strlen(kSpecial[i]) == suffix.size() &&
        std::equal(suffix.begin(), suffix.end(), kSpecial[i], [](char a, char b) {
          return std::tolower(static_cast<unsigned char>(a)) ==
                 std::tolower(static_cast<unsigned char>(b));
        }))
      return i;
  }
  return 10000;
}

struct ExrChannel {
  std::string name;
  Imf::Channel channel;
};

std::vector<ExrChannel> channelsInOiioOrder(const Imf::ChannelList& list) {
  struct Keyed {
    std::string layer;
    int rank;
    int index;
    ExrChannel channel;
  };
  std::vector<Keyed> keyed;
  int index = 0;
  for (auto it = list.begin(); it != list.end(); ++it, ++index) {
    const std::string name = it.name();
    const std::size_t dot = name.find_last_of('.');
    const std::string layer = dot == std::string::npos ? "" : name.substr(0, dot + 1);
    const std::string suffix = dot == std::string::npos ? name : name.substr(dot + 1);
    keyed.push_back({layer, specialRank(suffix), index, {name, it.channel()}});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    if (a.layer != b.layer) return a.layer < b.layer;
    if (a.rank != b.rank) return a.rank < b.rank;
    return a.index < b.index;
  });
  std::vector<ExrChannel> ordered;
  for (Keyed& k : keyed) ordered.push_back(std::move(k.channel));
  return ordered;
}

// A slot's base pointer for a data window that need not start at (0, 0): OpenEXR adds
// x * xStride + y * yStride to it. Computed on integers, so an offset window is no
// out-of-bounds pointer arithmetic.
char* slotBase(void* pixels, const Imath::Box2i& window, std::size_t xStride, std::size_t yStride) {
  return reinterpret_cast<char*>(
      reinterpret_cast<std::uintptr_t>(pixels) -
      std::uintptr_t(std::intptr_t(window.min.x) * std::intptr_t(xStride)) -
      std::uintptr_t(std::intptr_t(window.min.y) * std::intptr_t(yStride)));
}

class ExrReader final : public ImageReader {
 public:
  explicit ExrReader(const std::string& path) : path_(path) {
    useAllCoresForExr();
    try {
      file_ = std::make_unique<Imf::InputFile>(path.c_str());
    } catch (const std::exception& e) {
      throwInputError(path, std::string("cannot read image: ") + e.what());
    }
    const Imf::Header& h = file_->header();
    const Imath::Box2i window = h.dataWindow();
    // In 64 bits: a window spanning the whole int range would overflow int.
    const std::int64_t width = std::int64_t(window.max.x) - window.min.x + 1;
    const std::int64_t height = std::int64_t(window.max.y) - window.min.y + 1;
    if (width > std::numeric_limits<int>::max() || height > std::numeric_limits<int>::max())
      throwTooLarge(path, width, height);
    header_.width = int(width);
    header_.height = int(height);
    channels_ = channelsInOiioOrder(h.channels());
    header_.channels = int(channels_.size());
    header_.bitsPerSample = 16;
    for (const ExrChannel& c : channels_)
      if (c.channel.type != Imf::HALF) header_.bitsPerSample = 32;
    header_.isLinear = true;  // OpenEXR holds scene-linear values by definition
    header_.formatName = "openexr";
    if (Imf::hasEnvmap(h)) {
      if (Imf::envmap(h) == Imf::ENVMAP_LATLONG) header_.envmap = EnvmapAttribute::LatLong;
      if (Imf::envmap(h) == Imf::ENVMAP_CUBE) header_.envmap = EnvmapAttribute::Cube;
    }
  }

  const ImageHeader& header() const override { return header_; }

  void read(int channels, float* pixels) override {
    if (header_.channels < 1) throwInputError(path_, "cannot decode pixels: no channels");
    const Imath::Box2i window = file_->header().dataWindow();
    const std::size_t width = std::size_t(header_.width);
    const std::size_t pixelCount = width * std::size_t(header_.height);
    Imf::FrameBuffer frame;
    // 32-bit unsigned channels are read as integers and scaled to [0, 1] below, as
    // OpenImageIO converts integer samples to float (value / 4294967295).
    std::vector<std::vector<std::uint32_t>> integers(static_cast<std::size_t>(channels));
    for (int c = 0; c < channels; ++c) {
      const ExrChannel& chosen = channels_[std::size_t(std::min(c, header_.channels - 1))];
      if (chosen.channel.xSampling != 1 || chosen.channel.ySampling != 1) {
        throwInputError(path_, "cannot decode pixels: channel '" + chosen.name +
                                   "' is subsampled, which envlight does not read");
      }
      if (chosen.channel.type == Imf::UINT) {
        integers[std::size_t(c)].resize(pixelCount);
        frame.insert(
            chosen.name,
            Imf::Slice(Imf::UINT, slotBase(integers[std::size_t(c)].data(), window, 4, 4 * width),
                       4, 4 * width));
        continue;
      }
      const std::size_t xStride = sizeof(float) * std::size_t(channels);
      frame.insert(chosen.name,
                   Imf::Slice(Imf::FLOAT, slotBase(pixels + c, window, xStride, xStride * width),
                              xStride, xStride * width));
    }
    try {
      file_->setFrameBuffer(frame);
      file_->readPixels(window.min.y, window.max.y);
    } catch (const std::exception& e) {
      throwInputError(path_, std::string("cannot decode pixels: ") + e.what());
    }
    for (int c = 0; c < channels; ++c) {
      const std::vector<std::uint32_t>& values = integers[std::size_t(c)];
      const float scale = 1.0f / float(std::numeric_limits<std::uint32_t>::max());
      for (std::size_t p = 0; p < values.size(); ++p)
        pixels[p * std::size_t(channels) + std::size_t(c)] = float(values[p]) * scale;
    }
  }

 private:
  std::string path_;
  std::unique_ptr<Imf::InputFile> file_;
  std::vector<ExrChannel> channels_;
  ImageHeader header_;
};

}  // namespace

bool hasExrSignature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[4];
  if (!in.read(reinterpret_cast<char*>(head), sizeof head)) return false;
  return head[0] == 0x76 && head[1] == 0x2f && head[2] == 0x31 && head[3] == 0x01;
}

bool hasExrExtension(const std::string& path) {
  const std::size_t dot = path.find_last_of("./");
  if (dot == std::string::npos || path[dot] != '.') return false;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == "exr" || ext == "sxr" || ext == "mxr";
}

std::unique_ptr<ImageReader> openExr(const std::string& path) {
  return std::make_unique<ExrReader>(path);
}

void writeExr(const std::string& file, const std::string& target, int width, int height,
              const float* rgb, bool cubeEnvmap) {
  useAllCoresForExr();
  try {
    Imf::Header header(width, height);  // ZIP compression, increasing y, aspect 1
    for (const char* name : {"R", "G", "B"})
      header.channels().insert(name, Imf::Channel(Imf::HALF));
    if (cubeEnvmap) Imf::addEnvmap(header, Imf::ENVMAP_CUBE);
    Imf::OutputFile out(file.c_str(), header);
    // OpenEXR writes only the file's own sample type: the floats are converted to half
    // here (Imath's round to nearest even, as OpenImageIO did), a band of rows at a time so
    // no half copy of the whole image is held.
    constexpr int kBandRows = 256;
    const std::size_t rowValues = 3 * std::size_t(width);
    std::vector<half> band(rowValues * std::size_t(std::min(height, kBandRows)));
    for (int y0 = 0; y0 < height; y0 += kBandRows) {
      const int rows = std::min(kBandRows, height - y0);
      const float* from = rgb + std::size_t(y0) * rowValues;
      for (std::size_t i = 0; i < std::size_t(rows) * rowValues; ++i) band[i] = half(from[i]);
      const std::size_t xStride = 3 * sizeof(half), yStride = xStride * std::size_t(width);
      const Imath::Box2i bandWindow(Imath::V2i(0, y0), Imath::V2i(width - 1, y0 + rows - 1));
      Imf::FrameBuffer frame;
      const char* names[] = {"R", "G", "B"};
      for (int c = 0; c < 3; ++c) {
        frame.insert(names[c],
                     Imf::Slice(Imf::HALF, slotBase(band.data() + c, bandWindow, xStride, yStride),
                                xStride, yStride));
      }
      out.setFrameBuffer(frame);
      out.writePixels(rows);
    }
  } catch (const std::exception& e) {
    throwRuntimeError(target, std::string("cannot write OpenEXR image: ") + e.what());
  }
}

// OpenEXR 3.1 allocates (and clears) whatever size a header attribute declares before
// reading it, so a 100-byte file declaring a 2 GB string takes seconds and gigabytes.
// The attribute sizes are checked against the file first: name\0 type\0 int32 size
// (little-endian, as OpenEXR writes) then the value; a header ends with an empty name.
// Anything else odd is left to OpenEXR to report.
void checkExrHeader(const std::string& path, std::uintmax_t fileSize) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), sizeof head)) return;
  if (head[0] != 0x76 || head[1] != 0x2f || head[2] != 0x31 || head[3] != 0x01)
    return;                                      // not OpenEXR
  const bool multipart = (head[5] & 0x10) != 0;  // version flag bit 12
  auto readName = [&](std::string& s) {
    s.clear();
    for (char c; in.get(c);) {
      if (c == '\0') return true;
      if (s.size() >= 255) return false;
      s += c;
    }
    return false;
  };
  for (int header = 0; header < 1000; ++header) {
    for (int attribute = 0; attribute < 10000; ++attribute) {
      std::string name, type;
      if (!readName(name)) return;
      if (name.empty()) break;  // the end of this header
      unsigned char bytes[4];
      if (!readName(type) || !in.read(reinterpret_cast<char*>(bytes), 4)) return;
      const std::int64_t size =
          std::int32_t(std::uint32_t(bytes[0]) | std::uint32_t(bytes[1]) << 8 |
                       std::uint32_t(bytes[2]) << 16 | std::uint32_t(bytes[3]) << 24);
      const std::int64_t left = std::int64_t(fileSize) - std::int64_t(in.tellg());
      if (size < 0 || size > left) {
        throwInputError(path, "OpenEXR header attribute '" + name + "' declares " +
                                  std::to_string(size) + " bytes, more than the file's " +
                                  std::to_string(fileSize) + " bytes hold");
      }
      if (name == "dataWindow" && type == "box2i" && size == 16) {
        // OpenEXR sizes its chunk table from this before reading any pixel: refuse a
        // huge declared image here, with the same message as loadImage.
        std::int32_t box[4];
        if (!in.read(reinterpret_cast<char*>(box), sizeof box)) return;
        const std::int64_t w = std::int64_t(box[2]) - box[0] + 1,
                           h = std::int64_t(box[3]) - box[1] + 1;
        if (w > 0 && h > 0 && double(w) * double(h) > double(kMaxImagePixels))
          throwTooLarge(path, w, h);
        continue;
      }
      in.seekg(size, std::ios::cur);
    }
    if (!multipart || in.peek() == 0 || in.peek() == EOF) return;
  }
}

}  // namespace envlight::detail
