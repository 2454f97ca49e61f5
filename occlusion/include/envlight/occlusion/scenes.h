// Procedural test scenes, generated so that tests and benchmarks need no files:
// the paper's "Torus" and "Shapes" scenes (its table 1), a deforming torus and a skinned tube.
#pragma once

#include <string>
#include <vector>

#include "envlight/occlusion/mesh.h"

namespace envlight {

// A closed torus about the Y axis, `ringSegments` around the ring and `tubeSegments`
// around the tube: ringSegments * tubeSegments vertices (no seam copies), twice as many
// triangles, uv = (ring fraction, tube fraction). The default 40 x 33 gives 1320
// vertices and 2640 triangles (1320 quads: the paper's torus has 1321 vertices and
// "1300 triangles", which only fits if it counts quads).
Mesh makeTorus(int ringSegments = 40, int tubeSegments = 33, float majorRadius = 1.0f,
               float minorRadius = 0.4f);

// Several primitives (icosphere, box, cylinder, small torus) standing on a ground plane,
// about the size of the paper's "Shapes" scene (2072 vertices, 4136 triangles).
Mesh makeShapes();

// An interior lit through a window: a closed room 4 m x 2.8 m x 4 m (x and z in [-2, 2], y
// in [0, 2.8]) whose faces point inward, a window 1.6 m x 1.2 m in its +z wall, and a
// table-sized box on the floor; every face a grid of `cellsPerMetre` cells per metre
// (4: 1,400 vertices). Its creases and the light through its window are the cases a room
// scan or an architectural model puts to the occlusion.
Mesh makeRoom(int cellsPerMetre = 4);

// A torus standing on its rim whose cross-sections twist about the vertical axis, by up
// to +-60 degrees at the top and bottom, over `frames` keyframes at 30 fps (one period).
Mesh makeTwistingTorus(int frames = 60);

// A tube lying above a ground plane, skinned to two joints (skin.h), whose outer half
// bends up by up to 70 degrees at its middle and back over a 2 s loop (60 frames at
// 30 fps): the skinned counterpart of the twisting torus. 512 + 289 vertices.
Mesh makeBendingTube();

// Icosahedron subdivided `levels` times, projected to a sphere (convex: a test case
// that must stay unoccluded).
Mesh makeIcosphere(int levels, float radius = 1.0f);

// A flat square grid in the XZ plane, facing +Y, `cells` x `cells` quads.
Mesh makePlane(int cells, float size);

// The built-in scene names accepted by the command line: torus, shapes, room,
// twisting-torus, bending-tube.
std::vector<std::string> builtinSceneNames();
// Throws Error(Usage) for an unknown name, listing the valid ones.
Mesh makeBuiltinScene(const std::string& name);

// Appends `part` to `scene`, offset by `translation`; keyframes are not merged.
void appendMesh(Mesh& scene, const Mesh& part, glm::vec3 translation);

}  // namespace envlight
