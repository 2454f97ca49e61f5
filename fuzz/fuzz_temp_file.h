// The mesh and image loaders take a path (assimp and OpenImageIO pick the reader by the
// extension, envlight picks OpenEXR by content; all read files themselves), so a fuzz
// input is written to a file first: one per process, in /dev/shm when it exists (memory,
// not disk), rewritten for each input.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace envlight::fuzz {

inline std::string writeFuzzFile(const std::uint8_t* data, std::size_t size,
                                 const std::string& extension) {
  static const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm")
                                               ? "/dev/shm"
                                               : std::filesystem::temp_directory_path();
  const std::string path =
      (dir / ("envlight-fuzz-" + std::to_string(::getpid()) + extension)).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace envlight::fuzz
