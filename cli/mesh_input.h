// The mesh a command works on: a file (--mesh) or a built-in scene (--scene), and the
// pose (--frame) of an animated one.
#pragma once

#include <string>
#include <vector>

#include "envlight/occlusion/mesh.h"

namespace envlight::cli {

struct MeshInput {
  Mesh mesh;
  std::string name;  // the file, or "scene NAME"
  int frame = 0;
  std::vector<glm::vec3> pose;  // animation.h's poseAtFrame(mesh, frame)
  // The pose: the frame of an animated mesh (keyframe or skinned), else the rest positions.
  const std::vector<glm::vec3>& positions() const { return pose; }
};

// `defaultMesh` is used when both `meshPath` and `scene` are empty (empty: a usage error).
// Throws Error(Usage, "--frame") for a frame the mesh does not have.
MeshInput loadMeshInput(const std::string& meshPath, const std::string& scene, int frame,
                        const std::string& defaultMesh = {});

}  // namespace envlight::cli
