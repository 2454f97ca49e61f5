// `envlight render`: a headless render of a mesh under an environment and lights, with
// anisotropic occlusion, to PNG (display-referred through OCIO) or EXR (scene-linear);
// one frame, or a sequence of an animated mesh with per-frame timings (--stats).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "commands.h"
#include "environment_input.h"
#include "envlight/color/color_config.h"
#include "envlight/core/data_paths.h"
#include "envlight/core/error.h"
#include "envlight/core/latlong.h"
#include "envlight/core/stopwatch.h"
#include "envlight/gl/context.h"
#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/auto_quality.h"
#include "envlight/occlusion/ground.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/viewer/camera.h"
#include "envlight/viewer/scene_renderer.h"
#include "envlight/viewer/software_gl.h"
#include "gl_options.h"
#include "lighting_input.h"
#include "mesh_input.h"
#include "render_frames.h"
#include "render_output.h"

namespace envlight::cli {

namespace {

struct RenderOptions {
  std::string mesh, scene, shFile, lights, exr;
  std::string env = bundledPath("envmaps/studio.exr");
  std::string out = "render.png";
  std::string size = "960x540";
  std::string mode = "aniso";
  std::string backend = "auto";
  std::string camera;
  std::string display, view, look, quality;
  std::string lightingPath = "sh";
  std::string envRotate;  // A[:B] degrees: a lighting turntable over the frames
  int cubeSize = 32;
  float exposure = 0.0f, gamma = 1.0f, albedo = 0.8f, lod = OcclusionOptions{}.lod;
  int dirs = 16, frame = 0, frames = 1, rays = 64;
  bool stats = false, cull = false, lodGiven = false, dirsGiven = false, exposureGiven = false,
       ground = false;
};

// "AZIMUTH,ELEVATION[,FOV]" in degrees about the mesh's bounding sphere.
viewer::Camera parseCamera(const std::string& text, const Bounds& bounds) {
  if (text.empty()) return viewer::Camera::framing(bounds);
  std::vector<float> v;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    char* end = nullptr;
    const float x = std::strtof(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(x) || v.size() == 3) {
      throwUsageError("--camera", "'" + text + "' is not AZIMUTH,ELEVATION[,FOV] in degrees");
    }
    v.push_back(x);
    if (comma == text.size()) break;
    start = comma + 1;
  }
  if (v.size() < 2)
    throwUsageError("--camera", "'" + text + "' is not AZIMUTH,ELEVATION[,FOV] in degrees");
  if (v.size() == 2) v.push_back(40.0f);
  if (std::abs(v[1]) > 89.9f)
    throwUsageError("--camera", "elevation must be within +-89.9 degrees");
  if (!(v[2] >= 1.0f && v[2] <= 170.0f))
    throwUsageError("--camera", "field of view must be 1..170 degrees");
  return viewer::Camera::framing(bounds, v[0], v[1], v[2]);
}

// The background: the environment map itself, or, with only sh.json, its radiance.
// `map`: the one loadLighting read, if it read one.
ImageRGB backgroundImage(const RenderOptions& o, const sh::LightingModel& lighting, ImageRGB map) {
  if (!map.pixels.empty()) return map;
  if (!o.env.empty()) return std::move(loadEnvironment(o.env).image);
  ImageRGB image(256, 128);
  for (int j = 0; j < 128; ++j) {
    for (int i = 0; i < 256; ++i) {
      image.at(i, j) = glm::vec3(glm::max(
          lighting.radiance(latlong::pixelCentreDirection(i, j, 256, 128)), glm::dvec3(0.0)));
    }
  }
  return image;
}

MeshShadingOptions shadingOptions(const RenderOptions& o) {
  if (!(o.albedo >= 0.0f && o.albedo <= 1.0f)) throwUsageError("--albedo", "must be in [0, 1]");
  if (!(o.lod >= 0.0f && o.lod <= 4.0f)) throwUsageError("--lod", "must be in [0, 4]");
  if (o.rays < 1 || o.rays > 65536) throwUsageError("--rays", "must be 1..65536");
  MeshShadingOptions s;
  const bool reference = o.mode == "reference";
  s.mode = reference ? ShadingMode::Aniso : parseShadingMode(o.mode);
  if (reference)
    s.backend = OcclusionBackend::Reference;
  else if (o.backend == "gpu")
    s.backend = OcclusionBackend::Gpu;
  else if (o.backend == "cpu" || o.backend == "auto")
    s.backend = OcclusionBackend::Cpu;  // auto: decided with the context
  else
    throwUsageError("--backend", "unknown backend '" + o.backend + "' (auto, gpu, cpu)");
  s.directions = o.dirs;
  s.albedo = o.albedo;
  s.occlusion.lod = o.lod;
  s.rays = o.rays;
  makeHemisphereDirections(o.dirs);  // validates --dirs before any work
  if (o.lightingPath != "sh" && o.lightingPath != "cube") {
    throwUsageError("--lighting", "unknown lighting path '" + o.lightingPath + "' (sh, cube)");
  }
  if (o.cubeSize < 2 || o.cubeSize > 1024) throwUsageError("--cube-size", "must be 2..1024 texels");
  return s;
}

int runRender(const RenderOptions& o) {
  const Stopwatch total;
  int width = 0, height = 0;
  parseSize(o.size, "--size", width, height);
  const RenderFormat format = renderFormatFor(o.out);
  if (!o.quality.empty() && (o.lodGiven || o.dirsGiven)) {
    throwUsageError("--quality", "chooses --lod and --dirs itself; give one or the other");
  }
  if (o.frames < 1 || o.frames > 100000) throwUsageError("--frames", "must be 1..100000");
  if (o.frames > 1 && !isFramePattern(o.out) && !o.stats) {
    throwUsageError("--frames",
                    "needs a sequence name with '#' in --out (e.g. frame.####.png) or --stats");
  }
  std::optional<EnvRotation> envRotation;
  if (!o.envRotate.empty()) envRotation = parseEnvRotation(o.envRotate);
  const color::ColorConfig colorConfig = color::ColorConfig::fromEnvironment();
  color::ViewSettings view = colorConfig.resolve({.display = o.display,
                                                  .view = o.view,
                                                  .look = o.look,
                                                  .exposureEv = o.exposure,
                                                  .gamma = o.gamma});
  MeshShadingOptions shading = shadingOptions(o);

  MeshInput input = loadMeshInput(o.mesh, o.scene, o.frame, bundledPath("meshes/bunny.obj"));
  // The camera frames the mesh, not its ground.
  const viewer::Camera camera = parseCamera(o.camera, computeBounds(input.positions()));
  const std::size_t meshTriangles = input.mesh.triangleCount();  // withGround appends after them
  if (o.ground) {
    input.mesh = withGround(input.mesh);
    input.pose = poseAtFrame(input.mesh, std::size_t(input.frame));
  }
  const Mesh& mesh = input.mesh;

  // Lighting: sh.json when given (the environment is then only the background), else the
  // environment baked on the spot.
  sh::LightingModel lighting;
  std::vector<std::string> notes;
  const Stopwatch lightTime;
  const std::string& shFile = o.shFile;  // loadLighting takes a bake's folder too
  // "Model no more than the scene needs": the map is lit by the bake's rule, within the
  // --quality tolerance when one is given (then the occlusion's is chosen below too).
  const double tolerance =
      o.quality.empty() ? LightingRequest{}.tolerance : parseQualityTolerance(o.quality);
  LightingRequest request{shFile.empty() ? o.env : "", shFile, ""};
  request.tolerance = tolerance;
  // The environment's own lights (extracted, or in sh.json) first, then --lights: a
  // turntable turns the first kind only.
  ImageRGB envMap;
  loadLighting(request, lighting, notes, nullptr, &envMap);
  if (envRotation) envRotation->turnedLights = lighting.lights.size();
  std::size_t fileLights = 0;  // the last lights of the model, whatever the quality adds
  if (!o.lights.empty()) {
    sh::LightingModel analytic;
    loadLighting({"", "", o.lights}, analytic, notes, &fileLights);
    lighting.lights.insert(lighting.lights.end(), analytic.lights.begin(), analytic.lights.end());
  }
  const ImageRGB background = backgroundImage(o, lighting, std::move(envMap));
  int shadeEvery = 1;  // the auto quality's update interval for an animation
  if (!o.quality.empty()) {
    // The cheapest LOD threshold and directions that meet the tolerance on this mesh.
    OcclusionQualityOptions qo;
    qo.tree = shading.tree;
    qo.combine = shading.occlusion.combine;
    const OcclusionQualityChoice q = chooseOcclusionQuality(mesh, input.positions(), tolerance, qo);
    applyQuality(q, shading);
    std::cerr << "envlight: quality " << o.quality << ": occlusion " << describe(q) << "\n";
    if (mesh.animated() && o.frames > 1) {
      const UpdateIntervalChoice every = chooseUpdateInterval(mesh, tolerance, q, qo);
      shadeEvery = every.every;
      std::cerr << "envlight: quality " << o.quality << ": updates " << describe(every) << "\n";
    }
  }
  // The paper's lighting path: the directions lit from a radiance cube, not the SH.
  Cubemap radianceCube;
  if (o.lightingPath == "cube") {
    if (envRotation)
      throwUsageError("--env-rotate", "the radiance cube does not turn yet: use --lighting sh");
    radianceCube = cellRadianceCubemap(lighting, shading.directions, o.cubeSize);
    shading.radianceCube = &radianceCube;
  }
  const double lightMs = lightTime.milliseconds();
  for (const std::string& note : notes) std::cerr << "envlight: note: " << note << "\n";

  auto context = gl::createHeadlessContext(glOptions());
  if (o.backend == "auto" && o.mode != "reference") {
    // On software GL (llvmpipe) the CPU tree is much faster than the same traversal as a
    // compute shader (docs/results.md, "Speed against accuracy"); on a hardware GPU the
    // per-frame GPU pipeline runs.
    shading.backend = viewer::isSoftwareRenderer(context->info().renderer) ? OcclusionBackend::Cpu
                                                                           : OcclusionBackend::Gpu;
  }
  viewer::SceneRenderer renderer;
  renderer.setMesh(input.positions(), mesh.triangles);
  renderer.setEnvironment(background);

  const std::size_t keyframes = frameCount(mesh);
  const bool onPipeline = shading.backend == OcclusionBackend::Gpu;
  if (onPipeline) requireGpuShadable(o.lights, lighting.lights, fileLights);
  if (shadeEvery > 1 && onPipeline) {
    std::cerr << "envlight: note: the GPU pipeline shades every frame; the update interval applies "
                 "to --backend cpu\n";
    shadeEvery = 1;
  }
  const FrameLoop loop{{o.frame, o.frames, o.out, o.exr, o.cull, o.stats, shadeEvery, envRotation,
                        !o.exposureGiven, meshTriangles},
                       mesh,
                       keyframes,
                       width,
                       height,
                       camera,
                       colorConfig,
                       view,
                       renderer};
  const LoopReport report =
      onPipeline ? renderOnGpu(loop, lighting, shading) : renderOnCpu(loop, lighting, shading);
  if (o.frames == 1) {
    std::printf(
        "wrote %s (%dx%d, %s) from %s (%zu vertices, %zu triangles)\n", o.out.c_str(), width,
        height,
        format == RenderFormat::Png ? (view.display + " / " + view.view).c_str() : "scene-linear",
        input.name.c_str(), mesh.vertexCount(), mesh.triangleCount());
    if (!o.exr.empty()) std::printf("wrote %s (scene-linear, half float)\n", o.exr.c_str());
  } else {
    std::printf("wrote %s%s from %s (%zu vertices)\n",
                isFramePattern(o.out) ? "the sequence " : "the last frame to ", o.out.c_str(),
                input.name.c_str(), mesh.vertexCount());
  }
  std::printf(
      "shading: %s on the %s, %d directions, %zu disks, %zu analytic lights, albedo %.2f; mean AO "
      "%.3f\n",
      o.mode.c_str(), onPipeline ? "GPU" : "CPU", o.dirs, report.disks, lighting.lights.size(),
      o.albedo, report.meanAo);
  if (o.stats) {
    std::printf("stats: %d frame(s) in %.1f ms: %.1f frames/s on %s\n", o.frames, report.loopMs,
                1000.0 * o.frames / std::max(report.loopMs, 1e-9),
                context->info().renderer.c_str());
    for (const std::string& line : report.statLines) std::printf("  %s\n", line.c_str());
  }
  std::printf("time: %.1f ms total (lighting %.1f ms)\n", total.milliseconds(), lightMs);
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a mesh with anisotropic occlusion, headless, to PNG or EXR");
  auto* mesh = cmd->add_option("--mesh", options->mesh,
                               "Mesh file (OBJ, PLY, glTF, FBX, MD2); default: bundled bunny");
  auto* scene = cmd->add_option(
      "--scene", options->scene,
      "Built-in scene: torus, shapes, room, twisting-torus, bending-tube (skinned)");
  mesh->excludes(scene);
  cmd->add_option("--env", options->env,
                  "Environment map: the lighting (baked on the spot) and the background")
      ->capture_default_str();
  cmd->add_option("--sh", options->shFile,
                  "A bake's output folder or its sh.json: the lighting (--env is then only "
                  "the background)");
  cmd->add_option("--lights", options->lights, "Analytic lights (lights.json)");
  cmd->add_option("--mode", options->mode, "Shading: none, ao, aniso, reference (Embree rays)")
      ->capture_default_str();
  cmd->add_option("--backend", options->backend,
                  "Disk-tree occlusion on: gpu (the per-frame compute pipeline), cpu, or auto (cpu "
                  "on software GL)")
      ->capture_default_str();
  auto* dirs = cmd->add_option("--dirs", options->dirs, "Hemisphere directions (a square: 4..64)")
                   ->capture_default_str();
  auto* lod = cmd->add_option("--lod", options->lod, "LOD threshold of the disk tree (0 = exact)")
                  ->capture_default_str();
  cmd->add_option("--quality", options->quality,
                  "Tolerance (e.g. 2%): the cheapest SH order, lights, LOD and directions that "
                  "meet it, reported");
  cmd->add_option("--lighting", options->lightingPath,
                  "Light the aniso directions from: sh (the coefficients) or cube (a "
                  "cell-prefiltered radiance "
                  "cubemap, the paper's way)")
      ->capture_default_str();
  cmd->add_option("--cube-size", options->cubeSize, "Face size of the --lighting cube, in texels")
      ->capture_default_str();
  cmd->add_option("--rays", options->rays, "Rays per direction cell and light for --mode reference")
      ->capture_default_str();
  cmd->add_option("-o,--out", options->out,
                  "Output: .png (display-referred through OCIO) or .exr (scene-linear); "
                  "'#'s number a sequence")
      ->capture_default_str();
  cmd->add_option("--exr", options->exr, "Also write the scene-linear image as EXR");
  cmd->add_option("--size", options->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--camera", options->camera,
                  "AZIMUTH,ELEVATION[,FOV] in degrees, framing the mesh (default 30,20,40)");
  cmd->add_option("--display", options->display, "OCIO display (default: the config's)");
  cmd->add_option("--view", options->view,
                  "OCIO view, e.g. 'Standard (sRGB)', 'ACES 1.0 SDR-video', 'Raw'");
  cmd->add_option("--look", options->look, "OCIO look");
  auto* exposure = cmd->add_option(
      "--exposure", options->exposure,
      "Exposure in EV (before the view); default: the lit mesh's log-average luminance at "
      "mid-grey (0.18)");
  cmd->add_flag("--ground", options->ground,
                "A ground under the mesh that catches its shadows (and occludes it)");
  cmd->add_option("--env-rotate", options->envRotate,
                  "A or A:B degrees about +Y: the environment turned (with --frames N, from A "
                  "towards B: frame k at "
                  "A + (B - A) k / N); a static mesh's occlusion is computed once");
  cmd->add_option("--gamma", options->gamma, "Display gamma (after the view)")
      ->capture_default_str();
  cmd->add_option("--albedo", options->albedo, "Lambertian albedo in [0, 1]")
      ->capture_default_str();
  cmd->add_option("--frame", options->frame,
                  "Keyframe of an animated mesh (the first, with --frames)")
      ->capture_default_str();
  cmd->add_option("--frames", options->frames,
                  "Render this many frames (an animated mesh's keyframes in turn)")
      ->capture_default_str();
  cmd->add_flag("--cull", options->cull,
                "Image-space culling (GPU): occlusion only for the vertices the camera sees");
  cmd->add_flag("--stats", options->stats,
                "Print per-pass milliseconds, visible vertices and frames per second");
  cmd->callback([options, &action, dirs, lod, exposure] {
    options->exposureGiven = exposure->count() > 0;
    options->dirsGiven = dirs->count() > 0;
    options->lodGiven = lod->count() > 0;
    action = [options] { return runRender(*options); };
  });
}

}  // namespace envlight::cli
