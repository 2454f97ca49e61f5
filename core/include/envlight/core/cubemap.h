// Cube maps in the OpenGL convention, the single definition every module uses.
//
// Faces come in OpenGL order +X, -X, +Y, -Y, +Z, -Z (GL_TEXTURE_CUBE_MAP_POSITIVE_X + i).
// A direction d picks its face by the major axis and face coordinates (s, t) by the table
// of the OpenGL specification, section "Cube Map Texture Selection" (8.13 in GL 4.6; the
// same table as EXT_texture_cube_map and Direct3D):
//
//   face   ma    sc    tc          s = (sc / |ma| + 1) / 2
//   +X     +x    -z    -y          t = (tc / |ma| + 1) / 2
//   -X     -x    +z    -y
//   +Y     +y    +x    +z
//   -Y     -y    +x    -z
//   +Z     +z    +x    -y
//   -Z     -z    -x    -y
//
// Texel (i, j) of a face of size N covers s in [i/N, (i+1)/N] and t in [j/N, (j+1)/N]:
// column i follows s and ROW j FOLLOWS t. glTexImage2D / glTexSubImage2D take "the first
// element [as] the lower left corner of the texture image", i.e. the first row uploaded is
// t = 0 (GL 4.6, 8.5 "Texture Image Specification"). Row 0 of an ImageRGB is the first row
// of the file, so uploading each face image row 0 first to POSITIVE_X + i makes an OpenGL
// cube sampler return texel (i, j) for exactly the directions given here; no flip is
// needed. (Shown as a picture, row 0 on top, a face therefore looks mirrored compared with
// a camera inside the cube; that is the OpenGL/RenderMan convention, not an error.)
//
// World axes are those of docs/conventions.md: right-handed, +Y up.
#pragma once

#include <array>
#include <functional>

#include <glm/vec3.hpp>

#include "envlight/core/image.h"

namespace envlight {

enum class CubeFace { PosX, NegX, PosY, NegY, PosZ, NegZ };

constexpr int kCubeFaceCount = 6;
constexpr std::array<CubeFace, kCubeFaceCount> kCubeFaces = {
    CubeFace::PosX, CubeFace::NegX, CubeFace::PosY, CubeFace::NegY, CubeFace::PosZ, CubeFace::NegZ};

constexpr int faceIndex(CubeFace f) {
  return static_cast<int>(f);
}

// "px", "nx", "py", "ny", "pz", "nz": the names used for six face files.
const char* cubeFaceSuffix(CubeFace face);
// "+X", "-X", ... for messages.
const char* cubeFaceName(CubeFace face);

// Six square faces of equal size, indexed by faceIndex(), each an ImageRGB with row 0 =
// the first row stored in files = t near 0 (see above).
struct Cubemap {
  int size = 0;
  std::array<ImageRGB, kCubeFaceCount> faces;

  Cubemap() = default;
  explicit Cubemap(int faceSize, glm::vec3 fill = glm::vec3(0.0f));

  ImageRGB& face(CubeFace f) { return faces[faceIndex(f)]; }
  const ImageRGB& face(CubeFace f) const { return faces[faceIndex(f)]; }

  // size > 0 and every face is size x size.
  bool valid() const;
};

struct CubeCoord {
  CubeFace face = CubeFace::PosX;
  double s = 0.5;  // [0, 1], follows texel columns
  double t = 0.5;  // [0, 1], follows texel rows
};

namespace cube {

// Direction -> face and (s, t) per the table. `d` need not be unit length but must be
// non-zero. Ties between equal-magnitude axes (cube edges and corners, where the
// specification lets implementations choose) go to X before Y before Z.
CubeCoord directionToFace(const glm::dvec3& d);

// (face, s, t) -> unit direction, the inverse of directionToFace. s and t outside [0, 1]
// extrapolate the face plane (used to reach neighbouring faces when filtering).
glm::dvec3 faceToDirection(CubeFace face, double s, double t);

// Unit direction through the centre of texel (i, j) (column i, row j) of a face of size N.
glm::dvec3 texelCentreDirection(CubeFace face, int i, int j, int size);

// Exact solid angle of texel (i, j) of a face of size N, the same on all six faces:
// on the unit-distance face with coordinates x, y in [-1, 1] the solid angle of
// [x0, x1] x [y0, y1] is A(x0, y0) - A(x0, y1) - A(x1, y0) + A(x1, y1) with
// A(x, y) = atan2(x y, sqrt(x^2 + y^2 + 1)) (the integral of the area element
// (1 + x^2 + y^2)^(-3/2)). Summed over the cube it is 4 pi to rounding for every N >= 1.
double texelSolidAngle(int i, int j, int size);

}  // namespace cube

// Bilinear lookup of the cube in direction `d` (non-zero). Texel centres sit at
// s = (i + 0.5) / N; taps that fall off a face are fetched from the neighbouring face
// (the texel containing the extrapolated direction), so there are no seams at edges.
glm::vec3 sampleCubemap(const Cubemap& cube, const glm::dvec3& d);

// A cube of face size `size` holding f at each texel's centre direction (texelCentreDirection).
Cubemap cubemapFromFunction(const std::function<glm::dvec3(const glm::dvec3&)>& f, int size);

// Resamples a lat-long map (latlong.h mapping, non-empty) onto a cube of face size `size`:
// each texel takes the bilinear lookup of the map at its centre direction (u wraps,
// v clamps). A point sampler: for a cube much coarser than the map (size < width / 4)
// prefilter the map first or high frequencies alias.
Cubemap cubemapFromLatLong(const ImageRGB& latlong, int size);

// Resamples a cube onto a width x height lat-long map: each pixel takes sampleCubemap at
// its centre direction.
ImageRGB latLongFromCubemap(const Cubemap& cube, int width, int height);

}  // namespace envlight
