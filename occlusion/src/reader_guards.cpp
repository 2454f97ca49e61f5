#include "reader_guards.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "envlight/core/error.h"
#include "envlight/core/file_extension.h"

namespace envlight::detail {

namespace {

// The file's first bytes, which the format checks compare with each magic string.
std::string fileHead(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  return head;
}

bool startsWith(const std::string& head, const std::string& magic) {
  return head.compare(0, magic.size(), magic) == 0;
}

// Ignoring case (`magic` lower case), as assimp's token search compares.
bool startsWithNoCase(std::string head, const std::string& magic) {
  std::transform(head.begin(), head.end(), head.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return startsWith(head, magic);
}

// assimp's PLY reader trusts the header's element counts (a declared 10^11 vertices
// makes it loop for many minutes) and loops forever on some headers without elements,
// so the header is checked first: it must end with an exact `end_header` line and
// declare vertex and face elements, each once, and, as every element takes at least one
// byte, no count may exceed the file's size. A second vertex or face element makes
// assimp 5.2's reader write past the buffer it sized by the first (found by fuzz_mesh:
// the overrun, in uninstrumented code, surfaced later as an ASan bad-free in another
// object's delete, at process exit or in ~Importer; valgrind shows the write).
void checkPlyHeader(const std::string& path, std::uintmax_t fileSize) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int vertexLine = 0, faceLine = 0;
  for (int lineNo = 1; lineNo <= 1000 && std::getline(in, line); ++lineNo) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "end_header") {
      if (!vertexLine || !faceLine) {
        throwInputError(path, std::string("PLY header declares no ") +
                                  (vertexLine ? "face" : "vertex") + " element");
      }
      return;
    }
    if (line.rfind("element ", 0) != 0) continue;
    std::istringstream fields(line.substr(8));
    std::string name, count;
    fields >> name >> count;
    const bool digits =
        !count.empty() && count.size() <= 19 &&
        std::all_of(count.begin(), count.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!digits || std::stoull(count) > fileSize) {
      throwInputError(path, "PLY header line " + std::to_string(lineNo) + " declares '" + count +
                                "' " + name + " elements, more than the file's " +
                                std::to_string(fileSize) + " bytes can hold");
    }
    for (auto [element, first] : {std::pair{"vertex", &vertexLine}, std::pair{"face", &faceLine}}) {
      if (name != element) continue;
      if (*first) {
        throwInputError(path, "PLY header declares the " + name + " element twice (lines " +
                                  std::to_string(*first) + " and " + std::to_string(lineNo) + ")");
      }
      *first = lineNo;
    }
  }
  throwInputError(path, "PLY header has no end_header line within 1000 lines");
}

// assimp 5.2's OFF reader allocates the vertex and face arrays its header declares before
// reading a line (a face count of 90 digits, wrapped to 32 bits, asked for 61 GB: found by
// fuzz_mesh; later assimp releases cap the counts). As for PLY, no count may exceed the
// file's size. The header's counts are its first numbers outside blank and '#' lines,
// after an optional keyword ending in "OFF" ([ST][C][N][4][n]OFF): the dimension of the
// `n` form, then the vertex, face and edge counts, of which that reader takes the leading
// digits; the first three are checked.
void checkOffHeader(const std::string& path, std::uintmax_t fileSize) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> counts;
  std::string line;
  for (int lineNo = 1; lineNo <= 1000 && counts.size() < 3 && std::getline(in, line); ++lineNo) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    for (std::string t; counts.size() < 3 && fields >> t;) {
      const std::size_t keyword = t.find("OFF");
      if (keyword != std::string::npos && keyword <= 6) t.erase(0, keyword + 3);
      if (!t.empty()) counts.push_back(t);
    }
  }
  for (const std::string& count : counts) {
    const std::size_t digits = std::size_t(
        std::find_if(count.begin(), count.end(), [](unsigned char c) { return !std::isdigit(c); }) -
        count.begin());
    if (digits == 0) continue;  // no number: assimp refuses the header itself
    if (digits > 19 || std::stoull(count.substr(0, digits)) > fileSize) {
      const std::string shown = digits > 24 ? count.substr(0, 20) + "..." : count.substr(0, digits);
      throwInputError(path, "OFF header declares a count of " + shown + " (" +
                                std::to_string(digits) + " digits), more than the file's " +
                                std::to_string(fileSize) + " bytes can hold");
    }
  }
}

// The JSON of a .gltf, or of a .glb's first chunk (12-byte header "glTF", version,
// length; then the chunk's length, its type "JSON" and its bytes), or empty.
std::string gltfJson(const std::string& path, std::uintmax_t fileSize) {
  std::ifstream in(path, std::ios::binary);
  char header[20] = {};
  if (!in.read(header, sizeof header) || std::memcmp(header, "glTF", 4) != 0) {
    in.clear();
    in.seekg(0);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::uint32_t length = 0;
  std::memcpy(&length, header + 12, 4);
  if (std::memcmp(header + 16, "JSON", 4) != 0 || length > fileSize - sizeof header) return {};
  std::string json(length, '\0');
  if (!in.read(json.data(), std::streamsize(length))) return {};
  return json;
}

// assimp 5.2 reads a skin's inverseBindMatrices through its reference whether or not the
// skin has one (glTF makes them optional, identity by default) and dereferences null: a
// crash on a valid file (found by fuzz_mesh). Such a file is refused, naming the skin. A
// file whose JSON does not parse is left to assimp, which reports it (or crashes in the
// child process: isolated_call.h).
void checkGltfSkins(const std::string& path, std::uintmax_t fileSize) {
  const nlohmann::json gltf = nlohmann::json::parse(gltfJson(path, fileSize), nullptr, false);
  if (!gltf.is_object() || !gltf.contains("skins") || !gltf["skins"].is_array()) return;
  const nlohmann::json& skins = gltf["skins"];
  for (std::size_t k = 0; k < skins.size(); ++k) {
    if (!skins[k].is_object() || !skins[k].contains("inverseBindMatrices")) {
      throwInputError(path, "glTF skin " + std::to_string(k) +
                                " has no inverseBindMatrices, which the mesh importer (assimp "
                                "5.2) cannot read without: give it its matrices (identity ones "
                                "are the default)");
    }
  }
}

}  // namespace

void guardReaders(const std::string& path, std::uintmax_t fileSize) {
  // By content too: assimp falls back to sniffing, so PLY bytes under another extension
  // still reach its PLY reader.
  const std::string ext = lowercaseExtension(path);
  const std::string head = fileHead(path);
  if (ext == ".ply" || startsWith(head, "ply")) checkPlyHeader(path, fileSize);
  if (ext == ".off" || startsWithNoCase(head, "off")) checkOffHeader(path, fileSize);
  if (ext == ".gltf" || ext == ".glb" || startsWith(head, "glTF")) checkGltfSkins(path, fileSize);
}

bool isMd2(const std::string& path) {
  return lowercaseExtension(path) == ".md2";
}

int md2FrameCount(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<std::int32_t, 17> header{};
  if (!in.read(reinterpret_cast<char*>(header.data()), sizeof(header))) {
    throwInputError(path, "MD2 header is truncated");
  }
  if (std::memcmp(header.data(), "IDP2", 4) != 0 || header[1] != 8) {
    throwInputError(path, "not an MD2 version 8 file");
  }
  const int frames = header[10];
  if (frames < 1 || frames > 1024) {
    throwInputError(
        path, "MD2 header declares " + std::to_string(frames) + " frames (expected 1 to 1024)");
  }
  return frames;
}

}  // namespace envlight::detail
