// Google Benchmark: the disk-tree occlusion against brute force, by vertex count.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <string>

#include "envlight/occlusion/occlusion.h"
#include "envlight/occlusion/scenes.h"

namespace {

using namespace envlight;

// A torus of about `vertices` vertices (ring : tube = 5 : 3).
Mesh torusOf(int vertices) {
  const int tube = std::max(3, int(std::sqrt(vertices * 3.0 / 5.0)));
  return makeTorus(std::max(3, vertices / tube), tube);
}

// Arg 1: the coverage kernel (0 subcells, 1 cap, 2 adaptive). The counters are the
// profile of the cost: occluders per receiver, cells each touches, and the share of
// those cells measured on 25 sub-cells.
CoverageKernel kernelArg(std::int64_t k) {
  return k == 0   ? CoverageKernel::SubCells
         : k == 1 ? CoverageKernel::Cap
                  : CoverageKernel::Adaptive;
}

void run(benchmark::State& state, bool brute) {
  const Mesh mesh = torusOf(int(state.range(0)));
  const DiskSet disks = buildDisks(mesh.positions, mesh.triangles);
  const DiskTree tree = buildDiskTree(disks, TreeKind::Uv, diskUvs(disks, mesh.uvs));
  const HemisphereDirections dirs = makeHemisphereDirections(16);
  OcclusionOptions options;
  options.bruteForce = brute;
  options.kernel = kernelArg(state.range(1));
  OcclusionResult last;
  for (auto _ : state) {
    last = computeOcclusion(disks, tree, dirs, options);
    benchmark::DoNotOptimize(last.ao.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(disks.size()));  // receivers per second
  state.SetLabel(coverageKernelName(options.kernel));
  state.counters["vertices"] = double(disks.size());
  state.counters["occluders/rcv"] = double(last.nodesVisited) / double(disks.size());
  state.counters["cells/occluder"] =
      double(last.cellsTouched) / double(std::max<std::uint64_t>(last.nodesVisited, 1));
  state.counters["subcell_share"] =
      double(last.subCellCells) / double(std::max<std::uint64_t>(last.cellsTouched, 1));
}

void BM_OcclusionTree(benchmark::State& state) {
  run(state, false);
}
void BM_OcclusionBrute(benchmark::State& state) {
  run(state, true);
}

BENCHMARK(BM_OcclusionTree)
    ->ArgsProduct({{1000, 10000, 100000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_OcclusionBrute)
    ->ArgsProduct({{1000, 10000}, {0, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

// ---------------------------------------------------------------------------------------
// The per-frame GPU pipeline (gpu_frame_pipeline.h): deform, disks, refit, [cull],
// occlusion and SH shading per frame, on whatever GL the headless context finds
// (llvmpipe on the CI machines). Reports frames per second and the per-pass wall times.

#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "envlight/core/data_paths.h"
#include "envlight/gl/context.h"
#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/sh/accuracy.h"

namespace {

gl::GlContext& context() {
  static std::unique_ptr<gl::GlContext> c = gl::createHeadlessContext();
  c->makeCurrent();
  return *c;
}

// A torus of about `vertices` vertices twisting like makeTwistingTorus, over 8 keyframes:
// a deforming mesh of any size.
Mesh twistingTorusOf(int vertices) {
  Mesh m = torusOf(vertices);
  m.name = "twisting torus " + std::to_string(m.vertexCount());
  m.framesPerSecond = 30.0;
  for (int f = 0; f < 8; ++f) {
    const float amplitude = 1.0f * std::sin(2.0f * 3.14159265f * float(f) / 8.0f);
    std::vector<glm::vec3> ps(m.positions.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const glm::vec3 p = m.positions[i];
      const float a = amplitude * p.x;  // twist about X, growing along it
      ps[i] = {p.x, std::cos(a) * p.y - std::sin(a) * p.z, std::sin(a) * p.y + std::cos(a) * p.z};
    }
    m.keyframes.push_back(std::move(ps));
  }
  return m;
}

// A wall in front of the left half of `scene` as seen from +Z (its far side and its left
// half hidden: the culling case of the paper, sec. 4).
Mesh withWall(Mesh scene) {
  const Bounds b = computeBounds(scene.keyframes.empty() ? scene.positions : scene.keyframes[0]);
  const float r = b.radius();
  Mesh wall = makePlane(8, 2.0f * r);
  for (glm::vec3& p : wall.positions)
    p = glm::vec3(p.x, -p.z, p.y) + glm::vec3(b.centre().x - r, b.centre().y, b.max.z + 0.5f * r);
  for (glm::vec3& n : wall.normals) n = glm::vec3(n.x, -n.z, n.y);
  // appendMesh does not merge keyframes: extend each with the static wall.
  std::vector<std::vector<glm::vec3>> frames = std::move(scene.keyframes);
  scene.keyframes.clear();
  appendMesh(scene, wall, glm::vec3(0.0f));
  for (auto& f : frames) f.insert(f.end(), wall.positions.begin(), wall.positions.end());
  scene.keyframes = std::move(frames);
  scene.name += " + wall";
  return scene;
}

glm::mat4 cameraFor(const Mesh& mesh) {
  const Bounds b = computeBounds(mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0]);
  const float r = b.radius();
  return glm::perspective(glm::radians(45.0f), 16.0f / 9.0f, 0.05f * r, 20.0f * r) *
         glm::lookAt(b.centre() + glm::vec3(0.0f, 0.0f, 3.0f * r), b.centre(),
                     glm::vec3(0.0f, 1.0f, 0.0f));
}

sh::LightingModel benchSky() {
  sh::LightingModel model;
  model.residual = sh::ShRgb(2);
  model.residual.coeffs[0] = {2.0, 1.8, 1.6};
  model.residual.coeffs[2] = {1.0, 1.0, 1.3};
  model.residual.coeffs[6] = {0.3, 0.2, 0.1};
  return model;
}

void runPipeline(benchmark::State& state, const Mesh& mesh, bool cull, bool geometryOnly = false) {
  const gl::ContextInfo& gl = context().info();
  const sh::LightingModel sky = benchSky();
  GpuFrameOptions options;
  options.geometryOnly = geometryOnly;
  options.lighting = &sky;
  options.profile = state.range(0) != 0;
  options.occlusion.kernel = kernelArg(state.range(1));
  GpuFramePipeline pipeline(mesh, options);
  const glm::mat4 camera = cameraFor(mesh);
  double t = 0.0;
  GpuPassTimes sum, gpuSum;
  std::size_t receivers = 0;
  for (auto _ : state) {
    pipeline.runFrame(t, camera, 960, 540, cull);  // waits for the frame (timer query results)
    t += 1.0 / 30.0;
    const GpuFrameTimings& f = pipeline.timings();
    sum.deform += f.wall.deform, sum.disks += f.wall.disks, sum.refit += f.wall.refit;
    sum.cull += f.wall.cull, sum.occlusion += f.wall.occlusion, sum.shade += f.wall.shade;
    gpuSum.deform += f.gpu.deform, gpuSum.disks += f.gpu.disks, gpuSum.refit += f.gpu.refit;
    gpuSum.cull += f.gpu.cull, gpuSum.occlusion += f.gpu.occlusion, gpuSum.shade += f.gpu.shade;
    receivers = pipeline.receiverCount();
  }
  const double n = double(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.SetLabel(coverageKernelName(options.occlusion.kernel) + ", " + gl.renderer);
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["vertices"] = double(pipeline.vertexCount());
  state.counters["receivers"] = double(receivers);
  state.counters["occluders/rcv"] =
      double(pipeline.nodesVisited()) / double(std::max<std::size_t>(receivers, 1));
  if (options.profile) {
    state.counters["deform_ms"] = sum.deform / n, state.counters["disks_ms"] = sum.disks / n;
    state.counters["refit_ms"] = sum.refit / n, state.counters["cull_ms"] = sum.cull / n;
    state.counters["occl_ms"] = sum.occlusion / n, state.counters["shade_ms"] = sum.shade / n;
  }
  // The passes' GL timer queries: a GPU's own figures (llvmpipe answers ~0, its work
  // running at the next synchronisation: the wall times above are its figures).
  state.counters["gpu_deform_ms"] = gpuSum.deform / n,
  state.counters["gpu_disks_ms"] = gpuSum.disks / n;
  state.counters["gpu_refit_ms"] = gpuSum.refit / n,
  state.counters["gpu_cull_ms"] = gpuSum.cull / n;
  state.counters["gpu_occl_ms"] = gpuSum.occlusion / n,
  state.counters["gpu_shade_ms"] = gpuSum.shade / n;
}

const Mesh& sceneNamed(const std::string& name) {
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Mesh m;
  if (name == "torus")
    m = makeTorus();
  else if (name == "shapes")
    m = makeShapes();
  else if (name == "twisting-torus")
    m = makeTwistingTorus();
  else if (name == "sydney")
    m = loadMesh(bundledPath("meshes/sydney.md2"));
  else if (name == "10k")
    m = twistingTorusOf(10000);
  else if (name == "100k")
    m = twistingTorusOf(100000);
  else if (name == "1M")
    m = twistingTorusOf(1000000);
  else if (name == "10k+wall")
    m = withWall(twistingTorusOf(10000));
  return cache.emplace(name, std::move(m)).first->second;
}

// Arg 0: profile (glFinish between passes, per-pass wall times; on llvmpipe the frame
// time is the same either way, as the work runs at the first synchronisation). Run with
// --benchmark_min_time=0.01: a frame on llvmpipe takes seconds. Arg 1: the kernel, as for
// BM_OcclusionTree.
#define ENVLIGHT_FRAME_BENCH(label, scene, cull)   \
  void BM_Frame_##label(benchmark::State& state) { \
    runPipeline(state, sceneNamed(scene), cull);   \
  }                                                \
  BENCHMARK(BM_Frame_##label)                      \
      ->ArgsProduct({{1}, {0, 1, 2}})              \
      ->Unit(benchmark::kMillisecond)              \
      ->UseRealTime()

ENVLIGHT_FRAME_BENCH(Torus, "torus", false);
ENVLIGHT_FRAME_BENCH(TwistingTorus, "twisting-torus", false);
ENVLIGHT_FRAME_BENCH(Shapes, "shapes", false);
ENVLIGHT_FRAME_BENCH(Sydney, "sydney", false);
ENVLIGHT_FRAME_BENCH(Sydney_Cull, "sydney", true);
ENVLIGHT_FRAME_BENCH(Torus10k, "10k", false);
ENVLIGHT_FRAME_BENCH(Torus10kWall_NoCull, "10k+wall", false);
ENVLIGHT_FRAME_BENCH(Torus10kWall_Cull, "10k+wall", true);
void BM_Frame_Torus100k(benchmark::State& state) {
  runPipeline(state, sceneNamed("100k"), false);
}
// The per-frame geometry passes alone (deform, disks, refit) of a deforming torus of 10k
// to 1M vertices: their scaling, where a full frame at 1M (its occlusion pass) would take
// hours on llvmpipe. Arg 0 = 1 (profiled), arg 1 unused (the kernel).
void BM_FrameGeometry(benchmark::State& state) {
  const char* names[] = {"10k", "100k", "1M"};
  runPipeline(state, sceneNamed(names[state.range(2)]), false, true);
}
BENCHMARK(BM_FrameGeometry)
    ->ArgsProduct({{1}, {2}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Frame_Torus100k)
    ->ArgsProduct({{1}, {0, 1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// A whole frame of a deforming torus of arg 2 vertices (scripts/gpu-bench: 1M on a GPU,
// fewer with --quick on llvmpipe, where 1M would take hours). Args 0, 1 as BM_Frame_*.
void BM_Frame_Deforming(benchmark::State& state) {
  static std::map<std::int64_t, Mesh> meshes;
  auto it = meshes.find(state.range(2));
  if (it == meshes.end())
    it = meshes.emplace(state.range(2), twistingTorusOf(int(state.range(2)))).first;
  runPipeline(state, it->second, false);
}
BENCHMARK(BM_Frame_Deforming)
    ->ArgsProduct({{1}, {0}, {10000, 100000, 1000000}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
