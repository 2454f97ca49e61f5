// Guards in front of assimp 5.2's mesh readers (mesh_io.cpp's loadMesh). Each refuses, as
// an Error(Input) naming the file, a header that would make its reader allocate without
// bound, loop or crash: faults the fuzzer found, which later assimp releases mostly fix.
// assimp also runs in a child process (isolated_call.h), so a fault no guard names is
// still the file's error; the guards stay for their precise messages, and because a
// child cannot stop a declared count from allocating gigabytes.
#pragma once

#include <cstdint>
#include <string>

namespace envlight::detail {

// The guards of every format the file is taken for, by its extension or by its first bytes
// (assimp falls back to sniffing them): PLY and OFF headers whose counts exceed what the
// file's size can hold, or whose elements assimp mishandles, and glTF skins without
// inverseBindMatrices.
void guardReaders(const std::string& path, std::uintmax_t fileSize);

// Whether the file is taken for MD2 (by its extension, as assimp takes it).
bool isMd2(const std::string& path);

// An MD2's keyframe count, from its header ("IDP2", version 8; num_frames is the 11th
// int32, at offset 40): 1 to 1024, else an Error(Input).
int md2FrameCount(const std::string& path);

}  // namespace envlight::detail
