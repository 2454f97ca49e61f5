// envlight-view's rebuilds: each step compares the state asked for with what was built
// and redoes only what changed (mesh, environment model, lighting, pose, shading per
// layer, display transform). inputsGen_ counts the changes that alter shading.
// epoxy before GLFW: epoxy refuses a GL header included ahead of it.
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/common.hpp>

#include "app.h"
#include "envlight/core/error.h"
#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/ground.h"
#include "envlight/viewer/auto_exposure.h"
#include "orbit_camera.h"
#include "scene_source.h"

namespace envlight::view {

bool App::referenceAllowed() const {
  return !mesh_ || !mesh_->animated();
}

std::vector<glm::vec3> App::poseAt(double frame) const {
  // Frames are the mesh's (keyframes, or a skin's clip sampled at framesPerSecond).
  return interpolatePose(*mesh_,
                         mesh_->framesPerSecond > 0.0 ? frame / mesh_->framesPerSecond : 0.0);
}

void App::syncMesh() {
  if (!firstSync_ && state_.meshPath == built_.meshPath && state_.ground == built_.ground) return;
  const Bounds previousBounds = bounds_;
  try {
    auto mesh = std::make_shared<Mesh>(loadSceneMesh(state_.meshPath));
    validateMesh(*mesh, state_.meshPath);
    bounds_ = computeBounds(mesh->positions);  // the camera frames the mesh, not its ground
    const std::size_t ownTriangles = mesh->triangleCount();  // withGround appends after them
    if (state_.ground) *mesh = withGround(*mesh);
    mesh_ = std::move(mesh);
    meshTriangles_ = ownTriangles;
  } catch (const Error&) {
    state_.meshPath = built_.meshPath;  // the window keeps the mesh it has
    state_.ground = built_.ground;
    bounds_ = previousBounds;
    throw;
  }
  for (viewer::SceneRenderer* r : {&primary_, &secondary_})
    r->setMesh(mesh_->positions, mesh_->triangles);
  pose_ = mesh_->positions;
  poseFrame_ = mesh_->animated() ? -1.0 : 0.0;
  inputsFrame_ = -1.0;
  state_.animationFrame = 0.0;
  if (!referenceAllowed()) {
    if (state_.mode == ViewMode::Reference) state_.mode = ViewMode::Aniso;
    if (state_.compare == CompareKind::ErrorMap) state_.compare = CompareKind::Off;
  }
  built_.meshPath = state_.meshPath;
  built_.ground = state_.ground;
  autoExposurePending_ = true;
  main_ = other_ = Layer{};
  glfwSetWindowTitle(context_.window(), ("envlight-view — " + mesh_->name).c_str());
  ++inputsGen_;
  ++staticGen_;
  ++visibilityGen_;
}

void App::takeEnvironment() {
  std::optional<BuiltEnvironment> built;
  try {
    built = envWorker_.take();
  } catch (const Error& e) {
    // The map that failed is not kept: the settings go back to what is built, also in the
    // state frame() falls back to. A script and the first map stop on it; the window says
    // so and keeps its lighting and every other change made meanwhile.
    state_.env = good_.env = built_.env;
    if (!options_.script.empty() || !envModel_) throw;
    noteError(e);
    return;
  }
  if (!built) return;
  for (const std::string& n : built->notes) note("note: " + n);
  if (built->newMap) autoExposurePending_ = true;
  envMap_ = std::move(built->map);
  accuracyRef_ = std::move(built->reference);
  envModel_ = std::move(built->model);
  built_.env = built->settings;
  uploadedBackground_ = Background(-1);
  ++envModelGen_;
}

void App::syncEnvironment() {
  takeEnvironment();
  // A rebuild runs on envWorker_ while the window draws the lighting it has. A request
  // that waits or runs for other settings than these is replaced, or dropped when these
  // are the ones shown (a slider moved and back).
  const bool stale = !envModel_ || state_.env != built_.env;
  if (!stale) {
    if (envWorker_.busy()) envWorker_.cancel();
  } else if (!envWorker_.busy() || envWorker_.requested() != state_.env) {
    EnvironmentRequest request;
    request.settings = state_.env;
    if (envModel_ && state_.env.path == built_.env.path) {  // the map read already
      request.map = envMap_;
      request.reference = accuracyRef_;
    }
    envWorker_.request(std::move(request));
  }
  // Nothing to draw yet (the first map), or a script, whose next line (and the reference
  // it may compute now) sees the lighting it asked for: waited for.
  if (!envModel_ || (!options_.script.empty() && envWorker_.busy())) {
    envWorker_.wait();
    takeEnvironment();
    if (!envModel_) throwRuntimeError(state_.env.path, "the environment was not built");
  }
  // The background texture: the map itself, or the model's SH reconstruction.
  const Background wanted = state_.background == Background::Sh ? Background::Sh : Background::Map;
  if (wanted != uploadedBackground_) {
    const ImageRGB& bg = wanted == Background::Sh ? envModel_->shBackground : *envMap_;
    for (viewer::SceneRenderer* r : {&primary_, &secondary_}) r->setEnvironment(bg);
    uploadedBackground_ = wanted;
  }
  bool lightsChanged = state_.lights.size() != built_.lights.size();
  for (std::size_t i = 0; !lightsChanged && i < state_.lights.size(); ++i) {
    const sh::Light &a = state_.lights[i], &b = built_.lights[i];
    lightsChanged = a.type != b.type || a.color != b.color || a.intensity != b.intensity ||
                    a.direction != b.direction || a.angularRadius != b.angularRadius ||
                    a.positioned != b.positioned || a.position != b.position ||
                    a.radius != b.radius || a.spotAxis != b.spotAxis ||
                    a.coneAngle != b.coneAngle || a.vertices != b.vertices;
  }
  if (lightsChanged || state_.envRotationDegrees != built_.envRotationDegrees ||
      state_.envIntensity != built_.envIntensity || lightingEnvGen_ != envModelGen_) {
    lighting_ =
        lightingFor(*envModel_, state_.envRotationDegrees, state_.envIntensity, state_.lights);
    built_.envRotationDegrees = state_.envRotationDegrees;
    built_.envIntensity = state_.envIntensity;
    built_.lights = state_.lights;
    lightingEnvGen_ = envModelGen_;
    // Lighting only: the kept visibility is re-shaded (relighter.h), never re-traced.
    ++inputsGen_;
    ++lightingGen_;
  }
}

void App::syncPose() {
  if (!mesh_->animated()) return;
  const double n = double(frameCount(*mesh_));
  state_.animationFrame = std::fmod(std::max(state_.animationFrame, 0.0), n);
  if (state_.animationFrame == inputsFrame_) return;
  inputsFrame_ = state_.animationFrame;
  ++inputsGen_;
  ++visibilityGen_;
}

const std::vector<glm::vec3>& App::currentPose() {
  if (!mesh_->animated() || poseFrame_ == state_.animationFrame) return pose_;
  pose_ = poseAt(state_.animationFrame);
  poseFrame_ = state_.animationFrame;
  // A renderer drawing the pipeline's buffers takes the pose when it draws its own again.
  for (viewer::SceneRenderer* r : {&primary_, &secondary_}) {
    if (!r->drawsExternalPositions()) r->setPositions(pose_);
  }
  return pose_;
}

void App::syncQuality() {
  const OcclusionSettings& o = state_.occlusion;
  const AutoQualityKey key{state_.meshPath, o.autoTolerance, o.tree, o.combine};
  if (!(o.autoTolerance > 0.0f)) {
    qualityReport_.clear();
    return;
  }
  if (key != qualityKey_ || qualityReport_.empty()) {
    qualityChoice_ = o;
    const std::optional<OcclusionQualityChoice> choice =
        applyAutoQuality(qualityChoice_, *mesh_, currentPose());
    qualityReport_ = choice ? describe(*choice) : "";
    qualityKey_ = key;
    note("auto quality: " + qualityReport_);
  }
  // The choice holds while auto is on (the sliders are disabled; a script's lod or dirs
  // give way to it too).
  state_.occlusion.lod = qualityChoice_.lod;
  state_.occlusion.directions = qualityChoice_.directions;
}

void App::syncLayer(Layer& layer, viewer::SceneRenderer& renderer, ViewMode mode, bool mainView) {
  const bool pipeline = mainView && state_.occlusion.pipeline && mode != ViewMode::Reference;
  if (pipeline) {
    // The per-frame GPU pipeline: a frame whenever the pose or options change, and, when
    // it culls, whenever the view does; a lighting, mode or albedo change re-shades the
    // live pipeline (setLighting, setShading, reshade: the visibility is kept).
    const bool viewChanged =
        state_.occlusion.culling && (!(layer.camera == state_.camera) ||
                                     layer.width != lastWidth_ || layer.height != lastHeight_);
    // Ao and aniso switch on the live pipeline (setShading); none is built apart.
    const std::uint64_t buildKey = staticGen_ * 2 + (mode == ViewMode::None ? 1u : 0u);
    const ShadeKey lit{buildKey, true, lightingGen_, state_.occlusion.albedo,
                       0};  // sequence: the build
    const bool sameMode =
        layer.mode == mode || (layer.mode != ViewMode::None && mode != ViewMode::None);
    const bool sameFrame = layer.pipeline && sameMode && layer.inputs == visibilityGen_ &&
                           layer.shown && !viewChanged && layer.shaded.sequence == buildKey;
    if (sameFrame && layer.mode == mode && layer.shaded == lit) return;
    const viewer::Camera camera = cameraFor(state_.camera, bounds_);
    const glm::mat4 vp = camera.projection(float(lastWidth_) / float(lastHeight_)) * camera.view();
    const double seconds = mesh_->animated() && mesh_->framesPerSecond > 0
                               ? state_.animationFrame / mesh_->framesPerSecond
                               : 0.0;
    const PipelineRequest request{buildKey, lightingGen_, !sameFrame, seconds,
                                  vp,       lastWidth_,   lastHeight_};
    const ShadeOutput out = engine_.runPipeline(*mesh_, lighting_, mode, state_.occlusion, request);
    // The pipeline's pose and radiance, drawn from its buffers with no read-back.
    renderer.useVertexBuffers(out.positionBuffer, out.radianceBuffer, out.vertexCount);
    if (autoExposurePending_ && state_.display.autoExposure) {
      // Its radiance stays on the GPU: exposed for the unshadowed mesh instead.
      applyAutoExposure(shadeUnshadowed(*mesh_, currentPose(), lighting_, state_.occlusion.albedo),
                        true);
    }
    layer = {mode,        visibilityGen_, lit,  state_.camera, lastWidth_,
             lastHeight_, true,           true, out.stats};
    return;
  }
  if (mode != ViewMode::Reference) {
    syncCpuLayer(layer, renderer, mode, mainView);
    return;
  }
  if (layer.mode == mode && layer.inputs == inputsGen_ && layer.shown && !layer.pipeline) return;
  const std::vector<glm::vec3>& pose = currentPose();
  if (renderer.drawsExternalPositions()) renderer.setPositions(pose);  // back from the pipeline
  // The reference: started in the background; the layer keeps what it showed until the
  // result arrives (a script waits for it: its screenshots must be deterministic).
  engine_.startReference(mesh_, pose, lighting_, state_.occlusion, inputsGen_);
  if (!options_.script.empty() && scriptCursor_ <= options_.script.size()) engine_.waitReference();
  if (const ShadeOutput* out = engine_.reference(inputsGen_)) {
    renderer.setVertexRadiance(out->vertexRadiance);
    layer = {mode, inputsGen_, {}, {}, 0, 0, false, true, out->stats};
  } else if (!layer.shown) {
    // Nothing yet: unshadowed meanwhile, so the mesh is not grey.
    renderer.setVertexRadiance(shadeUnshadowed(*mesh_, pose, lighting_, state_.occlusion.albedo));
    layer = Layer{};
    layer.shown = true;
  }
}

void App::requestVisibility() {
  if (worker_.latestKey() != visibilityGen_) {
    VisibilityRequest request;
    request.key = visibilityGen_;
    request.mesh = mesh_;
    request.pose = currentPose();
    request.options = shadingOptionsFor(ViewMode::Aniso, state_.occlusion);
    request.lights = lighting_.lights;
    if (state_.occlusion.gpu) {
      worker_.runHere(std::move(request));  // the GPU occlusion pass needs this thread's context
    } else {
      request.coarseLod = coarseLodFor(state_.occlusion.lod);
      worker_.request(std::move(request));
    }
  }
  std::shared_ptr<const KeptVisibility> kept = worker_.latest();
  if (kept && kept->mesh == mesh_) relighter_.take(std::move(kept));
  relighter_.poll();  // exact queries of moved lights that arrived
}

void App::applyAutoExposure(const std::vector<glm::vec3>& radiance, bool final) {
  if (!autoExposurePending_ || !state_.display.autoExposure) return;
  state_.display.exposureEv =
      viewer::autoExposureEv(currentPose(), mesh_->triangles, radiance, meshTriangles_);
  if (final) autoExposurePending_ = false;
}

void App::syncCpuLayer(Layer& layer, viewer::SceneRenderer& renderer, ViewMode mode,
                       bool mainView) {
  // Geometry runs in the background (visibility_worker.h): the layer shows the newest
  // visibility published for this mesh, re-shaded here whenever it or the lighting changes.
  const KeptVisibility* kept = relighter_.kept();
  const bool usable = kept && kept->mesh == mesh_;
  const ShadeKey key{usable ? kept->sequence : 0, usable && kept->final, lightingGen_,
                     state_.occlusion.albedo, relighter_.exactGeneration()};
  if (layer.mode == mode && layer.shaded == key && layer.shown && !layer.pipeline) return;
  if (renderer.drawsExternalPositions())
    renderer.setPositions(currentPose());  // back from the pipeline
  const auto start = std::chrono::steady_clock::now();
  ShadeStats stats;
  if (!usable) {
    // Nothing yet for this mesh: unshadowed meanwhile, so the mesh is not grey (and, on
    // load, a first exposure for it).
    const std::vector<glm::vec3> radiance =
        shadeUnshadowed(*mesh_, currentPose(), lighting_, state_.occlusion.albedo);
    if (mainView) applyAutoExposure(radiance, false);
    renderer.setVertexRadiance(radiance);
  } else {
    const ShadingMode shading = mode == ViewMode::None ? ShadingMode::None
                                : mode == ViewMode::Ao ? ShadingMode::Ao
                                                       : ShadingMode::Aniso;
    RelightStats relight;
    const std::vector<glm::vec3> radiance =
        relighter_.shade(lighting_, shading, state_.occlusion.albedo, &relight);
    if (mainView) applyAutoExposure(radiance, kept->final);
    renderer.setVertexRadiance(radiance);
    stats.treeMs = kept->result.treeMs;
    stats.occlusionMs = kept->result.occlusionMs;
    stats.nodesVisited = kept->result.occlusion.nodesVisited;
    stats.receivers = kept->result.disks.size();
    stats.treeNodes = kept->result.treeNodes;
    stats.shadeMs = relight.shadeMs + relight.lightQueryMs;
  }
  stats.totalMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  layer = Layer{};
  layer.mode = mode;
  layer.shaded = key;
  layer.shown = true;
  layer.stats = stats;
}

void App::settle() {
  // Scripts only, and syncEnvironment already waits for a script's lighting.
  worker_.wait();
  engine_.waitReference();
  sync();
  relighter_.waitExact();  // the moved lights' exact queries (started by that sync)
  sync();
}

void App::sync() {
  // As `render --backend auto`: the per-frame GPU pipeline on a hardware GPU.
  if (state_.occlusion.pipelineAuto) state_.occlusion.pipeline = !softwareGl_;
  syncMesh();
  syncEnvironment();
  syncPose();
  syncQuality();
  if (state_.occlusion != built_.occlusion) {
    const OcclusionSettings& a = state_.occlusion;
    const OcclusionSettings& b = built_.occlusion;
    // Albedo only re-shades; rays, culling and the pipeline switch leave the kept
    // visibility as it is.
    if (a.directions != b.directions || a.lod != b.lod || a.combine != b.combine ||
        a.tree != b.tree || a.gpu != b.gpu) {
      ++visibilityGen_;
    }
    // The GPU pipeline is built for all of them but albedo (setShading on the live one).
    OcclusionSettings withoutAlbedo = a;
    withoutAlbedo.albedo = b.albedo;
    if (withoutAlbedo != b) ++staticGen_;
    built_.occlusion = state_.occlusion;
    ++inputsGen_;
  }
  if (!referenceAllowed()) {
    if (state_.mode == ViewMode::Reference)
      throwUsageError("mode", "reference: static meshes only");
    if (state_.compare == CompareKind::ErrorMap ||
        (state_.compare == CompareKind::Split && state_.compareMode == ViewMode::Reference)) {
      throwUsageError("compare", "the reference needs a static mesh");
    }
  }
  if (!state_.occlusion.pipeline) engine_.dropPipeline();
  const auto cpuLayer = [&](ViewMode m, bool mainView) {
    return m != ViewMode::Reference && !(mainView && state_.occlusion.pipeline);
  };
  if (cpuLayer(state_.mode, true) ||
      (state_.compare == CompareKind::Split && cpuLayer(state_.compareMode, false))) {
    requestVisibility();
  }
  syncLayer(main_, primary_, state_.mode, true);
  if (state_.compare == CompareKind::Split)
    syncLayer(other_, secondary_, state_.compareMode, false);
  if (state_.compare == CompareKind::ErrorMap)
    syncLayer(other_, secondary_, ViewMode::Reference, false);
  display_.configure(state_.display);
  firstSync_ = false;
}

}  // namespace envlight::view
