#include "scene_source.h"

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "envlight/core/data_paths.h"
#include "envlight/core/file_extension.h"
#include "envlight/core/image_io.h"
#include "envlight/core/text_file.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/sh/hygiene.h"
#include "envlight/sh/sh_json.h"

namespace envlight::view {

namespace fs = std::filesystem;

Mesh loadSceneMesh(const std::string& pathOrScene) {
  std::error_code ec;
  if (!fs::exists(pathOrScene, ec)) {
    const std::vector<std::string> names = builtinSceneNames();
    if (std::find(names.begin(), names.end(), pathOrScene) != names.end())
      return makeBuiltinScene(pathOrScene);
  }
  return loadMesh(pathOrScene);
}

std::string resolveEnvironmentArgument(const std::string& argument) {
  std::error_code ec;
  if (fs::exists(argument, ec)) return argument;
  for (const std::string& candidate : {"envmaps/" + argument, "envmaps/" + argument + ".exr"}) {
    const std::string bundled = bundledPath(candidate);
    if (fs::is_regular_file(bundled, ec)) return bundled;
  }
  return argument;
}

std::vector<std::string> bundledEnvironments() {
  std::vector<std::string> maps;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(bundledPath("envmaps"), ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".exr" || ext == ".hdr"))
      maps.push_back(entry.path().string());
  }
  std::sort(maps.begin(), maps.end());
  return maps;
}

ImageRGB loadEnvironment(const std::string& path, std::vector<std::string>& notes) {
  LoadedImage loaded = loadImage(path);
  for (const std::string& w : loaded.warnings) notes.push_back(w);
  const sh::HygieneReport report = sh::sanitiseEnvironment(loaded.image, path);
  if (report.clampedNegatives > 0) notes.push_back(path + ": " + sh::describe(report));
  return std::move(loaded.image);
}

BakeFile checkBake(const std::string& fileOrBakeFolder) {
  BakeFile bake;
  bake.path = sh::shJsonPath(fileOrBakeFolder);
  bake.sourceMap = sh::readShJson(readTextFile(bake.path), bake.path).sourceFile;
  return bake;
}

std::vector<sh::Light> loadLightsFile(const std::string& path) {
  glm::dvec3 probe(0.0);  // a bake's probe_position: the viewer shades the mesh where it is
  return sh::parseLightsJson(readTextFile(path), path, probe);
}

DroppedKind droppedKind(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec) || fs::path(path).filename() == "sh.json")
    return DroppedKind::Bake;
  const std::string ext = lowercaseExtension(path);
  if (ext == ".json") {
    const nlohmann::json j = nlohmann::json::parse(readTextFile(path), nullptr, false);
    const bool bake = j.is_object() && j.contains("format") && j["format"] == "envlight-sh";
    return bake ? DroppedKind::Bake : DroppedKind::Lights;
  }
  for (const char* e : {".exr", ".hdr", ".pfm", ".tif", ".tiff", ".png", ".jpg", ".jpeg"})
    if (ext == e) return DroppedKind::Environment;
  return DroppedKind::Mesh;
}

}  // namespace envlight::view
