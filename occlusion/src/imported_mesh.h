// A mesh as mesh_io's reader process (isolated_call.h) builds it, welded but not yet
// validated, and its trip through the pipe to the parent. Private to occlusion.
#pragma once

#include "envlight/occlusion/mesh.h"
#include "isolated_call.h"

namespace envlight::detail {

struct ImportedMesh {
  Mesh mesh;  // normals empty unless normalsFromFile; name unset
  bool normalsFromFile = false;
};

void writeImportedMesh(PipeWriter& out, const ImportedMesh& imported);
ImportedMesh readImportedMesh(PipeReader& in);

}  // namespace envlight::detail
