#include "gltf_check.h"

#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "envlight/core/error.h"

namespace envlight::detail {

namespace {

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

}  // namespace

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

}  // namespace envlight::detail
