// AO of the default CPU disk tree against ray-traced ground truth, per scene: the mean
// and 95th percentile of the per-vertex |AO - AO_ref| stay within the bounds of
// accuracy_bounds.h, so a change that makes the kernel, the tree or the near field less
// accurate fails here (`ctest -L accuracy`). docs/results.md holds the bench's fuller
// figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "envlight/occlusion/mesh_io.h"
#include "envlight/occlusion/mesh_shading.h"
#include "envlight/occlusion/ray_reference.h"
#include "envlight/occlusion/scenes.h"
#include "tests/accuracy/accuracy_bounds.h"
#include "tests/test_paths.h"

namespace envlight::test {
namespace {

struct AoError {
  double mean = 0.0, p95 = 0.0;
};

// As `envlight bench` reports it (bench/sweep/occlusion_scene.cpp, aoError).
AoError aoError(const std::vector<float>& ao, const std::vector<float>& reference) {
  std::vector<double> d(ao.size());
  for (std::size_t i = 0; i < ao.size(); ++i) d[i] = std::abs(double(ao[i]) - double(reference[i]));
  AoError e;
  for (double x : d) e.mean += x;
  e.mean /= double(d.size());
  std::sort(d.begin(), d.end());
  e.p95 = d[std::min(d.size() - 1, std::size_t(0.95 * double(d.size())))];
  return e;
}

Mesh sceneMesh(const std::string& name, std::vector<glm::vec3>& pose) {
  Mesh m;
  if (name == "torus") m = makeTorus();
  if (name == "shapes") m = makeShapes();
  // An interior lit through a window: creases everywhere, and the near field is most of it.
  if (name == "room") m = makeRoom();
  if (name == "bunny") m = loadMesh(sourcePath("meshes/bunny.obj"));
  if (name == "sydney") m = loadMesh(sourcePath("meshes/sydney.md2"));
  // Scans with thin, overlapping parts (the legs, the claws): where summing occluders
  // per cell over-occluded (docs/design.md, "The union kernel").
  if (name == "spider") m = loadMesh(assimpModel("OBJ/spider.obj"));
  if (name == "wuson") m = loadMesh(assimpModel("PLY/Wuson.ply"));
  // A hard-surface model (a 3ds Max export): long, thin triangles, T-junctions, parts that
  // touch. Their pieces reach far past their disks (disks.h's leafRadius).
  if (name == "regr01") m = loadMesh(assimpModel("OBJ/regr01.obj"));
  // Meshes no setting was tuned on, from the same package: several teapots whose spouts
  // and handles reach into each other, the Collada duck, two more characters (an MD2 at
  // its first frame, a DirectX model) and Blender's Suzanne.
  if (name == "teapots") m = loadMesh(assimpModel("Collada/teapots.DAE"));
  if (name == "duck") m = loadMesh(assimpModel("Collada/duck.dae"));
  if (name == "faerie") m = loadMesh(assimpModel("MD2/faerie.md2"));
  if (name == "epileptic") m = loadMesh(assimpModel("X/BCN_Epileptic.X"));
  if (name == "suzanne") m = loadMesh(assimpModel("BLEND/Suzanne_248.blend"));
  pose = m.keyframes.empty() ? m.positions : m.keyframes.front();  // sydney: frame 0
  return m;
}

const AccuracyFigure& figureOf(const std::string& scene) {
  for (const AccuracyFigure& f : kFigures)
    if (scene == f.scene) return f;
  throw std::runtime_error("no figure for " + scene);
}

class AccuracyAgainstEmbree : public ::testing::TestWithParam<const char*> {};

TEST_P(AccuracyAgainstEmbree, DefaultTreeAoWithinTheMeasuredBounds) {
  const std::string name = GetParam();
  std::vector<glm::vec3> pose;
  const Mesh mesh = sceneMesh(name, pose);
  MeshShadingOptions options;  // the library's defaults
  options.mode = ShadingMode::Ao;
  const MeshShadingResult tree = shadeMesh(mesh, pose, nullptr, options);
  ASSERT_EQ(tree.occlusion.ao.size(), tree.disks.size());

  const RayScene scene(pose, mesh.triangles);
  RayReferenceOptions ref;
  ref.raysPerCell = 16;  // 256 rays per vertex, seed 1
  const std::vector<float> truth = traceVisibility(scene, tree.disks.position, tree.disks.normal,
                                                   makeHemisphereDirections(16), ref)
                                       .ao;

  const AoError e = aoError(tree.occlusion.ao, truth);
  const AccuracyFigure& f = figureOf(name);
  std::printf(
      "%s: %zu receivers, AO mean abs error %.5f (measured %.5f, bound %.5f), p95 %.5f (measured "
      "%.5f, "
      "bound %.5f)\n",
      name.c_str(), tree.disks.size(), e.mean, f.maeMeasured, boundOf(f.maeMeasured), e.p95,
      f.p95Measured, boundOf(f.p95Measured));
  EXPECT_LE(e.mean, boundOf(f.maeMeasured)) << name;
  EXPECT_LE(e.p95, boundOf(f.p95Measured)) << name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, AccuracyAgainstEmbree,
                         ::testing::Values("torus", "shapes", "room", "bunny", "sydney", "spider",
                                           "wuson", "regr01", "teapots", "duck", "faerie",
                                           "epileptic", "suzanne"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           return std::string(i.param);
                         });

}  // namespace
}  // namespace envlight::test
