// Where the viewer's meshes and environments come from: files, builtin scenes, and the
// bundled envmaps/ folder (core/data_paths.h).
#pragma once

#include <string>
#include <vector>

#include "envlight/core/image.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/sh/lights.h"

namespace envlight::view {

// A file path as it is, or a builtin scene name (torus, shapes, room, twisting-torus, bending-tube)
// when no such file exists. Throws Error(Input) for an unreadable file.
Mesh loadSceneMesh(const std::string& pathOrScene);

// An existing file as it is; otherwise a bundled map by name ("studio" or "studio.exr");
// otherwise the argument unchanged (loading then names it in the error).
std::string resolveEnvironmentArgument(const std::string& argument);

// The bundled lat-long maps (envmaps/*.exr, *.hdr), sorted.
std::vector<std::string> bundledEnvironments();

// A lat-long map as scene-linear RGB with negatives clamped; NaN/Inf is Error(Input).
// Notes (clamped pixels, sRGB linearisation) are appended to `notes`.
ImageRGB loadEnvironment(const std::string& path, std::vector<std::string>& notes);

// A bake named on the command line or in a script (a bake's output folder or its sh.json),
// read once so that a bad one is an error where it is named: Error(Input) naming the file.
struct BakeFile {
  std::string path;       // the sh.json
  std::string sourceMap;  // the map it was baked from, as sh.json names it
};
BakeFile checkBake(const std::string& fileOrBakeFolder);

// The lights of a lights.json (docs/cli.md), as the user lights: Error(Input) naming the file.
std::vector<sh::Light> loadLightsFile(const std::string& path);

// What a file dropped on the window stands for: an image is a map; a folder, a file named
// sh.json or JSON whose "format" is "envlight-sh" a bake; other JSON a lights.json; anything
// else a mesh. Error(Input) for a .json that cannot be read.
enum class DroppedKind { Environment, Bake, Lights, Mesh };
DroppedKind droppedKind(const std::string& path);

}  // namespace envlight::view
