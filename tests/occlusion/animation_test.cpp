// Keyframe interpolation: the CPU reference's known answers, and the GPU deform pass
// equal to it.
#include "envlight/occlusion/animation.h"

#include <gtest/gtest.h>

#include "envlight/gl/context.h"
#include "envlight/occlusion/gpu_frame_pipeline.h"
#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/scenes.h"
#include "tests/occlusion/frame_reference.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

Mesh twoFrames() {
  Mesh m = makePlane(1, 2.0f);
  m.keyframes = {m.positions, m.positions};
  for (glm::vec3& p : m.keyframes[1]) p += glm::vec3(0.0f, 4.0f, 0.0f);
  m.framesPerSecond = 2.0;
  return m;
}

TEST(Animation, InterpolatesConsecutiveKeyframesAndLoops) {
  const Mesh m = twoFrames();
  EXPECT_FLOAT_EQ(interpolatePose(m, 0.0)[0].y, 0.0f);
  EXPECT_FLOAT_EQ(interpolatePose(m, 0.125)[0].y, 1.0f);  // frame 0.25
  EXPECT_FLOAT_EQ(interpolatePose(m, 0.5)[0].y, 4.0f);    // frame 1: the second keyframe
  EXPECT_FLOAT_EQ(interpolatePose(m, 0.75)[0].y, 2.0f);   // frame 1.5: back towards the first
  EXPECT_FLOAT_EQ(interpolatePose(m, 1.125)[0].y, 1.0f);  // one loop later
  EXPECT_FLOAT_EQ(interpolatePose(m, -0.375)[0].y,
                  3.0f);  // frame -0.75 = 1.25: negative times wrap too
  const PosePhase p = posePhase(m, 0.75);
  EXPECT_EQ(p.first, 1u);
  EXPECT_EQ(p.second, 0u);
  EXPECT_FLOAT_EQ(p.t, 0.5f);
}

TEST(Animation, StaticMeshesAndZeroFrameRatesStayAtRest) {
  const Mesh still = makeTorus(8, 6);
  EXPECT_EQ(interpolatePose(still, 3.7), still.positions);
  Mesh m = twoFrames();
  m.framesPerSecond = 0.0;
  EXPECT_EQ(interpolatePose(m, 3.7), m.keyframes[0]);
}

TEST(Animation, TheGpuDeformPassEqualsTheCpu) {
  auto context = gl::createHeadlessContext();
  const Mesh meshes[] = {makeTwistingTorus(), loadMesh(test::sourcePath("meshes/sydney.md2"))};
  for (const Mesh& mesh : meshes) {
    GpuFrameOptions options;
    options.geometryOnly = true;
    GpuFramePipeline pipeline(mesh, options);
    for (double t : {0.0, 0.37, 1.234, 7.9}) {
      pipeline.runFrame(t, test::frontCamera(), 1, 1, false);
      const std::vector<glm::vec3> gpu = pipeline.readPositions(), cpu = interpolatePose(mesh, t);
      ASSERT_EQ(gpu.size(), cpu.size());
      for (std::size_t v = 0; v < cpu.size(); ++v) {
        for (int c = 0; c < 3; ++c) {
          ASSERT_NEAR(gpu[v][c], cpu[v][c], 1e-6f * (1.0f + std::abs(cpu[v][c])))
              << mesh.name << " t " << t << " v " << v;
        }
      }
    }
  }
}

}  // namespace
}  // namespace envlight
