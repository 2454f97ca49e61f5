#include "envlight/core/cubemap.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/latlong.h"

namespace envlight {

const char* cubeFaceSuffix(CubeFace face) {
  static constexpr const char* kNames[kCubeFaceCount] = {"px", "nx", "py", "ny", "pz", "nz"};
  return kNames[faceIndex(face)];
}

const char* cubeFaceName(CubeFace face) {
  static constexpr const char* kNames[kCubeFaceCount] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  return kNames[faceIndex(face)];
}

Cubemap::Cubemap(int faceSize, glm::vec3 fill) : size(faceSize) {
  for (ImageRGB& f : faces) f = ImageRGB(faceSize, faceSize, fill);
}

bool Cubemap::valid() const {
  if (size <= 0) return false;
  const std::size_t texels = std::size_t(size) * std::size_t(size);
  return std::all_of(faces.begin(), faces.end(), [&](const ImageRGB& f) {
    return f.width == size && f.height == size && f.pixels.size() == texels;
  });
}

namespace cube {

CubeCoord directionToFace(const glm::dvec3& d) {
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  // "Cube Map Texture Selection": the major axis picks the face, the table gives sc, tc.
  CubeCoord c;
  double sc = 0.0, tc = 0.0, ma = 0.0;
  if (ax >= ay && ax >= az) {
    ma = ax;
    c.face = d.x > 0 ? CubeFace::PosX : CubeFace::NegX;
    sc = d.x > 0 ? -d.z : d.z;
    tc = -d.y;
  } else if (ay >= az) {
    ma = ay;
    c.face = d.y > 0 ? CubeFace::PosY : CubeFace::NegY;
    sc = d.x;
    tc = d.y > 0 ? d.z : -d.z;
  } else {
    ma = az;
    c.face = d.z > 0 ? CubeFace::PosZ : CubeFace::NegZ;
    sc = d.z > 0 ? d.x : -d.x;
    tc = -d.y;
  }
  if (ma == 0.0) return c;  // zero vector: no direction; the centre of +X
  c.s = 0.5 * (sc / ma + 1.0);
  c.t = 0.5 * (tc / ma + 1.0);
  return c;
}

glm::dvec3 faceToDirection(CubeFace face, double s, double t) {
  // The table inverted with |ma| = 1: a = sc, b = tc on the unit-distance face.
  const double a = 2.0 * s - 1.0, b = 2.0 * t - 1.0;
  glm::dvec3 d(0.0);
  switch (face) {
    case CubeFace::PosX:
      d = {1.0, -b, -a};
      break;
    case CubeFace::NegX:
      d = {-1.0, -b, a};
      break;
    case CubeFace::PosY:
      d = {a, 1.0, b};
      break;
    case CubeFace::NegY:
      d = {a, -1.0, -b};
      break;
    case CubeFace::PosZ:
      d = {a, -b, 1.0};
      break;
    case CubeFace::NegZ:
      d = {-a, -b, -1.0};
      break;
  }
  return glm::normalize(d);
}

glm::dvec3 texelCentreDirection(CubeFace face, int i, int j, int size) {
  return faceToDirection(face, (i + 0.5) / size, (j + 0.5) / size);
}

namespace {
// The solid angle of [0, x] x [0, y] on the unit-distance plane (signed).
double areaElementIntegral(double x, double y) {
  return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0));
}
}  // namespace

double texelSolidAngle(int i, int j, int size) {
  const double x0 = 2.0 * i / size - 1.0, x1 = 2.0 * (i + 1) / size - 1.0;
  const double y0 = 2.0 * j / size - 1.0, y1 = 2.0 * (j + 1) / size - 1.0;
  return areaElementIntegral(x0, y0) - areaElementIntegral(x0, y1) - areaElementIntegral(x1, y0) +
         areaElementIntegral(x1, y1);
}

}  // namespace cube

namespace {

void requireValid(const Cubemap& c, const char* what) {
  if (!c.valid()) {
    throwInputError("", std::string(what) + ": the cubemap is malformed (face size " +
                            std::to_string(c.size) + "; every face must be that size, square)");
  }
}

// Texel (i, j) of `face`, where i or j may lie one texel off the face: such taps are
// taken from the neighbouring face, at the texel holding the extrapolated direction.
const glm::vec3& fetch(const Cubemap& c, CubeFace face, int i, int j) {
  const int n = c.size;
  if (i < 0 || j < 0 || i >= n || j >= n) {
    const glm::dvec3 d = cube::faceToDirection(face, (i + 0.5) / n, (j + 0.5) / n);
    const CubeCoord o = cube::directionToFace(d);
    face = o.face;
    i = std::clamp(static_cast<int>(std::floor(o.s * n)), 0, n - 1);
    j = std::clamp(static_cast<int>(std::floor(o.t * n)), 0, n - 1);
  }
  return c.face(face).at(i, j);
}

// Bilinear lookup of a lat-long map at (u, v): texel centres at ((i + 0.5) / W,
// (j + 0.5) / H), u periodic, v clamped at the poles.
glm::vec3 sampleLatLongBilinear(const ImageRGB& map, const glm::dvec2& uv) {
  const int w = map.width, h = map.height;
  const double x = uv.x * w - 0.5, y = uv.y * h - 0.5;
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const float fx = static_cast<float>(x - fx0), fy = static_cast<float>(y - fy0);
  const int i0 = static_cast<int>(fx0), j0 = static_cast<int>(fy0);
  const int ia = ((i0 % w) + w) % w, ib = (ia + 1) % w;
  const int ja = std::clamp(j0, 0, h - 1), jb = std::clamp(j0 + 1, 0, h - 1);
  const glm::vec3 top = map.at(ia, ja) * (1.0f - fx) + map.at(ib, ja) * fx;
  const glm::vec3 bottom = map.at(ia, jb) * (1.0f - fx) + map.at(ib, jb) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

}  // namespace

glm::vec3 sampleCubemap(const Cubemap& c, const glm::dvec3& d) {
  const CubeCoord cc = cube::directionToFace(d);
  const double x = cc.s * c.size - 0.5, y = cc.t * c.size - 0.5;
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const float fx = static_cast<float>(x - fx0), fy = static_cast<float>(y - fy0);
  const int i0 = static_cast<int>(fx0), j0 = static_cast<int>(fy0);
  const CubeFace f = cc.face;
  const glm::vec3 top = fetch(c, f, i0, j0) * (1.0f - fx) + fetch(c, f, i0 + 1, j0) * fx;
  const glm::vec3 bottom = fetch(c, f, i0, j0 + 1) * (1.0f - fx) + fetch(c, f, i0 + 1, j0 + 1) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

Cubemap cubemapFromLatLong(const ImageRGB& latlong, int size) {
  if (size <= 0) {
    throwUsageError("size", "cube face size must be positive, got " + std::to_string(size));
  }
  if (latlong.empty()) throwInputError("", "cannot resample an empty lat-long map to a cube");
  Cubemap c(size);
  for (CubeFace f : kCubeFaces) {
    ImageRGB& img = c.face(f);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        const glm::dvec3 d = cube::texelCentreDirection(f, i, j, size);
        img.at(i, j) = sampleLatLongBilinear(latlong, latlong::directionToUv(d));
      }
    }
  }
  return c;
}

ImageRGB latLongFromCubemap(const Cubemap& c, int width, int height) {
  if (width <= 0 || height <= 0) {
    throwUsageError("size", "lat-long size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  requireValid(c, "cannot resample to lat-long");
  ImageRGB out(width, height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      out.at(i, j) = sampleCubemap(c, latlong::pixelCentreDirection(i, j, width, height));
    }
  }
  return out;
}

Cubemap cubemapFromFunction(const std::function<glm::dvec3(const glm::dvec3&)>& f, int size) {
  Cubemap cube(size);
  for (CubeFace face : kCubeFaces)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i)
        cube.face(face).at(i, j) = glm::vec3(f(cube::texelCentreDirection(face, i, j, size)));
  return cube;
}

}  // namespace envlight
