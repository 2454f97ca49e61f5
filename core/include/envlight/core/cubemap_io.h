// Reading and writing cube maps (cubemap.h) in four layouts, through image_io.h (OpenEXR
// directly, other formats through the OpenImageIO module).
// Writes are atomic (AtomicFile): a failure never leaves a half-written file, and a
// malformed cube is rejected before anything is created.
//
// Faces in memory are always in the OpenGL orientation of cubemap.h. The layouts:
//
// Stacked -- the OpenEXR cube-face environment map: one N x 6N image, faces top to
//   bottom in the order +X, -X, +Y, -Y, +Z, -Z, each in OpenEXR's own face orientation
//   (ImfEnvmap.h, "Cube Map", and CubeMap::pixelPosition in ImfEnvmap.cpp), which is not
//   OpenGL's: with row 0 at the top,
//     +X: columns run -Z -> +Z, rows +Y -> -Y     -X: columns +Z -> -Z, rows +Y -> -Y
//     +Y: columns -X -> +X, rows +Z -> -Z         -Y: columns -X -> +X, rows -Z -> +Z
//     +Z: columns +X -> -X, rows +Y -> -Y         -Z: columns -X -> +X, rows +Y -> -Y
//   i.e. the OpenGL face mirrored left-right for the four side faces and flipped top-bottom
//   for +Y and -Y; the conversion is done here. EXR files carry the header attribute
//   envmap = ENVMAP_CUBE (Imf::addEnvmap, ImfStandardAttributes.h; OIIO reports it as
//   textureformat "CubeFace Environment" plus "oiio:sampleborder" = 1), so exrenvmap, OIIO
//   and other OpenEXR tools recognise the file as a cube map. Other formats get the same
//   pixels without the attribute.
//   Caveat: OpenEXR places face pixel centres on the face borders (pixel k at
//   2k / (N - 1) - 1, the reason for OIIO's "sampleborder"); envlight keeps OpenGL's texel
//   centres ((k + 0.5) / N), so OpenEXR tools see each face stretched by N / (N - 1),
//   half a texel at the edges. Converting would need resampling and would break exact round
//   trips, so the pixels are kept.
//
// FaceFiles -- six N x N images, in OpenGL orientation exactly as in memory (row 0 first),
//   ready for glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, ...). The path is a
//   pattern with exactly one "%s", replaced by px, nx, py, ny, pz, nz (cubeFaceSuffix), e.g.
//   "sky_%s.exr" -> sky_px.exr ... sky_nz.exr. No other '%' may appear.
//
// HorizontalCross -- one 4N x 3N image, cells (column, row) in units of N:
//             +Y(1,0)
//     -X(0,1) +Z(1,1) +X(2,1) -Z(3,1)
//             -Y(1,2)
//   every face in OpenGL orientation, unrotated; unused cells are black. This unfolding is
//   continuous across every edge that touches in the picture (e.g. the +Z/+X edge is
//   x = z = 1 in both).
//
// VerticalCross -- one 3N x 4N image:
//             +Y(1,0)
//     -X(0,1) +Z(1,1) +X(2,1)
//             -Y(1,2)
//             -Z(1,3)  rotated 180 degrees (its y = -1 edge meets -Y)
//   the other faces as in the horizontal cross.
//
// Both crosses follow the common convention of cmft (dariomanesku/cmft, image.cpp,
// imageCrossFromCubemap: same cells, "Transform -z image face properly" by flipping -Z in
// x and y for the vertical cross only) and Filament's cmgen (the same horizontal cross
// cells), whose faces are the OpenGL/Direct3D faces used here.
#pragma once

#include <string>
#include <vector>

#include "envlight/core/cubemap.h"
#include "envlight/core/image.h"

namespace envlight {

enum class CubeLayout { Stacked, FaceFiles, HorizontalCross, VerticalCross };

// "stacked", "faces", "hcross", "vcross".
const char* cubeLayoutName(CubeLayout layout);

// The OpenEXR "envmap" header attribute of a file (for other formats, OIIO's
// "textureformat" "CubeFace Environment" / "LatLong Environment"). None for files without
// it and for formats that cannot carry it. Throws Error(Input) when the file cannot be opened.
enum class EnvmapAttribute { None, LatLong, Cube };
EnvmapAttribute readEnvmapAttribute(const std::string& path);

// What a single image file holds, judged from its header alone:
//   envmap attribute Cube            -> Stacked (must be N x 6N)
//   envmap attribute LatLong         -> lat-long
//   otherwise by aspect: 1:6 -> Stacked, 4:3 -> HorizontalCross, 3:4 -> VerticalCross,
//   2:1 -> lat-long.
// A lat-long map is not read here: `latLong` is set so the caller loads it with loadImage
// (or resamples it with cubemapFromLatLong). Any other shape is an Error(Input) that names
// the accepted ones.
struct DetectedLayout {
  bool latLong = false;
  CubeLayout layout = CubeLayout::Stacked;  // when !latLong; never FaceFiles
  int width = 0;
  int height = 0;
  EnvmapAttribute envmap = EnvmapAttribute::None;
};
DetectedLayout detectCubemapLayout(const std::string& path);

struct LoadedCubemap {
  Cubemap cube;
  CubeLayout layout = CubeLayout::Stacked;
  std::vector<std::string> warnings;  // from loadImage (8-bit sRGB inputs); never printed
};

// True when `path` is a face-file pattern (contains "%s").
bool isCubeFacePattern(const std::string& path);
// The file name of one face: the pattern with "%s" replaced by cubeFaceSuffix(face).
// Throws Error(Usage) naming the pattern unless it has exactly one "%s" and no other '%'.
std::string cubeFacePath(const std::string& pattern, CubeFace face);

// Reads a cube: a face-file pattern when isCubeFacePattern(path), otherwise one image whose
// layout detectCubemapLayout finds. A 2:1 lat-long file is an Error(Input) saying so
// (call detectCubemapLayout first to route lat-long maps elsewhere). Errors are
// Error(Input) naming the offending file: missing files (all missing faces are listed),
// non-square faces, faces of different sizes, shapes that fit no layout.
LoadedCubemap readCubemap(const std::string& pathOrPattern);
// The same with the layout given; the file must have that layout's shape.
LoadedCubemap readCubemap(const std::string& pathOrPattern, CubeLayout layout);

// Writes `cube` as 16-bit half (EXR; other extensions through OIIO's module) in `layout`. For
// FaceFiles `pathOrPattern` is a pattern as above and all six files are written before any
// is renamed into place. A malformed cube (faces not all size x size) is an Error(Input)
// naming the target, and nothing is written; write failures are Error(Runtime).
void writeCubemap(const std::string& pathOrPattern, const Cubemap& cube, CubeLayout layout);

// The single image of a Stacked or cross layout, and its inverse (`subject` names the
// source in errors: wrong shape is an Error(Input)). Exposed for tools and tests.
ImageRGB assembleCubemapImage(const Cubemap& cube, CubeLayout layout);
Cubemap splitCubemapImage(const ImageRGB& image, CubeLayout layout, const std::string& subject);

}  // namespace envlight
