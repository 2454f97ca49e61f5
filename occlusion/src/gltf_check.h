// A guard in front of assimp's glTF 2.0 reader (mesh_io.cpp's loadMesh).
#pragma once

#include <cstdint>
#include <string>

namespace envlight::detail {

// assimp 5.2 reads a skin's inverseBindMatrices through its reference whether or not the
// skin has one (glTF makes them optional, identity by default) and dereferences null: a
// crash on a valid file (found by fuzz_mesh). Refuses such a file, naming the skin, as an
// Error(Input). `path` is a .gltf (JSON) or .glb (binary, its first chunk the JSON); a
// file whose JSON does not parse is left to assimp, which reports it.
void checkGltfSkins(const std::string& path, std::uintmax_t fileSize);

}  // namespace envlight::detail
