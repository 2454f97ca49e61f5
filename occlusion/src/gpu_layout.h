// The std430 layouts the occlusion shaders share (occlusion.comp.glsl's Node; disks as
// two vec4 arrays), and buffer helpers for the GPU passes. Private to the library.
#pragma once

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <epoxy/gl.h>

#include <glm/vec4.hpp>

#include "envlight/core/error.h"

#include "envlight/occlusion/directions.h"
#include "envlight/occlusion/disk_regions.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/frame_topology.h"
#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/occlusion/light_cone.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/occlusion/sub_cells.h"
#include "envlight/occlusion/sub_directions.h"
#include "envlight_occlusion_embedded.h"

namespace envlight::gpu {

// occlusion.comp.glsl's Node (48 bytes). Integers travel as integers: float bit patterns
// of small ints are denormals and -1 is a NaN, which a GPU may flush or canonicalise.
struct GpuNode {
  glm::vec4 positionArea;
  glm::vec4 normalCoherence;
  float radius;
  std::uint32_t skip;
  std::int32_t disk;
  std::uint32_t secondChild;  // inner nodes: what the refit pass needs besides node + 1
};
static_assert(sizeof(GpuNode) == 48);

inline std::vector<GpuNode> packNodes(const DiskTree& tree) {
  std::vector<GpuNode> nodes(tree.nodeCount());
  for (std::size_t i = 0; i < tree.nodeCount(); ++i) {
    nodes[i] = {glm::vec4(tree.position[i], tree.area[i]),
                glm::vec4(tree.normal[i], tree.coherence[i]),
                tree.radius[i],
                tree.skip[i],
                tree.disk[i],
                tree.secondChild[i]};
  }
  return nodes;
}

// sub_cells.h's tables as occlusion.comp.glsl reads them (bindings 3, 4, 5, 15).
struct CellTables {
  std::vector<glm::vec4> subCells;  // xyz: tangent-space direction, w: cap radius
  std::vector<float> subOmega;
  std::vector<glm::vec4> cellBound;  // xyz: tangent-space centre, w: bound
  std::vector<glm::vec4>
      cellCaps;  // x: cell cap radius, y: solid angle, z, w: cos, sin of the bound
};

inline CellTables packCells(const HemisphereDirections& dirs) {
  const SubCells cells = makeSubCells(dirs);
  CellTables t;
  for (std::size_t q = 0; q < cells.local.size(); ++q)
    t.subCells.push_back(glm::vec4(cells.local[q], cells.radius[q]));
  t.subOmega = cells.omega;
  for (std::size_t k = 0; k < std::size_t(dirs.count); ++k) {
    t.cellBound.push_back(glm::vec4(dirs.local[k], cells.cellBound[k]));
    t.cellCaps.push_back(
        glm::vec4(cells.cellRadius[k], cells.cellOmega[k], cells.cosBound[k], cells.sinBound[k]));
  }
  return t;
}

// The union kernel's tables in the same bindings (occlusion_union.comp.glsl): per
// sub-direction xyz and yb, its sb; per cell its centre and cos / sin of its bound.
inline CellTables packSubDirections(const HemisphereDirections& dirs) {
  const SubDirections s = makeSubDirections(dirs);
  CellTables t;
  for (std::size_t q = 0; q < s.x.size(); ++q)
    t.subCells.push_back(glm::vec4(s.x[q], s.y[q], s.z[q], s.yb[q]));
  t.subOmega = s.sb;
  for (std::size_t k = 0; k < std::size_t(dirs.count); ++k) {
    t.cellBound.push_back(glm::vec4(s.cellDir[k], 0.0f));
    t.cellCaps.push_back(glm::vec4(0.0f, 0.0f, s.cosBound[k], s.sinBound[k]));
  }
  return t;
}

// occlusion.comp.glsl's Cursor (32 bytes): where a receiver's traversal resumes, and
// inside an exact near-field piece its partial sums. Zero: not begun.
struct GpuCursor {
  std::uint32_t node, region;
  float omega, unused;
  glm::vec4 mean;
};
static_assert(sizeof(GpuCursor) == 32);

// disk_regions.h's DiskRegions as occlusion.comp.glsl's one Regions array: entries 0 ..
// size() are where each disk's pairs start in the same array (offset[d] shifted past
// the header, in uints), then the pairs (DiskRegions::others), two uints each. Empty
// regions give a valid header-only array.
inline std::vector<std::uint32_t> packRegions(const DiskRegions& regions) {
  const std::size_t header = regions.offset.size();
  std::vector<std::uint32_t> packed;
  packed.reserve(header + 2 * regions.others.size());
  for (std::uint32_t o : regions.offset)
    packed.push_back(std::uint32_t(header + 2 * std::size_t(o)));
  for (const glm::uvec2& pair : regions.others) packed.insert(packed.end(), {pair.x, pair.y});
  return packed;
}

// occlusion.cpp's checks of the near-field options, for the GPU passes: the regions of
// the same disks, a reach of at least one radius (Error(Usage, "--near-field")).
inline void checkNearField(const OcclusionOptions& options, const DiskRegions* regions,
                           std::size_t diskCount) {
  if (!options.exactNearField) return;
  if (!regions || regions->size() != diskCount) {
    throwUsageError(
        "--near-field",
        "the exact near field needs the disks' regions (buildDiskRegions) of the same disks");
  }
  if (!(options.nearFieldRadii >= 1.0f))
    throwUsageError("--near-field", "the near-field reach must be at least 1 disk radius");
}

// A program's uniform by name (glProgramUniform: no program binding needed).
inline void setUint(GLuint program, const char* name, std::size_t v) {
  glProgramUniform1ui(program, glGetUniformLocation(program, name), GLuint(v));
}
inline void setFloat(GLuint program, const char* name, float v) {
  glProgramUniform1f(program, glGetUniformLocation(program, name), v);
}
inline void setInt(GLuint program, const char* name, int v) {
  glProgramUniform1i(program, glGetUniformLocation(program, name), v);
}

// occlusion.comp.glsl's uniforms for the enums.
inline unsigned combineCode(CombineMode m) {
  // Bunnell runs as two sum passes, the second weighted (weightByAo).
  return m == CombineMode::Multiplicative ? 0u
         : m == CombineMode::Exponential  ? 2u
         : m == CombineMode::Sides        ? 3u
                                          : 1u;
}
// The sides combine keeps a second set of accumulators (the occluders facing away) in
// the second half of the visibility and light-visibility buffers.
inline std::size_t accumulatorSets(CombineMode m) {
  return m == CombineMode::Sides ? 2 : 1;
}
// The union kernel (occlusion_union.comp.glsl) keeps, after the results, one accumulator
// per sub-direction (a light: per cone sample) for each side.
inline constexpr std::size_t kConeSamples = 16;  // union_occlusion.h's, the shader's
// Floats per receiver in the visibility buffer (its cells) and per receiver and light in
// the light-visibility buffer.
inline std::size_t cellFloats(const OcclusionOptions& o, const HemisphereDirections& dirs) {
  if (o.kernel != CoverageKernel::Union)
    return std::size_t(dirs.count) * accumulatorSets(o.combine);
  const std::size_t q = std::size_t(subDirectionsPerSide(dirs.side));
  return std::size_t(dirs.count) * (1 + 2 * q * q);
}
inline std::size_t lightFloats(const OcclusionOptions& o) {
  return o.kernel == CoverageKernel::Union ? 1 + 2 * kConeSamples : accumulatorSets(o.combine);
}
inline unsigned kernelCode(CoverageKernel k) {
  if (k == CoverageKernel::Union) return 3u;  // its own program, occlusion_union.comp.glsl
  return k == CoverageKernel::SubCells ? 0u : k == CoverageKernel::Cap ? 1u : 2u;
}

// (Re)specifies a buffer with `data` (at least one element: GL wants a size > 0).
template <typename T>
void upload(GLuint buffer, const std::vector<T>& data, GLenum usage = GL_DYNAMIC_DRAW) {
  glNamedBufferData(buffer, GLsizeiptr(std::max<std::size_t>(data.size(), 1) * sizeof(T)),
                    data.empty() ? nullptr : data.data(), usage);
}

// Allocates `count` elements of T, contents undefined.
template <typename T>
void allocate(GLuint buffer, std::size_t count, GLenum usage = GL_DYNAMIC_DRAW) {
  glNamedBufferData(buffer, GLsizeiptr(std::max<std::size_t>(count, 1) * sizeof(T)), nullptr,
                    usage);
}

// GLSL has no #include: a shader names a shared file (light_cap.glsl, kernel.glsl) on a
// line of its own, replaced here by the file's text; each included text counts its lines
// as source string 1, 2, ... and the file's own lines go on as source 0, so the driver's
// messages name the right line. `extra`: further files a caller can include (a test's).
inline std::string withIncludes(
    std::string_view code,
    std::initializer_list<std::pair<std::string_view, std::string_view>> extra = {}) {
  std::vector<std::pair<std::string_view, std::string_view>> files = {
      {"light_cap.glsl", shaders::light_cap},
      {"kernel.glsl", shaders::kernel},
      {"union_coverage.glsl", shaders::union_coverage}};
  files.insert(files.end(), extra.begin(), extra.end());
  std::string out;
  std::size_t line = 1;
  for (std::size_t begin = 0; begin < code.size(); ++line) {
    const std::size_t end = std::min(code.find('\n', begin), code.size());
    const std::string_view text = code.substr(begin, end - begin);
    begin = end + 1;
    const auto file = std::find_if(files.begin(), files.end(), [&](const auto& f) {
      return text == "#include \"" + std::string(f.first) + "\"";
    });
    if (file == files.end()) {
      out.append(text).append("\n");
      continue;
    }
    out += "#line 1 " + std::to_string(file - files.begin() + 1) + "\n";
    out.append(file->second).append("\n#line " + std::to_string(line + 1) + " 0\n");
  }
  return out;
}

// The std430 layout of light_cap.glsl's Light (208 bytes): a polygon's corners last.
struct GpuLight {
  glm::vec4 power, direction, position, spot;
  std::uint32_t kind[4];
  glm::vec4 corners[kGpuPolygonCorners];
};
static_assert(sizeof(GpuLight) == 80 + 16 * kGpuPolygonCorners);

}  // namespace envlight::gpu
