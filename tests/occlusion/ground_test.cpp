// The shadow-catching ground (ground.h): appended to the mesh, it receives occlusion from
// the mesh and occludes it, through the disk tree as through Embree's rays.
#include <gtest/gtest.h>

#include <cmath>

#include "envlight/core/error.h"
#include "envlight/occlusion/ground.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/scenes.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

struct GroundAo {
  double near = 0.0, far = 0.0, sphereBottom = 0.0;
};

// Mean AO of the ground under the sphere (within 0.3 of its radius of the contact point),
// of the ground far from it (beyond 1.6 radii), and of the sphere's lowest vertices.
GroundAo measure(const Mesh& scene, std::size_t sphereVertices, float radius,
                 const MeshShadingResult& r) {
  GroundAo out;
  int nearCount = 0, farCount = 0, bottomCount = 0;
  for (std::size_t v = 0; v < scene.vertexCount(); ++v) {
    const glm::vec3 p = scene.positions[v];
    const double ao = r.occlusion.ao[r.disks.diskOfVertex[v]];
    if (v < sphereVertices) {
      if (p.y < -0.8f * radius) out.sphereBottom += ao, ++bottomCount;
      continue;
    }
    const float d = std::hypot(p.x, p.z);
    if (d < 0.3f * radius) out.near += ao, ++nearCount;
    if (d > 1.6f * radius) out.far += ao, ++farCount;
  }
  out.near /= std::max(nearCount, 1);
  out.far /= std::max(farCount, 1);
  out.sphereBottom /= std::max(bottomCount, 1);
  if (scene.vertexCount() > sphereVertices) {
    EXPECT_GT(nearCount, 0);
    EXPECT_GT(farCount, 0);
  }
  return out;
}

TEST(Ground, CatchesTheMeshsShadowAsTheRaysDo) {
  const float radius = 0.5f;
  const Mesh sphere = makeIcosphere(3, radius);
  const Mesh scene = withGround(sphere, {.cells = 24, .extent = 2.0f});
  ASSERT_EQ(scene.vertexCount(), sphere.vertexCount() + 25 * 25);
  EXPECT_NEAR(groundHeight(sphere), -radius, 1e-3);
  MeshShadingOptions options;
  const MeshShadingResult tree = shadeMesh(scene, scene.positions, nullptr, options);
  options.backend = OcclusionBackend::Reference;
  options.rays = 32;
  const MeshShadingResult rays = shadeMesh(scene, scene.positions, nullptr, options);
  const GroundAo t = measure(scene, sphere.vertexCount(), radius, tree);
  const GroundAo e = measure(scene, sphere.vertexCount(), radius, rays);
  // Under the sphere the ground is in contact shadow; far from it, it sees most of the sky
  // (measured: 0.07 under it by the tree, 0.09 by 32 rays per cell; 0.96 far by both).
  EXPECT_LT(t.near, 0.6 * t.far) << "near " << t.near << " far " << t.far;
  EXPECT_LT(e.near, 0.6 * e.far) << "rays: near " << e.near << " far " << e.far;
  EXPECT_NEAR(t.near, e.near, 0.12);
  EXPECT_NEAR(t.far, e.far, 0.08);
  // And the ground occludes the sphere's underside, which alone sees the whole lower sky.
  MeshShadingOptions alone;
  const MeshShadingResult free = shadeMesh(sphere, sphere.positions, nullptr, alone);
  const GroundAo f = measure(sphere, sphere.vertexCount(), radius, free);
  EXPECT_LT(t.sphereBottom, f.sphereBottom - 0.2)
      << "with " << t.sphereBottom << " without " << f.sphereBottom;
}

TEST(Ground, LiesUnderEveryKeyframeAndStaysStill) {
  const Mesh torus = makeTwistingTorus(6);
  const Mesh scene = withGround(torus, {.cells = 4});
  const float y = groundHeight(torus);
  for (const std::vector<glm::vec3>& k : torus.keyframes) {
    for (const glm::vec3& p : k) EXPECT_GT(p.y, y);
  }
  ASSERT_EQ(scene.keyframes.size(), torus.keyframes.size());
  for (const std::vector<glm::vec3>& k : scene.keyframes) {
    ASSERT_EQ(k.size(), scene.vertexCount());
    for (std::size_t v = torus.vertexCount(); v < k.size(); ++v)
      EXPECT_EQ(k[v], scene.positions[v]);
  }
  EXPECT_EQ(scene.uvs.size(), torus.uvs.empty() ? 0 : scene.vertexCount());
  EXPECT_EQ(scene.normals.size(), scene.vertexCount());
  validateMesh(scene, "ground");
}

TEST(Ground, ASkinnedMeshIsAUsageError) {
  EXPECT_EQ(test::errorKindOf([] { withGround(makeBendingTube()); }), ErrorKind::Usage);
}

}  // namespace
}  // namespace envlight
