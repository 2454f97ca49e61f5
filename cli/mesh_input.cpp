#include "mesh_input.h"

#include <algorithm>

#include "envlight/core/error.h"
#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/scenes.h"

namespace envlight::cli {

MeshInput loadMeshInput(const std::string& meshPath, const std::string& scene, int frame,
                        const std::string& defaultMesh) {
  MeshInput input;
  if (!scene.empty() && !meshPath.empty())
    throwUsageError("--mesh", "give --mesh FILE or --scene NAME, not both");
  if (!scene.empty()) {
    input.mesh = makeBuiltinScene(scene);
    input.name = "scene " + scene;
  } else {
    input.name = meshPath.empty() ? defaultMesh : meshPath;
    if (input.name.empty()) throwUsageError("--mesh", "give --mesh FILE or --scene NAME");
    input.mesh = loadMesh(input.name);
  }
  const int frames = int(frameCount(input.mesh));
  if (frame < 0 || frame >= frames) {
    throwUsageError("--frame", "frame " + std::to_string(frame) + " out of range (the mesh has " +
                                   std::to_string(frames) + " frames)");
  }
  input.frame = frame;
  input.pose = poseAtFrame(input.mesh, std::size_t(frame));
  return input;
}

}  // namespace envlight::cli
