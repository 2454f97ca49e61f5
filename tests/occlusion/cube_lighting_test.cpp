// The paper's lighting path: the directions lit from a radiance cube (shading.h's
// cellRadianceCubemap) instead of the SH. On the CPU against the SH path (known answers:
// exact for constant light, converging as O(h^2) with the texel size h), and on the GPU
// (a seamless cube sampler on llvmpipe) against the CPU.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "envlight/gl/context.h"
#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/occlusion/shading.h"
#include "envlight/sh/basis.h"
#include "tests/occlusion/frame_reference.h"

namespace envlight {
namespace {

sh::LightingModel skyModel(int order) {
  sh::LightingModel model;
  model.residual = sh::ShRgb(order);
  model.residual.coeffs[0] = {2.0, 1.8, 1.6};
  if (order >= 2) {
    model.residual.coeffs[sh::index(1, 0)] = {1.0, 1.0, 1.3};
    model.residual.coeffs[sh::index(1, 1)] = {-0.3, -0.1, 0.0};
    model.residual.coeffs[sh::index(2, -2)] = {0.15, 0.1, 0.05};
    model.residual.coeffs[sh::index(2, 1)] = {-0.1, 0.05, 0.1};
  }
  if (order >= 4) {
    model.residual.coeffs[sh::index(3, -3)] = {0.05, 0.04, 0.03};
    model.residual.coeffs[sh::index(4, 2)] = {0.06, -0.02, 0.05};
  }
  return model;
}

// One frame of occlusion on the sphere-on-plane scene, then both lighting paths on it.
struct Shaded {
  std::vector<glm::vec3> sh, cube;
};

float worstRelative(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(a[i][c] - b[i][c]) / std::max(std::abs(b[i][c]), 1e-3f));
  return worst;
}

Shaded shadeBoth(const sh::LightingModel& model, int cubeSize) {
  const Mesh mesh = test::sphereOnPlane();
  const test::CpuFrame frame = test::cpuFrame(mesh, 0.0);
  const HemisphereDirections dirs = makeHemisphereDirections(16);
  const OcclusionResult occ = computeOcclusion(frame.disks, frame.tree, dirs, OcclusionOptions{});
  const Cubemap cube = cellRadianceCubemap(model, dirs.count, cubeSize);
  ShadingInput input{&model, 0.8f, ShadingMode::Aniso};
  Shaded out;
  out.sh = shadeReceivers(input, frame.disks.position, frame.disks.normal, dirs, occ.visibility,
                          occ.ao, {});
  input.radianceCube = &cube;
  out.cube = shadeReceivers(input, frame.disks.position, frame.disks.normal, dirs, occ.visibility,
                            occ.ao, {});
  return out;
}

TEST(CubeLighting, ConstantLightIsTheSameOnBothPaths) {
  const Shaded s = shadeBoth(skyModel(0), 4);  // even a 4 x 4 cube holds a constant exactly
  EXPECT_LE(worstRelative(s.cube, s.sh), 1e-6f);
}

TEST(CubeLighting, TheCubePathConvergesToTheShPathAsTexelsShrink) {
  // Bilinear interpolation of a smooth function errs by O(h^2) once texels are small
  // against the lighting's finest lobe (order 4: ~45 degrees; an 8-texel face has 11
  // degree texels, not yet there). From 16 to 64 texels, h / 4: the difference should
  // fall about 16 times; at least 8 times.
  const sh::LightingModel model = skyModel(4);
  std::vector<float> d;
  for (int size : {8, 16, 32, 64}) {
    const Shaded s = shadeBoth(model, size);
    d.push_back(worstRelative(s.cube, s.sh));
    std::printf("cube %d: worst relative difference to the SH path %.2e\n", size, double(d.back()));
  }
  for (std::size_t i = 1; i < d.size(); ++i)
    EXPECT_LT(d[i], d[i - 1]) << "finer cubes must be closer";
  EXPECT_LE(d[3], d[1] / 8.0f) << "16 -> 64 texels";
  EXPECT_LE(d[3], 1e-3f) << "a 64 x 64 cube";
}

TEST(CubeLighting, TheGpuCubePathEqualsTheCpu) {
  auto context = gl::createHeadlessContext();
  const sh::LightingModel model = skyModel(4);
  for (const Mesh& mesh : {test::sphereOnPlane(), test::smallTwistingTorus()}) {
    GpuFrameOptions options;
    options.directions = 9;
    options.lighting = &model;
    const Cubemap cube = cellRadianceCubemap(model, 9, 16);
    options.radianceCube = &cube;
    GpuFramePipeline pipeline(mesh, options);
    pipeline.runFrame(0.4, test::frontCamera(), 1, 1, false);
    const DiskSet disks = pipeline.readDisks();
    const HemisphereDirections dirs = makeHemisphereDirections(options.directions);
    const ShadingInput input{&model, options.albedo, ShadingMode::Aniso, &cube};
    const std::vector<glm::vec3> cpu =
        shadeReceivers(input, disks.position, disks.normal, dirs, pipeline.readVisibility(),
                       pipeline.readAo(), {});
    // The GPU's bilinear weights are fixed point (8 bits on llvmpipe): a fraction of a
    // texel-to-texel step, small for a smooth cube, within the pipeline's 1e-3.
    EXPECT_LE(worstRelative(pipeline.readDiskRadiance(), cpu), 1e-3f) << mesh.name;
  }
}

}  // namespace
}  // namespace envlight
