// A ground that catches the mesh's shadows: a subdivided square appended under the mesh's
// bounds, so that disks, tree and every occlusion path see it as part of the mesh (it
// receives occlusion from the mesh and occludes it: contact shadows).
#pragma once

#include <string>

#include "envlight/occlusion/mesh.h"

namespace envlight {

struct GroundOptions {
  int cells = 48;       // per side; the disks should be about the size of the mesh's
  float extent = 2.0f;  // half the side, in bounding radii of the mesh
};

// The lowest Y of `mesh` over its rest pose and keyframes, the ground's height (a hair
// below it, 1e-4 of the radius, so that no ground vertex welds to a mesh vertex).
float groundHeight(const Mesh& mesh);

// `mesh` with the ground appended (vertices and triangles after the mesh's own): +Y facing, centred
// under the mesh's bounds, static in every keyframe. UVs (when the mesh has them) are the grid's,
// moved off the unit square so they never overlap the mesh's own. Skinned meshes: Error(Usage,
// "--ground").
Mesh withGround(const Mesh& mesh, const GroundOptions& options = {});

}  // namespace envlight
