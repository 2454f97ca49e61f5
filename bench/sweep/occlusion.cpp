// `envlight bench`, occlusion group: per scene, the disk tree (LOD threshold x directions x
// tree x combine mode x coverage kernel, on the CPU, brute force, and the GPU pass) and
// Embree at 1..256 rays per vertex, each as AO error per vertex against Embree against ms
// per frame.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "envlight/core/data_paths.h"
#include "envlight/core/error.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/scenes.h"
#include "occlusion_scene.h"
#include "plan.h"

namespace envlight::bench {

namespace {

struct SceneSpec {
  std::string name, base;  // base: the name --scenes matches too ("sydney" for every frame)
  std::function<Mesh()> load;
  int frame = 0;
  bool large = false;  // the 100k-vertex mesh: a reduced sweep
};

struct DiskConfig {
  std::string method;  // disk-cpu, disk-brute, disk-gpu
  float lod;
  int dirs;
  TreeKind tree;
  CombineMode combine;
  CoverageKernel kernel;
  bool nearField;
};

// `values` with `v` added in order when missing: the sweeps always measure the defaults.
template <class T>
std::vector<T> withValue(std::vector<T> values, T v) {
  if (std::find(values.begin(), values.end(), v) == values.end())
    values.insert(std::upper_bound(values.begin(), values.end(), v), v);
  return values;
}

// `kernel`, or the sub-cell kernel where `kernel` does not take combine mode `m` (the
// union kernel combines per sub-direction: sides and sum only).
CoverageKernel kernelTaking(CoverageKernel kernel, CombineMode m) {
  if (kernel != CoverageKernel::Union || m == CombineMode::Sides || m == CombineMode::SumClamp)
    return kernel;
  return CoverageKernel::SubCells;
}

// The sweep around the library's defaults (MeshShadingOptions{}, so a changed default is
// measured and judged without touching the bench): lod x dirs with the default kernel and
// combine mode; each other kernel, combine mode and the other tree along lod at the
// default dirs and at 36 (the full run: lod x dirs on both trees, the modes on both).
std::vector<DiskConfig> diskConfigs(bool quick, bool large, TreeKind primary, bool hasUv) {
  const MeshShadingOptions d;
  const float lod0 = d.occlusion.lod;
  const int dirs0 = d.directions;
  const CombineMode combine0 = d.occlusion.combine;
  const CoverageKernel kernel0 = d.occlusion.kernel;
  const bool near0 = d.occlusion.exactNearField;
  std::vector<DiskConfig> c;
  const TreeKind other = primary == TreeKind::Uv ? TreeKind::Spatial : TreeKind::Uv;
  auto cpuNear = [&](float lod, int dirs, TreeKind t, CombineMode m, CoverageKernel k,
                     bool nearField) {
    c.push_back({"disk-cpu", lod, dirs, t, m, k, nearField});
  };
  auto cpu = [&](float lod, int dirs, TreeKind t, CombineMode m, CoverageKernel k) {
    cpuNear(lod, dirs, t, m, k, near0);
  };
  if (large) {
    // --quick: the default lod at 100k is timed by the scaling group (the same torus size);
    // one cap-kernel row says whether the cheaper kernel holds up at this size.
    for (float lod : quick ? std::vector<float>{0.5f, 1.0f} : withValue<float>({0.5f, 1.0f}, lod0))
      cpu(lod, dirs0, primary, combine0, kernel0);
    cpu(1.0f, dirs0, primary, combine0, CoverageKernel::Cap);
    if (!quick) {
      cpu(lod0, 4, primary, combine0, kernel0);
      cpu(0.5f, 4, primary, combine0, kernel0);
    }
    return c;
  }
  // Both ends reach past the knee (lod 1, 36 directions on the torus and the bunny), so the
  // knee is not the sweep's edge.
  const std::vector<float> lods =
      withValue<float>(quick ? std::vector<float>{0.1f, 0.25f, 0.5f, 1.0f, 2.0f}
                             : std::vector<float>{0.05f, 0.1f, 0.25f, 0.5f, 1.0f, 2.0f},
                       lod0);
  const std::vector<int> dirs = withValue<int>(
      quick ? std::vector<int>{4, 16, 36, 64} : std::vector<int>{4, 9, 16, 36, 64}, dirs0);
  std::vector<TreeKind> trees{primary};
  if (!quick && hasUv) trees.push_back(other);
  for (TreeKind t : trees)
    for (float lod : lods)
      for (int n : dirs) cpu(lod, n, t, combine0, kernel0);
  // Every other kernel, combine mode and (--quick) the other tree along lod at the default
  // dirs and at 36 (the knee's on the torus and the bunny): their cost shares shift with
  // lod, so one point would not say where each wins.
  const std::vector<int> axisDirs = withValue<int>({36}, dirs0);
  if (quick && hasUv)
    for (int n : axisDirs)
      for (float lod : lods) cpu(lod, n, other, combine0, kernel0);
  for (CoverageKernel k :
       {CoverageKernel::Adaptive, CoverageKernel::SubCells, CoverageKernel::Cap}) {
    if (k == kernel0) continue;
    for (int n : axisDirs)
      for (float lod : lods) cpu(lod, n, primary, combine0, k);
  }
  for (CombineMode m : {CombineMode::Multiplicative, CombineMode::SumClamp,
                        CombineMode::Exponential, CombineMode::Bunnell, CombineMode::Sides}) {
    if (m == combine0) continue;
    for (TreeKind t : trees)
      for (int n : axisDirs)
        for (float lod : lods) cpu(lod, n, t, m, kernelTaking(kernel0, m));
  }
  // The near field the other way, with the default combine and with the product (the
  // combine it was first measured with), along lod.
  for (CombineMode m : withValue<CombineMode>({CombineMode::Multiplicative}, combine0))
    for (int n : axisDirs)
      for (float lod : lods) cpuNear(lod, n, primary, m, kernelTaking(kernel0, m), !near0);
  for (int n : quick ? std::vector<int>{dirs0} : withValue<int>({4, 16, 64}, dirs0))
    c.push_back({"disk-brute", 0.0f, n, primary, combine0, kernel0, near0});
  // llvmpipe caps an invocation's loops at 65535 iterations: no GPU below lod 0.1.
  for (float lod : quick ? withValue<float>({1.0f}, lod0)
                         : withValue<float>({0.1f, 0.25f, 0.5f, 1.0f, 2.0f}, lod0))
    for (int n : quick ? std::vector<int>{dirs0} : withValue<int>({4, 16, 36}, dirs0))
      c.push_back({"disk-gpu", lod, n, primary, combine0, kernel0, near0});
  return c;
}

void gpuReady(GpuState& gpu, BenchNotes& notes) {
  if (gpu.tried) return;
  gpu.tried = true;
  try {
    gpu.context = gl::createHeadlessContext(gpu.contextOptions);
    notes.glRenderer = gpu.context->info().renderer + " (" + gpu.context->info().version + ")";
    gpu.pass = std::make_unique<GpuOcclusion>();
  } catch (const Error& e) {
    gpu.failure = e.what();
    notes.add("GPU rows skipped: no OpenGL 4.5 context (" + gpu.failure + ")");
  }
}

void addSceneJobs(const SceneSpec& spec, const BenchSettings& settings, std::vector<BenchJob>& jobs,
                  BenchNotes& notes, const std::shared_ptr<GpuState>& gpu) {
  auto scene = std::make_shared<OcclusionScene>();
  scene->name = spec.name;
  const int repeats = settings.repeats;
  BenchNotes* notesPtr = &notes;
  // Loaded once, here: the sweep's primary tree (below) depends on it.
  const auto mesh = std::make_shared<const Mesh>(spec.load());
  // Ground truth first: everything after it is measured against it.
  jobs.push_back(
      {"occlusion " + spec.name + ": mesh, disks, trees, Embree ground truth (256 and 1024 rays)",
       [scene, spec, mesh](ResultsTable&) {
         prepareScene(*scene, *mesh,
                      mesh->keyframes.empty() ? mesh->positions
                                              : mesh->keyframes.at(std::size_t(spec.frame)));
         scene->groundTruth = embreeFrame(*scene, 256, 1);
         scene->ref1024 = embreeFrame(*scene, 1024, 2);
       }});
  for (int rays : {1, 4, 16, 64, 256}) {
    jobs.push_back({"occlusion " + spec.name + " embree rays=" + std::to_string(rays),
                    [scene, rays, repeats](ResultsTable& table) {
                      BenchRow row{.group = "occlusion",
                                   .method = "embree",
                                   .scene = scene->name,
                                   .params = "rays=" + std::to_string(rays)};
                      std::vector<float> ao;
                      row.ms = fastestMs(
                          repeats, [&] { ao = embreeFrame(*scene, rays, 1); }, row.repeats);
                      const AoError e = aoError(ao, scene->ref1024);
                      row.error = e.mean;
                      row.errorP95 = e.p95;
                      row.errorRef1024 = e.mean;
                      row.vertices = (long long)scene->disks.size();
                      row.rays = rays;
                      table.add(row);
                    }});
  }
  // The primary tree is the one `--tree auto` picks for the scene (chooseTreeKind on its
  // rest pose), on which the defaults are judged; its brute-force rows name it.
  std::size_t diskCount = 0;
  const std::vector<std::uint32_t> weld = weldByPosition(mesh->positions, &diskCount);
  const DiskSet rest = buildDisks(mesh->positions, mesh->triangles, weld, diskCount);
  const std::vector<glm::vec2> uvs = diskUvs(rest, mesh->uvs);
  const bool hasUv = usableUvs(uvs, rest.size());
  const TreeKind primary = chooseTreeKind(rest, uvs);
  if (!hasUv)
    notes.add(spec.name + " has no usable UVs: its disk tree is spatial only");
  else if (primary == TreeKind::Spatial)
    notes.add(spec.name + ": the auto tree is spatial (its uv tree's nodes are looser)");
  for (const DiskConfig& c : diskConfigs(settings.quick, spec.large, primary, hasUv)) {
    const std::string params = diskParams(c.lod, c.dirs, c.tree, c.combine, c.kernel, c.nearField);
    jobs.push_back(
        {"occlusion " + spec.name + " " + c.method + " " + params,
         [scene, c, params, repeats, gpu, notesPtr](ResultsTable& table) {
           if (!scene->trees.count(c.tree)) {
             notesPtr->add(scene->name + ": no usable UVs, uv tree rows skipped");
             return;
           }
           OcclusionOptions options;
           options.lod = c.lod;
           options.combine = c.combine;
           options.kernel = c.kernel;
           options.exactNearField = c.nearField;
           options.bruteForce = c.method == "disk-brute";
           BenchRow row{
               .group = "occlusion", .method = c.method, .scene = scene->name, .params = params};
           std::vector<float> ao;
           if (c.method == "disk-gpu") {
             gpuReady(*gpu, *notesPtr);
             if (!gpu->pass) return;
             row.ms = fastestMs(
                 repeats,
                 [&] {
                   ao = diskFrameGpu(*scene, *gpu->pass, c.tree, c.dirs, options,
                                     &row.nodesPerReceiver);
                 },
                 row.repeats);
           } else {
             row.ms = fastestMs(
                 repeats,
                 [&] { ao = diskFrame(*scene, c.tree, c.dirs, options, &row.nodesPerReceiver); },
                 row.repeats);
           }
           const AoError e = aoError(ao, scene->groundTruth);
           row.error = e.mean;
           row.errorP95 = e.p95;
           row.errorRef1024 = aoError(ao, scene->ref1024).mean;
           row.vertices = (long long)scene->disks.size();
           table.add(row);
         }});
  }
}

}  // namespace

// A torus of about `vertices` vertices (ring : tube = 5 : 3), as bench/occlusion_bench.cpp.
Mesh benchTorus(int vertices) {
  const int tube = std::max(3, int(std::sqrt(vertices * 3.0 / 5.0)));
  Mesh m = makeTorus(std::max(3, vertices / tube), tube);
  return m;
}

void addOcclusionJobs(const BenchSettings& settings, std::vector<BenchJob>& jobs,
                      BenchNotes& notes) {
  const std::string sydney = bundledPath("meshes/sydney.md2"),
                    bunny = bundledPath("meshes/bunny.obj");
  std::vector<SceneSpec> specs = {
      {"torus", "torus", [] { return makeTorus(); }, 0, false},
      {"shapes", "shapes", [] { return makeShapes(); }, 0, false},
      // An interior lit through a window: creases everywhere, most of it near field.
      {"room", "room", [] { return makeRoom(); }, 0, false},
      {"bunny", "bunny", [bunny] { return loadMesh(bunny); }, 0, false},
  };
  for (int frame : {0, 40, 120})
    specs.push_back({"sydney-f" + std::to_string(frame), "sydney",
                     [sydney] { return loadMesh(sydney); }, frame, false});
  // Scans with thin, overlapping parts, from Debian's assimp-testmodels (scripts/install-deps).
  const std::pair<const char*, const char*> scans[] = {{"spider", "OBJ/spider.obj"},
                                                       {"wuson", "PLY/Wuson.ply"}};
  for (const auto& [name, path] : scans) {
    const std::string file = std::string("/usr/share/assimp/models/") + path;
    if (std::filesystem::exists(file)) {
      specs.push_back({name, name, [file] { return loadMesh(file); }, 0, false});
    } else if (settings.wants(name)) {
      notes.add(std::string(name) + " skipped: " + file +
                " not found (Debian's assimp-testmodels)");
    }
  }
  specs.push_back({"torus-100k", "torus-100k", [] { return benchTorus(100000); }, 0, true});
  auto gpu = std::make_shared<GpuState>();
  gpu->contextOptions = settings.glOptions;
  for (const SceneSpec& s : specs) {
    if (settings.wants(s.name) || settings.wants(s.base))
      addSceneJobs(s, settings, jobs, notes, gpu);
  }
}

}  // namespace envlight::bench
