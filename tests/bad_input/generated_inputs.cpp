#include "generated_inputs.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "envlight/core/image.h"
#include "envlight/core/image_io.h"

namespace envlight::test {

namespace {

namespace fs = std::filesystem;

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// An EXR header attribute is "name\0type\0" + int32 size + value; dataWindow is a box2i
// (xMin, yMin, xMax, yMax). Patching it makes the header declare a huge image while the
// file stays a few hundred bytes: the loader must refuse before allocating.
void patchDataWindow(const fs::path& p, std::int32_t width, std::int32_t height) {
  std::string bytes = readBytes(p);
  const std::string key("dataWindow\0box2i\0", 17);
  const std::size_t at = bytes.find(key);
  if (at == std::string::npos) throw std::runtime_error("no dataWindow in " + p.string());
  const std::int32_t box[4] = {0, 0, width - 1, height - 1};
  std::memcpy(&bytes[at + key.size() + 4], box, sizeof box);
  writeBytes(p, bytes);
}

}  // namespace

void writeGeneratedInputs(const fs::path& dir) {
  writeLinearImage((dir / "valid.exr").string(), ImageRGB(64, 32, glm::vec3(1.0f)));
  {
    const std::string whole = readBytes(dir / "valid.exr");
    writeBytes(dir / "truncated.exr", whole.substr(0, whole.size() / 2));
  }
  writeLinearImage((dir / "huge_header.exr").string(), ImageRGB(8, 4, glm::vec3(1.0f)));
  patchDataWindow(dir / "huge_header.exr", 200000, 100000);
  {
    ImageRGB nan(8, 4, glm::vec3(1.0f)), inf(8, 4, glm::vec3(1.0f));
    nan.at(5, 1).r = NAN;
    inf.at(2, 3).b = INFINITY;
    writeLinearImage((dir / "nan.exr").string(), nan);
    writeLinearImage((dir / "inf.exr").string(), inf);
  }
  writeLinearImage((dir / "tiny.exr").string(), ImageRGB(4, 2, glm::vec3(1.0f)));
  {
    std::ofstream j(dir / "too_many_lights.json");
    j << "{\"lights\": [\n";
    for (int i = 0; i < 4097; ++i)
      j << (i ? ",\n" : "") << R"({"type": "directional", "direction": [0, 1, 0]})";
    j << "]}\n";
  }
  std::ofstream(dir / "probe_inside.json")
      << "{\"probe_position\": [0, 0, 0],\n \"lights\": [\n"
         "  {\"type\": \"sphere\", \"position\": [0, 0.5, 0], \"radius\": 1}]}\n";
}

void writeBigGrid(const fs::path& path) {
  // A bumpy 400 x 400 grid: enough self-occlusion that the Embree reference at many
  // rays runs for tens of seconds, so an interrupt lands mid-run.
  std::ofstream obj(path);
  constexpr int n = 400;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      obj << "v " << i * 0.01 << " " << 0.05 * std::sin(i * 0.3) * std::cos(j * 0.2) << " "
          << -j * 0.01 << "\n";
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i + 1;
      obj << "f " << a << " " << a + 1 << " " << a + n + 1 << "\nf " << a << " " << a + n + 1 << " "
          << a + n << "\n";
    }
}

}  // namespace envlight::test
