#include "envlight/occlusion/gpu_frame_pipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <numbers>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/gl/program.h"
#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/disks.h"
#include "envlight/occlusion/frame_topology.h"
#include "envlight/occlusion/skin.h"
#include "envlight/occlusion/sub_cells.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/coefficients.h"
#include "envlight/sh/lights.h"
#include "envlight/sh/polygon_light.h"
#include "envlight_occlusion_embedded.h"
#include "gpu_layout.h"
#include "gpu_occlusion_pass.h"

namespace envlight {

namespace {

enum Pass { Deform, Disks, Refit, Cull, Occlude, Shade, PassCount };

constexpr GLuint kGroup = 64;  // local_size_x of every compute pass
GLuint groups(std::size_t n) {
  return GLuint((n + kGroup - 1) / kGroup);
}

// The receiver list's header: the indirect dispatch's group counts, then the count.
constexpr std::array<std::uint32_t, 4> kEmptyList{0u, 1u, 1u, 0u};

gl::Program compute(std::string_view code, const char* name) {
  const std::string full = gpu::withIncludes(code);
  return gl::linkProgram({{GL_COMPUTE_SHADER, full, name}});
}

// A polygon light packs its corners (world positions, or directions when distant) and, in
// `spot`, the Newell normal of a positioned one's corners, the side it lights
// (sh::polygonAsSeenFrom); more than kGpuPolygonCorners corners are refused by packLights.
gpu::GpuLight packLight(const sh::Light& l) {
  gpu::GpuLight g{};
  if (l.type == sh::LightType::Polygon) {
    g.power = glm::vec4(glm::vec3(l.color * l.intensity), 0.0f);
    for (std::size_t i = 0; i < l.vertices.size(); ++i)
      g.corners[i] = glm::vec4(glm::vec3(l.vertices[i]), 0.0f);
    g.spot = glm::vec4(glm::vec3(sh::newellNormal(l.vertices)), 0.0f);
    g.kind[0] = 4u;
    g.kind[1] = l.positioned ? 1u : 0u;
    g.kind[2] = std::uint32_t(l.vertices.size());
    return g;
  }
  g.power = glm::vec4(glm::vec3(l.color * l.intensity), float(std::sin(l.angularRadius)));
  g.direction = glm::vec4(glm::vec3(glm::normalize(l.direction)), float(l.angularRadius));
  g.position = glm::vec4(glm::vec3(l.position), float(l.radius));
  g.spot = glm::vec4(glm::vec3(glm::normalize(l.spotAxis)), float(std::cos(l.coneAngle)));
  g.kind[0] = l.type == sh::LightType::Directional ? 0u
              : l.type == sh::LightType::Sphere    ? 1u
              : l.type == sh::LightType::Point     ? 2u
                                                   : 3u;
  g.kind[1] = l.positioned ? 1u : 0u;
  return g;
}

// The lights as light_cap.glsl reads them (none without a model); hemisphere lights are
// Error(Usage), as in shadeMesh, and so are polygons of more than kGpuPolygonCorners.
std::vector<gpu::GpuLight> packLights(const sh::LightingModel* lighting) {
  std::vector<gpu::GpuLight> lights;
  if (!lighting) return lights;
  for (std::size_t i = 0; i < lighting->lights.size(); ++i) {
    const sh::Light& l = lighting->lights[i];
    if (l.type == sh::LightType::Hemisphere)
      throwUsageError("--lights", "hemisphere lights are not supported by occlusion yet");
    // The lighting's own index: this library does not know which file a light came from
    // (the CLI refuses a lights.json's first, naming it: cli/lighting_input.h).
    if (const std::string limit = gpuLightLimit(l); !limit.empty())
      throwUsageError("", "light " + std::to_string(i) + " of the lighting: " + limit);
    lights.push_back(packLight(l));
  }
  return lights;
}

// Whether two lights have the same cone as every receiver sees it, so one's cone query is
// the other's: every field but the power's colour (bit for bit; a positioned light's
// unused direction may be a NaN).
bool sameCone(gpu::GpuLight a, gpu::GpuLight b) {
  a.power = glm::vec4(0.0f, 0.0f, 0.0f, a.power.w);
  b.power = glm::vec4(0.0f, 0.0f, 0.0f, b.power.w);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

unsigned modeCode(ShadingMode m) {
  return m == ShadingMode::None ? 0u : m == ShadingMode::Ao ? 1u : 2u;
}

using gpu::setFloat;
using gpu::setInt;
using gpu::setUint;

std::vector<glm::vec4> toVec4(const std::vector<glm::vec3>& v, float w) {
  std::vector<glm::vec4> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = glm::vec4(v[i], w);
  return out;
}

std::vector<glm::vec4> coefficientsOf(const sh::ShRgb& c) {
  std::vector<glm::vec4> out(c.coeffs.size());
  for (std::size_t i = 0; i < c.coeffs.size(); ++i)
    out[i] = glm::vec4(glm::vec3(c.coeffs[i]), 0.0f);
  return out;
}

}  // namespace

struct GpuFramePipeline::State {
  GpuFrameOptions options;
  std::size_t vertices = 0, disks = 0, keyframes = 0, triangleCount = 0;
  double framesPerSecond = 0.0;
  std::vector<std::uint32_t> weld;
  std::vector<gpu::GpuLight> lights;
  DiskTree tree;  // topology (and rest-pose fields) from the CPU
  TreeLevels levels;
  HemisphereDirections dirs;
  float worldBias = 0.0f;
  int shOrder = 0;
  bool shading = false, posed = false, culled = false;
  std::shared_ptr<const Skin> skin;  // skinned meshes: the joints posed each frame

  gl::Program deform, skinPass, diskPass, refit, cull, depth, shade, scatter;
  std::unique_ptr<gpu::OcclusionPass> occlusion;  // occlusion.comp.glsl, as GpuOcclusion runs it
  gl::Buffer bindPositions, skinJoints, skinWeights, jointMatrices;
  gl::Buffer keyframeData, positions, triangles, adjOffset, adjTriangle, representative,
      diskOfVertex;
  gl::Buffer diskPosition, diskNormal, nodes, levelNodes, receiverList;
  gl::Buffer coefficients, localDirections, diskRadiance, vertexRadiance, lightBuffer,
      lightVisibility;
  gl::VertexArray vao;
  gl::Framebuffer fbo;
  gl::Texture depthTexture{GL_TEXTURE_2D};
  gl::Texture radianceCube{GL_TEXTURE_CUBE_MAP};
  bool useCube = false;
  int depthWidth = 0, depthHeight = 0;
  std::array<gl::Query, PassCount> queries{gl::Query(GL_TIME_ELAPSED), gl::Query(GL_TIME_ELAPSED),
                                           gl::Query(GL_TIME_ELAPSED), gl::Query(GL_TIME_ELAPSED),
                                           gl::Query(GL_TIME_ELAPSED), gl::Query(GL_TIME_ELAPSED)};
  std::array<bool, PassCount> ran{};
  // Lights whose cone queries setLighting left to run (bit l: light l), or all of the
  // occlusion pass (more than 64 lights, one of which moved); cleared by each frame.
  glm::uvec2 pendingLights{0u};
  bool pendingOcclusion = false;
  bool lightsAllocated = false;

  gpu::OcclusionInputs occlusionInputs() const {
    return {.nodes = nodes,
            .positions = diskPosition,  // also the near field's corners: the disks of this pose
            .normals = diskNormal,
            .receiverList = receiverList,
            .lights = lightBuffer,
            .lightVisibility = lightVisibility};
  }
  // Runs `body` as pass `p` inside its timer query; with profile, to a glFinish, timed.
  template <typename Body>
  void timed(Pass p, GpuFrameTimings& t, Body&& body);
  void shadePasses(GpuFrameTimings& t);
  void readTimers(GpuFrameTimings& t);
  void uploadLighting(const sh::LightingModel* lighting, const Cubemap* cube,
                      std::vector<gpu::GpuLight> packed);
};

template <typename Body>
void GpuFramePipeline::State::timed(Pass p, GpuFrameTimings& t, Body&& body) {
  double* wall[PassCount] = {&t.wall.deform, &t.wall.disks,     &t.wall.refit,
                             &t.wall.cull,   &t.wall.occlusion, &t.wall.shade};
  const Stopwatch time;
  glBeginQuery(GL_TIME_ELAPSED, queries[p]);
  body();
  glEndQuery(GL_TIME_ELAPSED);
  ran[p] = true;
  if (options.profile) {
    glFinish();
    *wall[p] = time.milliseconds();
  }
}

void GpuFramePipeline::State::readTimers(GpuFrameTimings& t) {
  double* gpu[PassCount] = {&t.gpu.deform, &t.gpu.disks,     &t.gpu.refit,
                            &t.gpu.cull,   &t.gpu.occlusion, &t.gpu.shade};
  for (int p = 0; p < PassCount; ++p) {
    if (!ran[std::size_t(p)]) continue;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(queries[std::size_t(p)], GL_QUERY_RESULT, &ns);  // waits for the pass
    *gpu[p] = double(ns) * 1e-6;
  }
}

// The shade pass on the last frame's receivers (all disks, or the culled list), then the
// scatter of disk radiance to the mesh's vertices.
void GpuFramePipeline::State::shadePasses(GpuFrameTimings& t) {
  timed(Shade, t, [&] {
    auto bind = [](GLuint index, GLuint buffer) {
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, buffer);
    };
    bind(1, diskPosition);
    bind(2, diskNormal);
    bind(6, occlusion->visibility());
    bind(7, receiverList);
    bind(8, occlusion->ao());
    bind(10, coefficients);
    bind(11, localDirections);
    bind(12, diskRadiance);
    bind(13, lightBuffer);
    bind(14, lightVisibility);
    // Seamless filtering across faces, as sampleCubemap does; the caller's setting is kept.
    const GLboolean seamless = glIsEnabled(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    if (useCube) {
      glBindTextureUnit(1, radianceCube);
      glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    }
    setInt(shade, "useReceiverList", culled ? 1 : 0);
    glUseProgram(shade);
    if (culled) {
      glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, receiverList);
      glDispatchComputeIndirect(0);
      glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
    } else {
      glDispatchCompute(groups(disks), 1, 1);
    }
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    if (useCube && !seamless) glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glUseProgram(scatter);
    bind(0, diskOfVertex);
    bind(1, diskRadiance);
    bind(2, vertexRadiance);
    glDispatchCompute(groups(vertices), 1, 1);
    // The renderer reads the radiance as vertex attributes.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT);
  });
}

// The lights (`packed`: packLights(lighting)), the SH coefficients and the radiance cube.
// A change of the number of lights re-sizes their visibility (to 1: open).
void GpuFramePipeline::State::uploadLighting(const sh::LightingModel* lighting, const Cubemap* cube,
                                             std::vector<gpu::GpuLight> packed) {
  using gpu::upload;
  if (cube && lighting && !cube->valid())
    throwUsageError("--lighting", "the radiance cube has faces of different sizes");
  const bool resized = !lightsAllocated || packed.size() != lights.size();
  lights = std::move(packed);
  shading = lighting != nullptr;
  upload(lightBuffer, lights.empty() ? std::vector<gpu::GpuLight>(1) : lights, GL_STATIC_DRAW);
  if (resized) {
    const float one = 1.0f;
    gpu::allocate<float>(lightVisibility,
                         disks * lights.size() * gpu::lightFloats(options.occlusion));
    glClearNamedBufferData(lightVisibility, GL_R32F, GL_RED, GL_FLOAT, &one);
    occlusion->setLightCount(lights.size());
    setUint(shade, "lightCount", lights.size());
    lightsAllocated = true;
  }
  shOrder = 0;
  if (shading) {
    // shading.cpp: exact SH irradiance, and the radiance pre-filtered for the cells.
    const sh::ShRgb radiance = lighting->windowedResidual();
    shOrder = radiance.order;
    std::vector<glm::vec4> c = coefficientsOf(sh::irradianceFromRadiance(radiance));
    const std::vector<glm::vec4> f = coefficientsOf(prefilterForCells(radiance, dirs.count));
    c.insert(c.end(), f.begin(), f.end());
    upload(coefficients, c, GL_STATIC_DRAW);
  } else {
    upload(coefficients, std::vector<glm::vec4>{glm::vec4(0.0f)});
  }
  setInt(shade, "order", shOrder);
  useCube = false;
  if (cube && shading) {
    radianceCube = gl::Texture(GL_TEXTURE_CUBE_MAP);  // immutable storage: a new one per cube
    glTextureStorage2D(radianceCube, 1, GL_RGB32F, cube->size, cube->size);
    for (int f = 0; f < kCubeFaceCount; ++f) {
      // Row 0 first: core/cubemap.h's layout is OpenGL's, no flip.
      glTextureSubImage3D(radianceCube, 0, 0, 0, f, cube->size, cube->size, 1, GL_RGB, GL_FLOAT,
                          cube->faces[std::size_t(f)].pixels.data());
    }
    glTextureParameteri(radianceCube, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(radianceCube, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(radianceCube, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(radianceCube, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    useCube = true;
  }
  setInt(shade, "useCube", useCube ? 1 : 0);
}

GpuFrameOptions frameOptionsFor(const MeshShadingOptions& shading,
                                const sh::LightingModel* lighting) {
  GpuFrameOptions g;
  g.directions = shading.directions;
  g.occlusion = shading.occlusion;
  g.tree = shading.tree;
  g.mode = shading.mode;
  g.albedo = shading.albedo;
  g.lighting = lighting;
  g.radianceCube = shading.radianceCube;
  return g;
}

GpuFramePipeline::GpuFramePipeline(const Mesh& mesh, const GpuFrameOptions& options)
    : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.options = options;
  s.dirs = makeHemisphereDirections(options.directions);
  if (s.dirs.count > 64) throwUsageError("--dirs", "the GPU pass supports at most 64 directions");
  std::vector<gpu::GpuLight> lights = packLights(options.lighting);  // validated before any GL work
  if (options.radianceCube && options.lighting && !options.radianceCube->valid()) {
    throwUsageError("--lighting", "the radiance cube has faces of different sizes");
  }
  const std::vector<glm::vec3>& rest = mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0];
  s.vertices = rest.size();
  s.triangleCount = mesh.triangles.size();
  s.keyframes = mesh.keyframes.size();
  s.skin = mesh.skin;
  s.framesPerSecond = mesh.framesPerSecond;
  s.weld = weldByPosition(rest, &s.disks);
  const DiskSet restDisks = buildDisks(rest, mesh.triangles, s.weld, s.disks);
  const std::vector<glm::vec2> uvs = diskUvs(restDisks, mesh.uvs);
  s.tree = buildNamedDiskTree(options.tree, restDisks, uvs);
  s.levels = treeLevels(s.tree);
  // The exact near field's pieces: topology only, their corners are each pose's disks.
  DiskRegions regions;
  if (options.occlusion.exactNearField) regions = buildDiskRegions(mesh.triangles, s.weld, s.disks);
  s.worldBias = options.depthBias * computeBounds(rest).radius();

  s.deform = compute(shaders::deform_comp, "deform.comp.glsl");
  s.skinPass = compute(shaders::skin_comp, "skin.comp.glsl");
  s.diskPass = compute(shaders::disks_comp, "disks.comp.glsl");
  s.refit = compute(shaders::refit_comp, "refit.comp.glsl");
  s.cull = compute(shaders::cull_comp, "cull.comp.glsl");
  s.occlusion = std::make_unique<gpu::OcclusionPass>();
  s.shade = compute(shaders::shade_comp, "shade.comp.glsl");
  s.scatter = compute(shaders::scatter_comp, "scatter.comp.glsl");
  s.depth = gl::linkProgram({{GL_VERTEX_SHADER, shaders::depth_vert, "depth.vert.glsl"},
                             {GL_FRAGMENT_SHADER, shaders::depth_frag, "depth.frag.glsl"}});

  using gpu::upload;
  if (s.skin) {
    if (s.skin->bindPositions.size() != s.vertices)
      throwInputError(mesh.name, "skin and mesh differ in vertex count");
    upload(s.bindPositions, toVec4(s.skin->bindPositions, 1.0f), GL_STATIC_DRAW);
    upload(s.skinJoints, s.skin->joints, GL_STATIC_DRAW);
    upload(s.skinWeights, s.skin->weights, GL_STATIC_DRAW);
    gpu::allocate<glm::mat4>(s.jointMatrices, s.skin->jointNode.size());
  } else if (mesh.animated()) {
    std::vector<float> packed;
    packed.reserve(s.keyframes * s.vertices * 3);
    for (const auto& frame : mesh.keyframes) {
      if (frame.size() != s.vertices)
        throwInputError(mesh.name, "keyframes differ in vertex count");
      for (const glm::vec3& p : frame) packed.insert(packed.end(), {p.x, p.y, p.z});
    }
    upload(s.keyframeData, packed, GL_STATIC_DRAW);
  }
  upload(s.positions, toVec4(rest, 1.0f));
  std::vector<std::uint32_t> corners;
  corners.reserve(mesh.triangles.size() * 3);
  for (const glm::uvec3& t : mesh.triangles) corners.insert(corners.end(), {t.x, t.y, t.z});
  upload(s.triangles, corners, GL_STATIC_DRAW);
  const DiskAdjacency adj = buildDiskAdjacency(mesh.triangles, s.weld, s.disks);
  upload(s.adjOffset, adj.offset, GL_STATIC_DRAW);
  upload(s.adjTriangle, adj.triangle, GL_STATIC_DRAW);
  upload(s.representative, adj.representative, GL_STATIC_DRAW);
  upload(s.diskOfVertex, s.weld, GL_STATIC_DRAW);
  gpu::allocate<glm::vec4>(s.diskPosition, s.disks);
  gpu::allocate<glm::vec4>(s.diskNormal, s.disks);
  upload(s.nodes, gpu::packNodes(s.tree));
  upload(s.levelNodes, s.levels.node, GL_STATIC_DRAW);

  std::vector<glm::vec4> local(std::size_t(s.dirs.count));
  for (std::size_t k = 0; k < local.size(); ++k) local[k] = glm::vec4(s.dirs.local[k], 0.0f);
  upload(s.localDirections, local, GL_STATIC_DRAW);
  // Culled receivers keep the pass's initial visibility and AO (1) and this: open, unoccluded,
  // black.
  s.occlusion->configure(s.dirs, options.occlusion, s.tree, s.disks, &regions, lights.size(),
                         options.occlusionWorkBudget);
  std::vector<std::uint32_t> list(4 + s.disks, 0u);
  std::copy(kEmptyList.begin(), kEmptyList.end(), list.begin());
  upload(s.receiverList, list);
  upload(s.diskRadiance, std::vector<glm::vec4>(s.disks, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  upload(s.vertexRadiance, std::vector<glm::vec4>(s.vertices, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  s.uploadLighting(options.lighting, options.radianceCube, std::move(lights));

  // The depth pre-pass draws the position buffer with the mesh's indices.
  glVertexArrayVertexBuffer(s.vao, 0, s.positions, 0, sizeof(glm::vec4));
  glEnableVertexArrayAttrib(s.vao, 0);
  glVertexArrayAttribFormat(s.vao, 0, 4, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(s.vao, 0, 0);
  glVertexArrayElementBuffer(s.vao, s.triangles);

  // Uniforms that never change.
  setUint(s.deform, "vertexCount", s.vertices);
  setUint(s.skinPass, "vertexCount", s.vertices);
  setUint(s.diskPass, "diskCount", s.disks);
  setUint(s.cull, "diskCount", s.disks);
  setFloat(s.cull, "worldBias", s.worldBias);
  setInt(s.cull, "depthMap", 0);
  setUint(s.shade, "receiverCount", s.disks);
  setUint(s.shade, "cellCount", std::size_t(s.dirs.count));
  setFloat(s.shade, "cellWeight", s.dirs.weight);
  setShading(options.mode, options.albedo);
  setUint(s.scatter, "vertexCount", s.vertices);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throwRuntimeError("OpenGL", "setting up the frame pipeline failed with GL error " +
                                    std::to_string(e) +
                                    (e == GL_OUT_OF_MEMORY ? " (out of memory)" : ""));
  }
}

GpuFramePipeline::~GpuFramePipeline() = default;

void GpuFramePipeline::runFrame(double timeSeconds, const glm::mat4& viewProjection, int width,
                                int height, bool cull) {
  State& s = *s_;
  if (cull && (width <= 0 || height <= 0))
    throwUsageError("viewport", "culling needs a viewport of at least 1 x 1");
  const Stopwatch frameTime;
  timings_ = {};
  s.ran.fill(false);
  auto pass = [&](Pass p, auto&& body) { s.timed(p, timings_, body); };
  auto bind = [](GLuint index, GLuint buffer) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, buffer);
  };
  // One compute dispatch over `invocations` with `buffers` bound to bindings 0, 1, ...
  auto dispatchWith = [&](GLuint program, std::initializer_list<GLuint> buffers,
                          std::size_t invocations, GLbitfield barrier) {
    glUseProgram(program);
    GLuint index = 0;
    for (GLuint b : buffers) bind(index++, b);
    glDispatchCompute(groups(invocations), 1, 1);
    glMemoryBarrier(barrier);
  };
  // Buffers later passes read as storage and the renderer as vertex attributes.
  constexpr GLbitfield kVertexDataBarrier =
      GL_SHADER_STORAGE_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT;

  // (a)-(c): the pose, its disks and the tree; once for a static mesh.
  const bool animated = s.keyframes > 0 || s.skin;
  if (animated || !s.posed) {
    if (s.skin) {
      pass(Deform, [&] {
        // The skeleton on the CPU (a few matrices), the vertices here.
        const std::vector<glm::mat4> joints = jointMatrices(*s.skin, timeSeconds);
        glNamedBufferSubData(s.jointMatrices, 0, GLsizeiptr(joints.size() * sizeof(glm::mat4)),
                             joints.data());
        dispatchWith(s.skinPass,
                     {s.bindPositions, s.skinJoints, s.skinWeights, s.jointMatrices, s.positions},
                     s.vertices, kVertexDataBarrier);
      });
    } else if (animated) {
      pass(Deform, [&] {
        const PosePhase phase = posePhase(s.keyframes, s.framesPerSecond, timeSeconds);
        setUint(s.deform, "firstFrame", phase.first);
        setUint(s.deform, "secondFrame", phase.second);
        setFloat(s.deform, "weight", phase.t);
        dispatchWith(s.deform, {s.keyframeData, s.positions}, s.vertices, kVertexDataBarrier);
      });
    }
    pass(Disks, [&] {
      dispatchWith(s.diskPass,
                   {s.positions, s.diskPosition, s.diskNormal, s.triangles, s.adjOffset,
                    s.adjTriangle, s.representative},
                   s.disks, GL_SHADER_STORAGE_BARRIER_BIT);
    });
    pass(Refit, [&] {
      glUseProgram(s.refit);
      bind(0, s.nodes);
      bind(1, s.diskPosition);
      bind(2, s.diskNormal);
      bind(3, s.levelNodes);
      setFloat(s.refit, "reachShare", kReachShare);
      const GLint first = glGetUniformLocation(s.refit, "levelFirst"),
                  count = glGetUniformLocation(s.refit, "levelCount");
      for (std::size_t l = s.levels.levels(); l-- > 0;) {  // deepest first: children before parents
        const std::uint32_t begin = s.levels.offset[l], n = s.levels.offset[l + 1] - begin;
        glUniform1ui(first, begin);
        glUniform1ui(count, n);
        glDispatchCompute(groups(n), 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
      }
    });
    s.posed = true;
  }

  if (s.options.geometryOnly) cull = false;
  // (d): image-space culling into the receiver list.
  s.culled = cull;
  if (cull) {
    pass(Cull, [&] {
      if (width != s.depthWidth || height != s.depthHeight) {
        s.depthTexture = gl::Texture(GL_TEXTURE_2D);
        glTextureStorage2D(s.depthTexture, 1, GL_DEPTH_COMPONENT32F, width, height);
        glTextureParameteri(s.depthTexture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(s.depthTexture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glNamedFramebufferTexture(s.fbo, GL_DEPTH_ATTACHMENT, s.depthTexture, 0);
        glNamedFramebufferDrawBuffer(s.fbo, GL_NONE);
        glNamedFramebufferReadBuffer(s.fbo, GL_NONE);
        if (glCheckNamedFramebufferStatus(s.fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
          throwRuntimeError("OpenGL", "the culling depth buffer is incomplete");
        }
        s.depthWidth = width, s.depthHeight = height;
      }
      // The caller's framebuffer, viewport and depth state are restored afterwards.
      GLint previousFbo = 0, previousViewport[4] = {};
      glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFbo);
      glGetIntegerv(GL_VIEWPORT, previousViewport);
      const GLboolean depthTest = glIsEnabled(GL_DEPTH_TEST), cullFace = glIsEnabled(GL_CULL_FACE);
      GLboolean depthMask = GL_TRUE;
      glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
      GLint depthFunc = GL_LESS;
      glGetIntegerv(GL_DEPTH_FUNC, &depthFunc);

      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.fbo);
      glViewport(0, 0, width, height);
      glEnable(GL_DEPTH_TEST);
      glDisable(GL_CULL_FACE);  // any side hides what is behind it
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
      const float far = 1.0f;
      glClearNamedFramebufferfv(s.fbo, GL_DEPTH, 0, &far);
      glUseProgram(s.depth);
      glUniformMatrix4fv(glGetUniformLocation(s.depth, "viewProjection"), 1, GL_FALSE,
                         glm::value_ptr(viewProjection));
      glBindVertexArray(s.vao);
      glDrawElements(GL_TRIANGLES, GLsizei(3 * s.triangleCount), GL_UNSIGNED_INT, nullptr);
      glBindVertexArray(0);

      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previousFbo));
      glViewport(previousViewport[0], previousViewport[1], previousViewport[2],
                 previousViewport[3]);
      if (!depthTest) glDisable(GL_DEPTH_TEST);
      if (cullFace) glEnable(GL_CULL_FACE);
      glDepthMask(depthMask);
      glDepthFunc(GLenum(depthFunc));

      glNamedBufferSubData(s.receiverList, 0, sizeof kEmptyList, kEmptyList.data());
      glUseProgram(s.cull);
      glUniformMatrix4fv(glGetUniformLocation(s.cull, "viewProjection"), 1, GL_FALSE,
                         glm::value_ptr(viewProjection));
      const glm::mat4 inverse = glm::inverse(viewProjection);
      glUniformMatrix4fv(glGetUniformLocation(s.cull, "inverseViewProjection"), 1, GL_FALSE,
                         glm::value_ptr(inverse));
      glUniform2i(glGetUniformLocation(s.cull, "viewport"), width, height);
      glBindTextureUnit(0, s.depthTexture);
      bind(1, s.diskPosition);
      bind(7, s.receiverList);
      glDispatchCompute(groups(s.disks), 1, 1);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
      glBindTextureUnit(0, 0);
    });
  }
  // (e): occlusion on the resident disks and tree (every light's cone query too), then shading.
  if (!s.options.geometryOnly) {
    pass(Occlude, [&] { s.occlusion->run(s.occlusionInputs(), cull); });
    s.pendingLights = glm::uvec2(0u);
    s.pendingOcclusion = false;
  }
  if (s.shading && !s.options.geometryOnly) s.shadePasses(timings_);
  glUseProgram(0);
  s.readTimers(timings_);
  if (s.options.profile) glFinish();
  timings_.frameMs = frameTime.milliseconds();
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throwRuntimeError("OpenGL", "the frame pipeline failed with GL error " + std::to_string(e) +
                                    (e == GL_OUT_OF_MEMORY ? " (out of memory)" : ""));
  }
}

void GpuFramePipeline::setLighting(const sh::LightingModel* lighting, const Cubemap* radianceCube) {
  State& s = *s_;
  std::vector<gpu::GpuLight> next = packLights(lighting);  // throws before anything changes
  const std::size_t n = next.size();
  glm::uvec2 moved(0u);
  bool movedBeyond64 = false;
  for (std::size_t l = 0; l < n; ++l) {
    if (n == s.lights.size() && sameCone(next[l], s.lights[l])) continue;
    if (l < 32)
      moved.x |= 1u << l;
    else if (l < 64)
      moved.y |= 1u << (l - 32);
    else
      movedBeyond64 = true;
  }
  s.uploadLighting(lighting, radianceCube, std::move(next));
  s.pendingLights |= moved;
  s.pendingOcclusion = s.pendingOcclusion || movedBeyond64;
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throwRuntimeError("OpenGL", "updating the frame pipeline's lighting failed with GL error " +
                                    std::to_string(e));
  }
}

void GpuFramePipeline::setShading(ShadingMode mode, float albedo) {
  setFloat(s_->shade, "scale", float(double(albedo) / std::numbers::pi));
  setUint(s_->shade, "mode", modeCode(mode));
}

void GpuFramePipeline::reshade() {
  State& s = *s_;
  if (s.options.geometryOnly)
    throwUsageError("reshade", "the pipeline was built to stop after the refit");
  if (!s.posed) throwUsageError("reshade", "needs a frame first (runFrame)");
  const Stopwatch frameTime;
  timings_ = {};
  s.ran.fill(false);
  if (s.pendingOcclusion) {
    s.timed(Occlude, timings_, [&] { s.occlusion->run(s.occlusionInputs(), s.culled); });
  } else if ((s.pendingLights.x | s.pendingLights.y) != 0u) {
    s.timed(Occlude, timings_,
            [&] { s.occlusion->runLights(s.occlusionInputs(), s.culled, s.pendingLights); });
  }
  s.pendingLights = glm::uvec2(0u);
  s.pendingOcclusion = false;
  if (s.shading) s.shadePasses(timings_);
  glUseProgram(0);
  s.readTimers(timings_);
  if (s.options.profile) glFinish();
  timings_.frameMs = frameTime.milliseconds();
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throwRuntimeError("OpenGL", "re-shading failed with GL error " + std::to_string(e) +
                                    (e == GL_OUT_OF_MEMORY ? " (out of memory)" : ""));
  }
}

std::uint64_t GpuFramePipeline::occlusionDispatches() const {
  return s_->occlusion->dispatchCount();
}
std::uint64_t GpuFramePipeline::lightQueryDispatches() const {
  return s_->occlusion->lightDispatchCount();
}

std::size_t GpuFramePipeline::diskCount() const {
  return s_->disks;
}
std::size_t GpuFramePipeline::vertexCount() const {
  return s_->vertices;
}
std::size_t GpuFramePipeline::nodeCount() const {
  return s_->tree.nodeCount();
}
int GpuFramePipeline::treeDepth() const {
  return s_->tree.depth;
}
TreeKind GpuFramePipeline::treeKind() const {
  return s_->tree.kind;
}
const std::vector<std::uint32_t>& GpuFramePipeline::diskOfVertex() const {
  return s_->weld;
}
GLuint GpuFramePipeline::positionBuffer() const {
  return s_->positions;
}
GLuint GpuFramePipeline::radianceBuffer() const {
  return s_->vertexRadiance;
}

std::size_t GpuFramePipeline::receiverCount() const {
  if (!s_->culled) return s_->disks;
  return gl::readBuffer<std::uint32_t>(s_->receiverList, 1, 3)[0];
}

std::uint64_t GpuFramePipeline::nodesVisited() const {
  return s_->occlusion->nodesVisited();
}

std::vector<glm::vec3> GpuFramePipeline::readPositions() const {
  const std::vector<glm::vec4> p = gl::readBuffer<glm::vec4>(s_->positions, s_->vertices);
  return std::vector<glm::vec3>(p.begin(), p.end());
}

DiskSet GpuFramePipeline::readDisks() const {
  DiskSet d;
  const std::vector<glm::vec4> p = gl::readBuffer<glm::vec4>(s_->diskPosition, s_->disks);
  const std::vector<glm::vec4> n = gl::readBuffer<glm::vec4>(s_->diskNormal, s_->disks);
  for (std::size_t i = 0; i < s_->disks; ++i) {
    d.position.push_back(glm::vec3(p[i]));
    d.normal.push_back(glm::vec3(n[i]));
    d.area.push_back(p[i].w);
    d.reach.push_back(n[i].w);  // disks.comp.glsl keeps the reach in the normal's w
  }
  d.diskOfVertex = s_->weld;
  return d;
}

DiskTree GpuFramePipeline::readTree() const {
  DiskTree t = s_->tree;
  const std::vector<gpu::GpuNode> nodes = gl::readBuffer<gpu::GpuNode>(s_->nodes, t.nodeCount());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    t.position[i] = glm::vec3(nodes[i].positionArea);
    t.area[i] = nodes[i].positionArea.w;
    t.normal[i] = glm::vec3(nodes[i].normalCoherence);
    t.coherence[i] = nodes[i].normalCoherence.w;
    t.radius[i] = nodes[i].radius;
    t.skip[i] = nodes[i].skip;
    t.disk[i] = nodes[i].disk;
    t.secondChild[i] = nodes[i].secondChild;
  }
  return t;
}

std::vector<float> GpuFramePipeline::readVisibility() const {
  return gl::readBuffer<float>(s_->occlusion->visibility(),
                               s_->disks * std::size_t(s_->dirs.count));
}
std::vector<float> GpuFramePipeline::readAo() const {
  return gl::readBuffer<float>(s_->occlusion->ao(), s_->disks);
}

std::vector<std::vector<float>> GpuFramePipeline::readLightVisibility() const {
  const std::size_t n = s_->lights.size();
  const std::vector<float> all = gl::readBuffer<float>(s_->lightVisibility, s_->disks * n);
  std::vector<std::vector<float>> out(n, std::vector<float>(s_->disks));
  for (std::size_t r = 0; r < s_->disks; ++r)
    for (std::size_t l = 0; l < n; ++l) out[l][r] = all[r * n + l];
  return out;
}

std::vector<std::uint32_t> GpuFramePipeline::readVisibleDisks() const {
  if (!s_->culled) return {};
  std::vector<std::uint32_t> list =
      gl::readBuffer<std::uint32_t>(s_->receiverList, receiverCount(), 4);
  std::sort(list.begin(), list.end());
  return list;
}

std::vector<glm::vec3> GpuFramePipeline::readDiskRadiance() const {
  const std::vector<glm::vec4> r = gl::readBuffer<glm::vec4>(s_->diskRadiance, s_->disks);
  return std::vector<glm::vec3>(r.begin(), r.end());
}
std::vector<glm::vec3> GpuFramePipeline::readVertexRadiance() const {
  const std::vector<glm::vec4> r = gl::readBuffer<glm::vec4>(s_->vertexRadiance, s_->vertices);
  return std::vector<glm::vec3>(r.begin(), r.end());
}

}  // namespace envlight
