#include "png_check.h"

#include <fstream>

#include "envlight/core/error.h"

namespace envlight::detail {

void checkPngChunks(const std::string& path, std::uintmax_t fileSize) {
  std::ifstream in(path, std::ios::binary);
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), sizeof head)) return;
  for (int i = 0; i < 8; ++i)
    if (head[i] != kSignature[i]) return;  // not PNG
  // Chunks (PNG specification, 5.3): a 4-byte big-endian length, a 4-byte type, the data
  // and a 4-byte CRC; the last is IEND.
  std::uintmax_t at = sizeof head;
  for (;;) {
    unsigned char chunk[8];
    if (!in.read(reinterpret_cast<char*>(chunk), sizeof chunk)) return;
    const std::uintmax_t length = std::uintmax_t(chunk[0]) << 24 | std::uintmax_t(chunk[1]) << 16 |
                                  std::uintmax_t(chunk[2]) << 8 | std::uintmax_t(chunk[3]);
    const std::string type(reinterpret_cast<const char*>(chunk + 4), 4);
    const std::uintmax_t left = fileSize - (at + sizeof chunk);
    if (length > left) {
      throwInputError(path, "PNG chunk '" + type + "' declares " + std::to_string(length) +
                                " bytes, more than the file's " + std::to_string(fileSize) +
                                " bytes hold");
    }
    if (type == "IEND") return;
    at += sizeof chunk + length + 4;
    in.seekg(std::streamoff(at));
  }
}

}  // namespace envlight::detail
