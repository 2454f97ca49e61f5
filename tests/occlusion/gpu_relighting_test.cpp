// GpuFramePipeline's lighting on a live pipeline (setLighting, setShading, reshade)
// against a pipeline built with the new lighting from the start, on llvmpipe (never
// skipped); the dispatch counters witness which passes ran.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "envlight/core/error.h"
#include "envlight/gl/context.h"
#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/occlusion/shading.h"
#include "tests/occlusion/frame_reference.h"
#include "tests/occlusion/gpu_lighting_models.h"

namespace envlight {
namespace {

// The bound. Both pipelines shade the same visibility with the same inputs, so
// the answer is in fact bit for bit; the bound allows a driver that reorders float sums.
constexpr float kTolerance = 1e-5f;
constexpr double kTime = 2.0 / 30.0;  // keyframe 2 of the twisting torus
constexpr int kViewport = 48;         // culling's depth buffer

float worstRelative(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  float mean = 0.0f;
  for (const glm::vec3& x : b) mean += (x.r + x.g + x.b) / float(3 * b.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      worst =
          std::max(worst, std::abs(a[i][c] - b[i][c]) / std::max(std::abs(b[i][c]), 1e-3f * mean));
    }
  return worst;
}

float worstAbsolute(const std::vector<float>& a, const std::vector<float>& b) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < b.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

// Per light, the visibility of the last frame's receivers (all disks, or the culled list):
// the others' are not shaded and not kept current.
std::vector<std::vector<float>> receiverLightVisibility(const GpuFramePipeline& p, bool cull) {
  std::vector<std::vector<float>> all = p.readLightVisibility(), out(all.size());
  const std::vector<std::uint32_t> visible = p.readVisibleDisks();
  for (std::size_t l = 0; l < all.size(); ++l) {
    if (!cull) out[l] = all[l];
    for (std::uint32_t d : visible) out[l].push_back(all[l][d]);
  }
  return out;
}

struct Case {
  bool cull = false;
  CombineMode combine = CombineMode::Multiplicative;
};

GpuFrameOptions optionsFor(const Case& c, const sh::LightingModel* lighting) {
  GpuFrameOptions options;
  options.directions = 9;
  options.occlusion.combine = c.combine;
  options.occlusion.kernel = test::kernelFor(c.combine);
  options.lighting = lighting;
  return options;
}

// `pipeline` relit to `next` (with `cube`, `mode`, `albedo`) against a pipeline built
// with them, same frame and camera: radiance and every receiver's light visibility.
void expectEqualsFresh(GpuFramePipeline& pipeline, const Mesh& mesh, const Case& c,
                       const sh::LightingModel& next, const Cubemap* cube, ShadingMode mode,
                       float albedo, const std::string& what) {
  GpuFrameOptions options = optionsFor(c, &next);
  options.radianceCube = cube;
  options.mode = mode;
  options.albedo = albedo;
  GpuFramePipeline fresh(mesh, options);
  fresh.runFrame(kTime, test::frontCamera(), kViewport, kViewport, c.cull);
  ASSERT_EQ(pipeline.readVisibleDisks(), fresh.readVisibleDisks()) << what;
  EXPECT_LE(worstRelative(pipeline.readVertexRadiance(), fresh.readVertexRadiance()), kTolerance)
      << what;
  const auto lights = receiverLightVisibility(pipeline, c.cull),
             freshLights = receiverLightVisibility(fresh, c.cull);
  ASSERT_EQ(lights.size(), freshLights.size()) << what;
  for (std::size_t l = 0; l < lights.size(); ++l) {
    EXPECT_LE(worstAbsolute(lights[l], freshLights[l]), kTolerance) << what << " light " << l;
  }
  EXPECT_EQ(pipeline.readVisibility(), fresh.readVisibility()) << what;  // the cells were kept
}

// The lights of skyWithLights() in other colours and intensities, and another sky.
sh::LightingModel recoloured(sh::LightingModel m) {
  for (glm::dvec3& c : m.residual.coeffs) c = glm::dvec3(c.z, 0.5 * c.x, 1.5 * c.y);
  for (sh::Light& l : m.lights) {
    l.color = {0.2, 0.9, 0.4};
    l.intensity *= 2.5;
  }
  return m;
}

TEST(GpuRelighting, NewColoursSkyAlbedoAndModeReshadeWithoutOcclusion) {
  auto context = gl::createHeadlessContext();
  const sh::LightingModel before = test::skyWithLights(), after = recoloured(before);
  for (const Mesh& mesh : {test::sphereOnPlane(), test::smallTwistingTorus()}) {
    for (const Case c : {Case{false}, Case{true, CombineMode::Sides}}) {
      const std::string what = mesh.name + (c.cull ? " culled" : "");
      GpuFrameOptions options = optionsFor(c, &before);
      GpuFramePipeline pipeline(mesh, options);
      pipeline.runFrame(kTime, test::frontCamera(), kViewport, kViewport, c.cull);
      const std::vector<glm::vec3> old = pipeline.readVertexRadiance();
      const std::uint64_t passes = pipeline.occlusionDispatches(),
                          queries = pipeline.lightQueryDispatches();
      EXPECT_GT(passes, 0u);
      pipeline.setLighting(&after, nullptr);
      pipeline.setShading(ShadingMode::Ao, 0.5f);
      pipeline.reshade();
      EXPECT_EQ(pipeline.occlusionDispatches(), passes) << what;
      EXPECT_EQ(pipeline.lightQueryDispatches(), queries) << what;  // no light moved
      EXPECT_EQ(pipeline.timings().gpu.occlusion, 0.0) << what;     // the pass did not run
      EXPECT_GT(worstRelative(pipeline.readVertexRadiance(), old), 0.1f) << what;  // it did change
      expectEqualsFresh(pipeline, mesh, c, after, nullptr, ShadingMode::Ao, 0.5f, what);
    }
  }
}

TEST(GpuRelighting, MovedLightsRequeryOnlyTheirCones) {
  auto context = gl::createHeadlessContext();
  const sh::LightingModel before = test::skyWithLights();
  sh::LightingModel after = before;
  after.lights[1].direction = glm::normalize(glm::dvec3(1.0, 0.4, -0.3));  // the sun, low
  after.lights[3].position = {1.5, 0.6, 0.0};  // the point light, near the plane
  after.lights[4].intensity = 5.0;             // the spot: brightness only
  for (const Mesh& mesh : {test::sphereOnPlane(), test::smallTwistingTorus()}) {
    for (const Case c :
         {Case{false}, Case{true, CombineMode::Bunnell}, Case{false, CombineMode::Sides}}) {
      const std::string what =
          mesh.name + (c.cull ? " culled" : "") + " combine " + std::to_string(int(c.combine));
      GpuFramePipeline pipeline(mesh, optionsFor(c, &before));
      pipeline.runFrame(kTime, test::frontCamera(), kViewport, kViewport, c.cull);
      const std::vector<std::vector<float>> old = pipeline.readLightVisibility();
      const std::uint64_t passes = pipeline.occlusionDispatches(),
                          queries = pipeline.lightQueryDispatches();
      pipeline.setLighting(&after, nullptr);
      pipeline.reshade();
      EXPECT_EQ(pipeline.occlusionDispatches(), passes) << what;
      EXPECT_GT(pipeline.lightQueryDispatches(), queries) << what;
      const std::vector<std::vector<float>> now = pipeline.readLightVisibility();
      // The lights that kept their cone were not re-queried (not even rewritten); the moved
      // ones' visibility changed.
      for (std::size_t l : {0u, 2u, 4u}) EXPECT_EQ(now[l], old[l]) << what << " light " << l;
      for (std::size_t l : {1u, 3u})
        EXPECT_GT(worstAbsolute(now[l], old[l]), 0.05f) << what << " light " << l;
      expectEqualsFresh(pipeline, mesh, c, after, nullptr, ShadingMode::Aniso, 0.8f, what);
    }
  }
}

TEST(GpuRelighting, AddingALightAndARadianceCubeEqualsAFreshPipeline) {
  auto context = gl::createHeadlessContext();
  const sh::LightingModel before = test::sky();  // no lights: their buffers grow
  const sh::LightingModel after = test::skyWithLights();
  const Cubemap cube = cellRadianceCubemap(after, 9, 16);
  const Mesh mesh = test::smallTwistingTorus();
  for (const Case c : {Case{false}, Case{true}}) {
    GpuFramePipeline pipeline(mesh, optionsFor(c, &before));
    pipeline.runFrame(kTime, test::frontCamera(), kViewport, kViewport, c.cull);
    pipeline.setLighting(&after, &cube);
    pipeline.reshade();
    expectEqualsFresh(pipeline, mesh, c, after, &cube, ShadingMode::Aniso, 0.8f,
                      c.cull ? "culled" : "all");
    // And back: fewer lights, no cube.
    pipeline.setLighting(&before, nullptr);
    pipeline.reshade();
    expectEqualsFresh(pipeline, mesh, c, before, nullptr, ShadingMode::Aniso, 0.8f,
                      c.cull ? "culled, back" : "back");
  }
}

TEST(GpuRelighting, RefusesWhatItCannotDoAndKeepsTheOldLighting) {
  auto context = gl::createHeadlessContext();
  const sh::LightingModel model = test::skyWithLights();
  GpuFramePipeline pipeline(test::sphereOnPlane(), optionsFor(Case{}, &model));
  EXPECT_THROW(pipeline.reshade(), Error);  // no frame yet
  pipeline.runFrame(kTime, test::frontCamera(), kViewport, kViewport, false);
  const std::vector<glm::vec3> radiance = pipeline.readVertexRadiance();
  sh::LightingModel hemisphere = model;
  hemisphere.lights.emplace_back();
  hemisphere.lights.back().type = sh::LightType::Hemisphere;
  try {
    pipeline.setLighting(&hemisphere, nullptr);
    FAIL() << "expected Error(Usage)";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
  }
  pipeline.reshade();
  EXPECT_EQ(pipeline.readVertexRadiance(), radiance);
}

}  // namespace
}  // namespace envlight
