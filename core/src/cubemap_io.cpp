#include "envlight/core/cubemap_io.h"

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>

#include "envlight/core/atomic_file.h"
#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "image_file.h"

namespace envlight {

namespace {

namespace fs = std::filesystem;

std::string dims(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// How a face sits in its cell of a single-image layout. Every transform is an involution,
// so the same index map takes image pixels to face texels and back.
enum class CellTransform { Identity, MirrorX, FlipY, Rotate180 };

struct Cell {
  int column;  // in face sizes
  int row;
  CellTransform transform;
};

// Cells per face, in face order +X, -X, +Y, -Y, +Z, -Z.
std::array<Cell, kCubeFaceCount> cellsOf(CubeLayout layout) {
  using T = CellTransform;
  switch (layout) {
    case CubeLayout::Stacked:
      // ImfEnvmap.cpp, CubeMap::pixelPosition: the side faces run against OpenGL's s
      // (mirrored left-right), +Y and -Y against OpenGL's t (flipped top-bottom).
      return {{{0, 0, T::MirrorX},
               {0, 1, T::MirrorX},
               {0, 2, T::FlipY},
               {0, 3, T::FlipY},
               {0, 4, T::MirrorX},
               {0, 5, T::MirrorX}}};
    case CubeLayout::HorizontalCross:
      return {{{2, 1, T::Identity},
               {0, 1, T::Identity},
               {1, 0, T::Identity},
               {1, 2, T::Identity},
               {1, 1, T::Identity},
               {3, 1, T::Identity}}};
    case CubeLayout::VerticalCross:
      // -Z hangs below -Y, so it is turned 180 degrees to put its y = -1 edge on top.
      return {{{2, 1, T::Identity},
               {0, 1, T::Identity},
               {1, 0, T::Identity},
               {1, 2, T::Identity},
               {1, 1, T::Identity},
               {1, 3, T::Rotate180}}};
    case CubeLayout::FaceFiles:
      break;
  }
  throwUsageError("layout", "the face-files layout has no single image");
}

// Image width and height of a single-image layout, in face sizes.
std::pair<int, int> gridOf(CubeLayout layout) {
  switch (layout) {
    case CubeLayout::Stacked:
      return {1, 6};
    case CubeLayout::HorizontalCross:
      return {4, 3};
    case CubeLayout::VerticalCross:
      return {3, 4};
    case CubeLayout::FaceFiles:
      break;
  }
  throwUsageError("layout", "the face-files layout has no single image");
}

std::pair<int, int> texelOf(CellTransform t, int x, int y, int n) {
  switch (t) {
    case CellTransform::Identity:
      return {x, y};
    case CellTransform::MirrorX:
      return {n - 1 - x, y};
    case CellTransform::FlipY:
      return {x, n - 1 - y};
    case CellTransform::Rotate180:
      return {n - 1 - x, n - 1 - y};
  }
  return {x, y};
}

void requireFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throwInputError(path, "no such file");
  if (fs::is_directory(path, ec)) throwInputError(path, "is a folder, not an image");
}

struct Header {
  int width = 0;
  int height = 0;
  EnvmapAttribute envmap = EnvmapAttribute::None;
};

Header readHeader(const std::string& path) {
  requireFile(path);
  const detail::ImageHeader spec = detail::openImage(path)->header();
  Header h;
  h.width = spec.width;
  h.height = spec.height;
  h.envmap = spec.envmap;
  return h;
}

std::string describeDefect(const Cubemap& cube) {
  if (cube.size <= 0) return "face size is " + std::to_string(cube.size) + ", must be positive";
  for (CubeFace f : kCubeFaces) {
    const ImageRGB& img = cube.face(f);
    if (img.width != cube.size || img.height != cube.size ||
        img.pixels.size() != std::size_t(img.width) * std::size_t(img.height)) {
      return std::string("face ") + cubeFaceName(f) + " is " + dims(img.width, img.height) +
             " but the cube's size is " + std::to_string(cube.size) +
             "; all six faces must be size x size";
    }
  }
  return {};
}

// Writes half RGB to the temporary of `file`; marks OpenEXR output as a cube envmap.
void writeHalf(const AtomicFile& file, const ImageRGB& image, bool cubeEnvmap) {
  const std::string& target = file.target();
  detail::writeImage(file.tempPath(), target, image.width, image.height, detail::SampleType::Half,
                     &image.pixels[0].x, cubeEnvmap);
  std::error_code ec;
  if (fs::file_size(file.tempPath(), ec) == 0 || ec) {
    throwRuntimeError(target, "the image writer produced an empty file");
  }
}

LoadedCubemap readFaceFiles(const std::string& pattern) {
  std::array<std::string, kCubeFaceCount> paths;
  std::string missing;
  std::optional<std::string> firstMissing;
  for (CubeFace f : kCubeFaces) {
    paths[faceIndex(f)] = cubeFacePath(pattern, f);
    std::error_code ec;
    if (!fs::is_regular_file(paths[faceIndex(f)], ec)) {
      if (!firstMissing) firstMissing = paths[faceIndex(f)];
      missing += (missing.empty() ? "" : ", ") + paths[faceIndex(f)];
    }
  }
  if (firstMissing) {
    throwInputError(*firstMissing,
                    "missing cube face file(s) of pattern '" + pattern + "': " + missing);
  }

  LoadedCubemap result;
  result.layout = CubeLayout::FaceFiles;
  for (CubeFace f : kCubeFaces) {
    const std::string& path = paths[faceIndex(f)];
    LoadedImage face = loadImage(path);
    const ImageRGB& img = face.image;
    if (img.width != img.height) {
      throwInputError(path, std::string("cube face ") + cubeFaceName(f) + " is " +
                                dims(img.width, img.height) + "; faces must be square");
    }
    if (f == CubeFace::PosX) {
      result.cube.size = img.width;
    } else if (img.width != result.cube.size) {
      throwInputError(path, std::string("cube face ") + cubeFaceName(f) + " is " +
                                dims(img.width, img.height) + " but face +X (" + paths[0] +
                                ") is " + dims(result.cube.size, result.cube.size) +
                                "; all six faces must be the same size");
    }
    for (std::string& w : face.warnings) result.warnings.push_back(std::move(w));
    result.cube.face(f) = std::move(face.image);
  }
  return result;
}

}  // namespace

const char* cubeLayoutName(CubeLayout layout) {
  switch (layout) {
    case CubeLayout::Stacked:
      return "stacked";
    case CubeLayout::FaceFiles:
      return "faces";
    case CubeLayout::HorizontalCross:
      return "hcross";
    case CubeLayout::VerticalCross:
      return "vcross";
  }
  return "?";
}

EnvmapAttribute readEnvmapAttribute(const std::string& path) {
  return readHeader(path).envmap;
}

DetectedLayout detectCubemapLayout(const std::string& path) {
  const Header h = readHeader(path);
  DetectedLayout d;
  d.width = h.width;
  d.height = h.height;
  d.envmap = h.envmap;
  const long long w = h.width, ht = h.height;
  if (h.envmap == EnvmapAttribute::Cube) {
    if (w <= 0 || ht != 6 * w) {
      throwInputError(path, "has the OpenEXR cube envmap attribute but is " +
                                dims(h.width, h.height) +
                                "; a cube envmap must be N x 6N (six faces stacked)");
    }
    d.layout = CubeLayout::Stacked;
  } else if (h.envmap == EnvmapAttribute::LatLong) {
    d.latLong = true;
  } else if (w > 0 && ht == 6 * w) {
    d.layout = CubeLayout::Stacked;
  } else if (w > 0 && 3 * w == 4 * ht) {
    d.layout = CubeLayout::HorizontalCross;
  } else if (w > 0 && 4 * w == 3 * ht) {
    d.layout = CubeLayout::VerticalCross;
  } else if (w > 0 && w == 2 * ht) {
    d.latLong = true;
  } else {
    throwInputError(path, "is " + dims(h.width, h.height) +
                              ", which is no environment layout: expected 1:6 (N x 6N stacked "
                              "cube), 4:3 (horizontal cross), 3:4 (vertical cross) or 2:1 "
                              "(lat-long)");
  }
  return d;
}

bool isCubeFacePattern(const std::string& path) {
  return path.find("%s") != std::string::npos;
}

std::string cubeFacePath(const std::string& pattern, CubeFace face) {
  const std::size_t pos = pattern.find('%');
  if (pos == std::string::npos || pattern.compare(pos, 2, "%s") != 0 ||
      pattern.find('%', pos + 1) != std::string::npos) {
    throwUsageError(pattern,
                    "a cube face-file pattern needs exactly one '%s' (replaced by "
                    "px, nx, py, ny, pz, nz) and no other '%', e.g. sky_%s.exr");
  }
  return pattern.substr(0, pos) + cubeFaceSuffix(face) + pattern.substr(pos + 2);
}

ImageRGB assembleCubemapImage(const Cubemap& cube, CubeLayout layout) {
  const std::string defect = describeDefect(cube);
  if (!defect.empty()) throwInputError("", "cannot lay out the cubemap: " + defect);
  const auto [gw, gh] = gridOf(layout);
  const auto cells = cellsOf(layout);
  const int n = cube.size;
  ImageRGB image(gw * n, gh * n);
  for (CubeFace f : kCubeFaces) {
    const Cell& cell = cells[faceIndex(f)];
    const ImageRGB& face = cube.face(f);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const auto [i, j] = texelOf(cell.transform, x, y, n);
        image.at(cell.column * n + x, cell.row * n + y) = face.at(i, j);
      }
    }
  }
  return image;
}

Cubemap splitCubemapImage(const ImageRGB& image, CubeLayout layout, const std::string& subject) {
  const auto [gw, gh] = gridOf(layout);
  const int n = image.width / gw;
  if (image.width <= 0 || image.width % gw != 0 || image.height != gh * n) {
    throwInputError(subject, "is " + dims(image.width, image.height) + "; a " +
                                 cubeLayoutName(layout) + " cubemap must be " + std::to_string(gw) +
                                 "N x " + std::to_string(gh) + "N");
  }
  const auto cells = cellsOf(layout);
  Cubemap cube(n);
  for (CubeFace f : kCubeFaces) {
    const Cell& cell = cells[faceIndex(f)];
    ImageRGB& face = cube.face(f);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const auto [i, j] = texelOf(cell.transform, x, y, n);
        face.at(i, j) = image.at(cell.column * n + x, cell.row * n + y);
      }
    }
  }
  return cube;
}

LoadedCubemap readCubemap(const std::string& pathOrPattern) {
  if (isCubeFacePattern(pathOrPattern)) return readFaceFiles(pathOrPattern);
  const DetectedLayout d = detectCubemapLayout(pathOrPattern);
  if (d.latLong) {
    throwInputError(pathOrPattern, "is a lat-long map (" + dims(d.width, d.height) +
                                       "), not a cube map; load it as a lat-long image");
  }
  return readCubemap(pathOrPattern, d.layout);
}

LoadedCubemap readCubemap(const std::string& pathOrPattern, CubeLayout layout) {
  if (layout == CubeLayout::FaceFiles) return readFaceFiles(pathOrPattern);
  LoadedImage loaded = loadImage(pathOrPattern);
  LoadedCubemap result;
  result.cube = splitCubemapImage(loaded.image, layout, pathOrPattern);
  result.layout = layout;
  result.warnings = std::move(loaded.warnings);
  return result;
}

void writeCubemap(const std::string& pathOrPattern, const Cubemap& cube, CubeLayout layout) {
  const std::string defect = describeDefect(cube);
  if (!defect.empty()) throwInputError(pathOrPattern, "cannot write the cubemap: " + defect);

  if (layout == CubeLayout::FaceFiles) {
    // All six temporaries are written before the first rename, so a failure part-way
    // leaves none of the targets touched.
    std::array<std::unique_ptr<AtomicFile>, kCubeFaceCount> files;
    for (CubeFace f : kCubeFaces) {
      files[faceIndex(f)] = std::make_unique<AtomicFile>(cubeFacePath(pathOrPattern, f));
    }
    for (CubeFace f : kCubeFaces) writeHalf(*files[faceIndex(f)], cube.face(f), false);
    for (auto& file : files) file->commit();
    return;
  }

  const ImageRGB image = assembleCubemapImage(cube, layout);
  AtomicFile file(pathOrPattern);
  writeHalf(file, image, layout == CubeLayout::Stacked);
  file.commit();
}

}  // namespace envlight
