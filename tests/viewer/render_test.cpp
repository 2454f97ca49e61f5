#include <gtest/gtest.h>

#include <cmath>

#include "envlight/core/image_io.h"
#include "envlight/gl/context.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/sh/project.h"
#include "envlight/viewer/display.h"
#include "envlight/viewer/scene_renderer.h"
#include "tests/test_paths.h"

namespace envlight::viewer {
namespace {

TEST(ShadedRender, WhiteFurnaceRendersRadianceOneEverywhere) {
  // Constant radiance 1, albedo 1, a convex mesh (nothing occluding): exit radiance 1 in
  // every mode, and the background is the environment itself, so the whole image is 1
  // (docs/conventions.md, the white furnace).
  auto context = gl::createHeadlessContext();
  const ImageRGB furnace = loadImage(test::sourcePath("envmaps/furnace.exr")).image;
  const Mesh sphere = makeIcosphere(3);
  sh::LightingModel lighting;
  lighting.residual = sh::projectLatLong(furnace, 2);
  for (ShadingMode mode : {ShadingMode::None, ShadingMode::Ao, ShadingMode::Aniso}) {
    MeshShadingOptions options;
    options.mode = mode;
    options.albedo = 1.0f;
    const MeshShadingResult shaded = shadeMesh(sphere, sphere.positions, &lighting, options);
    SceneRenderer renderer;
    renderer.setMesh(sphere.positions, sphere.triangles);
    renderer.setVertexRadiance(shaded.vertexRadiance);
    renderer.setEnvironment(furnace);
    const ImageRGB image =
        renderer.render(Camera::framing(computeBounds(sphere.positions)), 64, 48);
    for (const glm::vec3& p : image.pixels) {
      ASSERT_NEAR(p.r, 1.0f, 1e-4f);
      ASSERT_NEAR(p.b, 1.0f, 1e-4f);
    }
  }
}

TEST(ShadedRender, AnisoIsDarkerThanNoneWhereGeometryOccludes) {
  auto context = gl::createHeadlessContext();
  const ImageRGB env = loadImage(test::sourcePath("envmaps/city.exr")).image;
  const Mesh scene = makeShapes();
  sh::LightingModel lighting;
  lighting.residual = sh::projectLatLong(env, 4);
  MeshShadingOptions options;
  options.mode = ShadingMode::None;
  const MeshShadingResult none = shadeMesh(scene, scene.positions, &lighting, options);
  options.mode = ShadingMode::Aniso;
  const MeshShadingResult aniso = shadeMesh(scene, scene.positions, &lighting, options);
  double sumNone = 0.0, sumAniso = 0.0;
  for (std::size_t v = 0; v < none.vertexRadiance.size(); ++v) {
    EXPECT_LE(aniso.vertexRadiance[v].g, none.vertexRadiance[v].g * (1.0f + 1e-5f) + 1e-7f)
        << v;  // never brighter
    sumNone += none.vertexRadiance[v].g;
    sumAniso += aniso.vertexRadiance[v].g;
  }
  EXPECT_LT(sumAniso, 0.95 * sumNone);  // and clearly darker overall
}

TEST(SceneRenderer, DrawsTheMeshInFrontOfTheEnvironment) {
  auto context = gl::createHeadlessContext();
  const ImageRGB furnace = loadImage(test::sourcePath("envmaps/furnace.exr")).image;
  const Mesh sphere = makeIcosphere(2);
  SceneRenderer renderer;
  renderer.setMesh(sphere.positions, sphere.triangles);
  renderer.setVertexRadiance(
      std::vector<glm::vec3>(sphere.vertexCount(), glm::vec3(0.25f, 0.5f, 0.75f)));
  renderer.setEnvironment(furnace, 2.0f);
  const ImageRGB image = renderer.render(Camera::framing(computeBounds(sphere.positions)), 80, 60);
  // Centre pixel: the sphere's colour; corner: the environment times its intensity.
  EXPECT_EQ(image.at(40, 30), glm::vec3(0.25f, 0.5f, 0.75f));
  EXPECT_EQ(image.at(0, 0), glm::vec3(2.0f));
}

TEST(SceneRenderer, BackgroundFollowsTheLatLongConvention) {
  // A map that is red in the -Z hemisphere's centre column band, green elsewhere: a
  // camera looking down -Z sees red at the image centre.
  auto context = gl::createHeadlessContext();
  ImageRGB map(64, 32, glm::vec3(0, 1, 0));
  for (int j = 0; j < 32; ++j)
    for (int i = 28; i < 36; ++i) map.at(i, j) = glm::vec3(1, 0, 0);  // u near 0.5: -Z
  SceneRenderer renderer;
  renderer.setEnvironment(map);
  Camera camera;
  camera.eye = glm::vec3(0.0f);
  camera.target = glm::vec3(0, 0, -1);
  const ImageRGB image = renderer.render(camera, 32, 32);
  EXPECT_EQ(image.at(16, 16), glm::vec3(1, 0, 0));
  camera.target = glm::vec3(1, 0, 0);  // +X is u = 0.75: green
  EXPECT_EQ(renderer.render(camera, 32, 32).at(16, 16), glm::vec3(0, 1, 0));
}

TEST(Display, SrgbEncodingHasKnownValues) {
  ImageRGB linear(4, 1);
  linear.at(0, 0) = glm::vec3(0.0f);
  linear.at(1, 0) = glm::vec3(1.0f);
  linear.at(2, 0) = glm::vec3(0.18f);
  linear.at(3, 0) = glm::vec3(NAN, INFINITY, -1.0f);
  const ImageRGB out = encodeSrgb(linear);
  EXPECT_EQ(out.at(0, 0), glm::vec3(0.0f));
  EXPECT_NEAR(out.at(1, 0).g, 1.0f, 1e-6f);
  EXPECT_NEAR(out.at(2, 0).r, 0.4613561f, 1e-5f);  // IEC 61966-2-1 of 0.18
  EXPECT_EQ(out.at(3, 0), glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_NEAR(encodeSrgb(linear, 1.0f).at(2, 0).r,
              encodeSrgb(ImageRGB(1, 1, glm::vec3(0.36f))).at(0, 0).r, 1e-6f);
}

}  // namespace
}  // namespace envlight::viewer
