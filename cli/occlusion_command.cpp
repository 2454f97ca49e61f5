// `envlight occlusion`: anisotropic occlusion (and shading) of a mesh's vertices with
// one backend -- the disk tree on the CPU, the per-frame GPU pipeline, brute force, or
// the Embree ray-traced reference -- written to JSON for comparison between backends and
// with other tracers. Every backend's result is a MeshShadingResult, so one writer.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.h"
#include "environment_input.h"
#include "envlight/core/atomic_file.h"
#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/auto_quality.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/ray_shading.h"
#include "gl_options.h"
#include "lighting_input.h"
#include "mesh_input.h"
#include "occlusion_gpu.h"

namespace envlight::cli {

namespace {

struct OcclusionOptionsCli {
  std::string mesh, scene, env, shFile, lights, out;
  int frame = 0, dirs = 16, rays = 64;
  std::string order = "auto", extractLights = "auto";  // as `envlight bake`'s
  std::string tree = "auto", combine = combineModeName(OcclusionOptions{}.combine), backend = "cpu",
              mode = "aniso";
  float lod = OcclusionOptions{}.lod, albedo = 0.8f;
  std::string kernel = coverageKernelName(MeshShadingOptions{}.occlusion.kernel);  // --kernel
  std::string solidAngle = solidAngleModelName(OcclusionOptions{}.solidAngle);     // --solid-angle
  std::string quality;  // --quality: auto lod and dirs within this AO error
  // --near-field: off | exact (near_field.h; cpu and gpu)
  std::string nearField = MeshShadingOptions{}.occlusion.exactNearField ? "exact" : "off";
  float nearRadii = MeshShadingOptions{}.occlusion.nearFieldRadii;
  bool lodOrDirsGiven = false;
};

nlohmann::json vec3Array(const std::vector<glm::vec3>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const glm::vec3& x : v) a.push_back({x.x, x.y, x.z});
  return a;
}

int runOcclusion(const OcclusionOptionsCli& o) {
  const Stopwatch total;
  // Options first.
  HemisphereDirections dirs = makeHemisphereDirections(o.dirs);
  const double qualityTolerance = o.quality.empty() ? 0.0 : parseQualityTolerance(o.quality);
  if (!o.quality.empty() && o.lodOrDirsGiven)
    throwUsageError("--quality", "chooses --lod and --dirs; give one or the other");
  if (!o.quality.empty() && o.backend == "reference")
    throwUsageError("--quality", "applies to the disk tree, not --backend reference");
  OcclusionOptions occ;
  occ.combine = parseCombineMode(o.combine);
  occ.kernel = parseCoverageKernel(o.kernel);
  occ.solidAngle = parseSolidAngleModel(o.solidAngle);
  if (!(o.lod >= 0.0f && o.lod <= 4.0f))
    throwUsageError("--lod", "must be in [0, 4] (radius over distance; 0 = exact)");
  occ.lod = o.lod;
  if (o.nearField != "off" && o.nearField != "exact")
    throwUsageError("--near-field", "unknown mode '" + o.nearField + "' (off, exact)");
  occ.exactNearField = o.nearField == "exact";
  if (!(o.nearRadii >= 1.0f && o.nearRadii <= 64.0f))
    throwUsageError("--near-radii", "must be in [1, 64] disk radii");
  occ.nearFieldRadii = o.nearRadii;
  if (o.rays < 1 || o.rays > 65536) throwUsageError("--rays", "must be 1..65536");
  if (!(o.albedo >= 0.0f && o.albedo <= 1.0f)) throwUsageError("--albedo", "must be in [0, 1]");
  LightingRequest lightingRequest{o.env, o.shFile, o.lights};
  lightingRequest.order = parseOrderChoice(o.order, 8);
  lightingRequest.extractLights = parseLightsChoice(o.extractLights, 4);
  MeshShadingOptions shading;
  if (o.backend == "cpu" || o.backend == "brute")
    shading.backend = OcclusionBackend::Cpu;
  else if (o.backend == "gpu")
    shading.backend = OcclusionBackend::Gpu;
  else if (o.backend == "reference")
    shading.backend = OcclusionBackend::Reference;
  else
    throwUsageError("--backend",
                    "unknown backend '" + o.backend + "' (cpu, gpu, brute, reference)");
  occ.bruteForce = o.backend == "brute";
  const ShadingMode mode = o.mode == "reference" ? ShadingMode::Aniso : parseShadingMode(o.mode);
  if (o.out.empty()) throwUsageError("--out", "is required");
  {
    std::error_code ec;
    const auto dir = std::filesystem::path(o.out).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
      throwRuntimeError(o.out, "output folder '" + dir.string() + "' does not exist");
    }
  }

  // Geometry and lighting.
  const Stopwatch loadTime;
  const MeshInput input = loadMeshInput(o.mesh, o.scene, o.frame);
  const Mesh& mesh = input.mesh;
  sh::LightingModel lighting;
  std::vector<std::string> notes;
  std::size_t fileLights = 0;
  const bool lit = loadLighting(lightingRequest, lighting, notes, &fileLights);
  for (const std::string& note : notes) std::cerr << "envlight: note: " << note << "\n";
  const double loadMs = loadTime.milliseconds();

  // Occlusion and shading, in one pass whatever the backend.
  shading.directions = o.dirs;
  shading.occlusion = occ;
  nlohmann::json qualityJson;
  if (!o.quality.empty()) {
    OcclusionQualityOptions qo;
    qo.tree = o.tree;
    qo.combine = occ.combine;
    const OcclusionQualityChoice q =
        chooseOcclusionQuality(mesh, input.positions(), qualityTolerance, qo);
    applyQuality(q, shading);
    dirs = makeHemisphereDirections(q.directions);
    std::cerr << "envlight: quality " << o.quality << ": " << describe(q) << "\n";
    qualityJson = {{"tolerance", qualityTolerance},
                   {"lod", q.lod},
                   {"dirs", q.directions},
                   {"met", q.met},
                   {"ao_error_mean", q.meanError},
                   {"ao_error_p95", q.p95Error},
                   {"receivers", q.receivers},
                   {"reference", "lod-0 tree at 64 directions on a random subsample of receivers"}};
  }
  shading.tree = o.tree;
  shading.mode = mode;
  shading.albedo = o.albedo;
  shading.rays = o.rays;
  std::unique_ptr<gl::GlContext> context;
  std::string backend = o.backend;  // the one that ran: gpu falls back to cpu without GL
  double contextMs = 0.0;
  if (shading.backend == OcclusionBackend::Gpu) {
    try {
      const Stopwatch contextTime;
      context = gl::createHeadlessContext(glOptions());
      contextMs = contextTime.milliseconds();
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::Runtime) throw;
      std::cerr << "envlight: note: " << e.what()
                << "; --backend gpu falls back to cpu (the same method)\n";
      shading.backend = OcclusionBackend::Cpu;
      backend = "cpu";
    }
  }
  // gpu: the whole per-frame pipeline (deform, disks, refit, occlusion, shade) at the
  // pose of --frame, not the occlusion pass alone, so the command measures what a frame
  // of `render --backend gpu` runs.
  std::optional<GpuOcclusionFrame> gpuFrame;
  if (context) {
    requireGpuShadable(o.lights, lighting.lights, fileLights);
    gpuFrame = runGpuOcclusionFrame(mesh, input.frame, lit ? &lighting : nullptr, shading);
    for (const std::string& line : gpuFrameMessages(*gpuFrame))
      std::cerr << "envlight: " << line << "\n";
  }
  const MeshShadingResult result =
      gpuFrame ? std::move(gpuFrame->result)
               : shadeMesh(mesh, input.positions(), lit ? &lighting : nullptr, shading);
  const DiskSet& disks = result.disks;
  const std::vector<float>& visibility = result.occlusion.visibility;
  const std::vector<float>& ao = result.occlusion.ao;

  nlohmann::json stats;
  stats["disks"] = disks.size();
  stats["degenerate_triangles"] = disks.degenerateTriangles;
  if (shading.backend == OcclusionBackend::Reference) {
    stats["rays"] = result.rays;
  } else {
    stats["nodes_visited"] = result.occlusion.nodesVisited;
    // Per receiver: what a frame's cost scales with (the union kernel's near-field pieces
    // count apart; the GPU does not count them).
    const double receivers = double(std::max<std::size_t>(disks.size(), 1));
    stats["nodes_visited_per_receiver"] = double(result.occlusion.nodesVisited) / receivers;
    stats["quads_rasterised_per_receiver"] = double(result.occlusion.quadsRasterised) / receivers;
    stats["tree_depth"] = result.treeDepth;
    stats["tree"] = result.treeKind == TreeKind::Uv ? "uv" : "spatial";
    stats["tree_nodes"] = result.treeNodes;
    stats["tree_topology"] = gpuFrame ? "rest pose, refitted" : "this pose";
  }
  if (gpuFrame) addGpuFrameStats(*gpuFrame, result, context->info().renderer, stats);

  // Per mesh vertex, through its disk.
  const std::size_t n = std::size_t(dirs.count), nv = mesh.vertexCount();
  std::vector<glm::vec3> vPos(nv), vNormal(nv);
  nlohmann::json vis = nlohmann::json::array(), aoJson = nlohmann::json::array();
  for (std::size_t v = 0; v < nv; ++v) {
    const std::uint32_t d = disks.diskOfVertex[v];
    vPos[v] = disks.position[d];
    vNormal[v] = disks.normal[d];
    vis.push_back(std::vector<float>(visibility.begin() + std::ptrdiff_t(d * n),
                                     visibility.begin() + std::ptrdiff_t((d + 1) * n)));
    aoJson.push_back(ao[d]);
  }
  nlohmann::json j;
  j["vertices"] = nv;
  j["positions"] = vec3Array(vPos);
  j["normals"] = vec3Array(vNormal);
  j["directions"] = vec3Array(dirs.local);
  j["directions_frame"] =
      "tangent space per vertex: z = normal, x = world +X projected on the tangent plane (+Z "
      "within 30 degrees of +-X)";
  j["weights"] = std::vector<float>(n, dirs.weight);
  j["visibility"] = vis;
  j["ao"] = aoJson;
  j["backend"] = backend;
  if (backend != o.backend) j["backend_requested"] = o.backend;
  j["settings"] = {{"dirs", dirs.count},
                   {"lod", shading.occlusion.lod},
                   {"combine", combineModeName(occ.combine)},
                   {"kernel", coverageKernelName(occ.kernel)},
                   {"rays", o.rays},
                   {"near_field", o.nearField},
                   {"solid_angle", solidAngleModelName(occ.solidAngle)},
                   {"near_radii", occ.nearFieldRadii},
                   {"frame", o.frame},
                   {"mode", o.mode},
                   {"albedo", o.albedo}};
  if (lit) {
    j["shading"] = vec3Array(result.vertexRadiance);
    j["lights"] = lighting.lights.size();
    j["sh_order"] = lighting.residual.order;
  }
  if (lit && shading.backend == OcclusionBackend::Reference) {
    // The ground truth of the shading itself, not only of the visibility: the full
    // integral of L V cos by rays, with the SH model (occlusion error alone) and, given a
    // map, with the map itself (occlusion plus lighting-representation error).
    const Stopwatch traceTime;
    const RayScene scene(input.positions(), mesh.triangles);
    RayShadingOptions rs;
    rs.samples = o.rays * dirs.count;
    rs.lightRays = o.rays;
    rs.albedo = o.albedo;
    j["shading_traced"] = vec3Array(traceModelShading(scene, vPos, vNormal, lighting, rs));
    if (!o.env.empty()) {
      const EnvironmentInput env = loadEnvironment(o.env);
      j["shading_environment"] =
          vec3Array(traceEnvironmentShading(scene, vPos, vNormal, env.image, rs));
    }
    j["shading_traced_samples"] = rs.samples;
    j["shading_traced_ms"] = traceTime.milliseconds();
  }
  j["stats"] = stats;
  if (!qualityJson.is_null()) j["quality"] = qualityJson;
  if (gpuFrame) {
    j["timing_ms"] = gpuFrameTimings(*gpuFrame, total.milliseconds(), loadMs, contextMs);
  } else {
    j["timing_ms"] = {{"total", total.milliseconds()},
                      {"load", loadMs},
                      {"tree_build", result.treeMs},
                      {"occlusion", result.occlusionMs},
                      {"shading", result.shadeMs}};
  }
  writeTextFileAtomically(o.out, j.dump() + "\n");
  double meanAo = 0.0;
  for (float a : ao) meanAo += a;
  std::printf(
      "wrote %s: %zu vertices (%zu disks), %d directions, backend %s, mean AO %.4f, %.1f ms "
      "(occlusion %.1f ms)\n",
      o.out.c_str(), nv, disks.size(), dirs.count, backend.c_str(),
      meanAo / std::max<std::size_t>(ao.size(), 1), total.milliseconds(), result.occlusionMs);
  return 0;
}

}  // namespace

void addOcclusionCommand(CLI::App& app, Action& action) {
  auto o = std::make_shared<OcclusionOptionsCli>();
  CLI::App* cmd =
      app.add_subcommand("occlusion", "Per-vertex anisotropic occlusion (and shading) to JSON");
  cmd->add_option("--mesh", o->mesh, "Mesh file (OBJ, PLY, glTF, FBX, MD2)");
  cmd->add_option("--scene", o->scene,
                  "Built-in scene: torus, shapes, room, twisting-torus, bending-tube (skinned)");
  cmd->add_option("--frame", o->frame, "Keyframe of an animated mesh")->capture_default_str();
  cmd->add_option("--env", o->env, "Environment map (lat-long): lighting, SH + extracted lights");
  cmd->add_option("--sh", o->shFile, "A bake's output folder or its sh.json: the lighting");
  cmd->add_option("--lights", o->lights, "Analytic lights (lights.json)");
  cmd->add_option("--order", o->order,
                  "SH order for --env (0..8), or auto: as envlight bake chooses it")
      ->capture_default_str();
  cmd->add_option("--extract-lights", o->extractLights,
                  "Bright sources of --env extracted as lights (0..4), or auto: as envlight "
                  "bake chooses them")
      ->capture_default_str();
  cmd->add_option("--dirs", o->dirs, "Hemisphere directions n (a square: 4, 9, 16, 25, 36, 64)")
      ->capture_default_str();
  cmd->add_option("--tree", o->tree,
                  "Disk tree: uv, spatial, auto (uv unless the mesh has no usable UVs or its uv "
                  "tree is over twice as loose as the spatial one)")
      ->capture_default_str();
  cmd->add_option(
         "--lod", o->lod,
         "LOD threshold: a node stands for its subtree below radius/distance T (0 = exact)")
      ->capture_default_str();
  cmd->add_option("--combine", o->combine,
                  "Occluder combination: sides (sum per side, facing and facing away, the larger), "
                  "sum, multiply, exp, "
                  "bunnell (two passes, Bunnell 2005)")
      ->capture_default_str();
  cmd->add_option("--kernel", o->kernel,
                  "Cell coverage: union (sub-directions that saturate), subcells (5x5 sub-caps), "
                  "cap (one cap per cell), adaptive")
      ->capture_default_str();
  cmd->add_option("--solid-angle", o->solidAngle,
                  "An occluding disk's solid angle: disk (derived, kernel.h) or bunnell (Bunnell "
                  "2005's form factor)")
      ->capture_default_str();
  cmd->add_option("--near-field", o->nearField,
                  "off, or exact: occluders within --near-radii of their disk radius measured from "
                  "their mesh triangles "
                  "(cpu and gpu)")
      ->capture_default_str();
  cmd->add_option("--near-radii", o->nearRadii,
                  "Reach of --near-field exact, in occluder disk radii")
      ->capture_default_str();
  cmd->add_option("--backend", o->backend,
                  "cpu (disk tree), gpu (the per-frame OpenGL compute pipeline: deform, disks, "
                  "refit, occlusion, shade), "
                  "brute (every disk), reference (Embree rays)")
      ->capture_default_str();
  cmd->add_option("--rays", o->rays, "Reference: rays per direction cell (and per light)")
      ->capture_default_str();
  cmd->add_option("--mode", o->mode,
                  "Shading: none, ao, aniso (reference: use --backend reference)")
      ->capture_default_str();
  cmd->add_option("--albedo", o->albedo, "Lambertian albedo")->capture_default_str();
  cmd->add_option("-o,--out", o->out, "Output JSON")->required();
  cmd->add_option("--quality", o->quality,
                  "Auto quality: the cheapest --lod and --dirs whose AO is within this error (e.g. "
                  "2%) of the exact "
                  "tree, measured on a subsample of this mesh's vertices");
  cmd->callback([o, cmd, &action] {
    o->lodOrDirsGiven = cmd->count("--lod") > 0 || cmd->count("--dirs") > 0;
    action = [o] { return runOcclusion(*o); };
  });
}

}  // namespace envlight::cli
