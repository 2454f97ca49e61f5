// Loading meshes through assimp (OBJ, PLY, glTF/GLB, FBX, MD2 and the other formats
// assimp reads) into envlight's Mesh.
#pragma once

#include <cstddef>
#include <string>

#include "envlight/occlusion/mesh.h"

namespace envlight {

struct MeshLoadReport {
  std::size_t degenerateTriangles = 0;  // zero-area triangles kept in the mesh
  bool normalsFromFile = false;         // else area-weighted from the faces
  std::size_t keyframes = 0;            // MD2 keyframes read (0 for static meshes)
  std::size_t skinJoints = 0;           // joints of an animated (skinned) scene, else 0
  double animationSeconds = 0.0;        // its clip's length
};

// Reads every mesh of the file, with node transforms applied, as one Mesh. Vertices that
// the file repeats per face corner are welded when they agree exactly in position (in
// every keyframe), normal and texture coordinate. MD2 files are read with all their
// keyframes (assimp exposes one keyframe per import), played at 10 frames per second,
// the rate Quake II plays MD2 animations at (assimp already turns MD2's Z up into +Y up).
// A file with an animation (glTF/FBX/Collada skins, or animated nodes) becomes a skinned
// mesh (skin.h) playing its first clip, looping; its frame k is the time k / 30 s, and
// `positions` is the pose at time 0. Without an animation, bones are ignored.
// Throws Error(Input) naming `path` for a missing, unreadable or invalid file.
Mesh loadMesh(const std::string& path, MeshLoadReport* report = nullptr);

}  // namespace envlight
