// Mesh loading (envlight's checks; assimp and the welding in the reader's child process;
// validation). The first byte picks the format by extension; the rest is the file. A load
// either gives a mesh that passes validateMesh or throws envlight::Error(Input). A crash
// of the child is such an error, so the parent's code fails this target, and libFuzzer
// sees the coverage of that code alone (the child's counters stay in the child). One
// exception: libFuzzer's malloc hook (an allocation past -rss_limit_mb) still reports
// from the child, as it did when assimp ran in this process.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "envlight/core/error.h"
#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/occlusion/mesh_io.h"
#include "fuzz_temp_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  // The formats docs/cli.md promises ("Inputs") plus OFF and STL (simple, common).
  static const char* const kExtensions[] = {".obj", ".ply", ".md2", ".off", ".stl", ".gltf"};
  const std::string ext = kExtensions[data[0] % (sizeof kExtensions / sizeof *kExtensions)];
  const std::string path = envlight::fuzz::writeFuzzFile(data + 1, size - 1, ext);
  try {
    const envlight::Mesh mesh = envlight::loadMesh(path);
    envlight::validateMesh(mesh, path);  // must not throw on what loadMesh returned
    // Every frame of an animation it accepted poses finite vertices (skins included).
    const std::size_t frames = envlight::frameCount(mesh);
    for (std::size_t f : {std::size_t(0), frames / 2, frames - 1}) {
      for (const glm::vec3& p : envlight::poseAtFrame(mesh, f)) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) std::abort();
      }
    }
  } catch (const envlight::Error& e) {
    if (e.kind() != envlight::ErrorKind::Input) std::abort();
  }
  return 0;
}
