#include "occlusion_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "envlight/occlusion/mesh_shading.h"

namespace envlight::bench {

void prepareScene(OcclusionScene& scene, const Mesh& mesh, const std::vector<glm::vec3>& pose) {
  scene.mesh = mesh;
  scene.pose = pose;
  scene.weld =
      weldByPosition(mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0], &scene.diskCount);
  scene.disks = buildDisks(pose, mesh.triangles, scene.weld, scene.diskCount);
  scene.uvs = diskUvs(scene.disks, mesh.uvs);
  scene.regions = buildDiskRegions(mesh.triangles, scene.weld, scene.diskCount);
  scene.trees[TreeKind::Spatial] = buildDiskTree(scene.disks, TreeKind::Spatial);
  if (usableUvs(scene.uvs, scene.disks.size()))
    scene.trees[TreeKind::Uv] = buildDiskTree(scene.disks, TreeKind::Uv, scene.uvs);
}

namespace {
DiskTree refitted(const OcclusionScene& scene, TreeKind kind, DiskSet& disks) {
  disks = buildDisks(scene.pose, scene.mesh.triangles, scene.weld, scene.diskCount);
  DiskTree tree = scene.trees.at(kind);
  refit(tree, disks);
  return tree;
}
}  // namespace

namespace {
std::vector<float> aoOf(OcclusionResult&& r, std::size_t receivers, double* nodesPerReceiver) {
  if (nodesPerReceiver)
    *nodesPerReceiver = double(r.nodesVisited) / double(std::max<std::size_t>(receivers, 1));
  return std::move(r.ao);
}
}  // namespace

std::vector<float> diskFrame(const OcclusionScene& scene, TreeKind kind, int dirs,
                             const OcclusionOptions& options, double* nodesPerReceiver) {
  DiskSet disks;
  const DiskTree tree = refitted(scene, kind, disks);
  return aoOf(
      computeOcclusion(disks, tree, makeHemisphereDirections(dirs), options, &scene.regions),
      disks.size(), nodesPerReceiver);
}

std::vector<float> diskFrameGpu(const OcclusionScene& scene, GpuOcclusion& pass, TreeKind kind,
                                int dirs, const OcclusionOptions& options,
                                double* nodesPerReceiver) {
  DiskSet disks;
  const DiskTree tree = refitted(scene, kind, disks);
  return aoOf(pass.compute(disks, tree, makeHemisphereDirections(dirs), options, &scene.regions),
              disks.size(), nodesPerReceiver);
}

std::vector<float> embreeFrame(const OcclusionScene& scene, int raysPerVertex, std::uint32_t seed) {
  const RayScene rays(scene.pose, scene.mesh.triangles);
  const int cells = raysPerVertex >= 16 ? 16 : raysPerVertex >= 4 ? 4 : 1;
  RayReferenceOptions options;
  options.raysPerCell = raysPerVertex / cells;
  options.seed = seed;
  return traceVisibility(rays, scene.disks.position, scene.disks.normal,
                         makeHemisphereDirections(cells), options)
      .ao;
}

std::string diskParams(float lod, int dirs, TreeKind tree, CombineMode combine,
                       CoverageKernel kernel, bool nearField) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", double(lod));
  return "lod=" + std::string(buf) + ";dirs=" + std::to_string(dirs) +
         ";tree=" + (tree == TreeKind::Uv ? "uv" : "spatial") +
         ";combine=" + combineModeName(combine) + ";kernel=" + coverageKernelName(kernel) +
         ";near=" + (nearField ? "exact" : "off");
}

DiskDefaults libraryDefaults() {
  const MeshShadingOptions d;
  return {.lod = double(d.occlusion.lod),
          .dirs = d.directions,
          .kernel = coverageKernelName(d.occlusion.kernel),
          .combine = combineModeName(d.occlusion.combine),
          .nearField = d.occlusion.exactNearField ? "exact" : "off"};
}

AoError aoError(const std::vector<float>& ao, const std::vector<float>& reference) {
  std::vector<double> d(ao.size());
  for (std::size_t i = 0; i < ao.size(); ++i) d[i] = std::abs(double(ao[i]) - double(reference[i]));
  AoError e;
  if (d.empty()) return e;
  for (double x : d) e.mean += x;
  e.mean /= double(d.size());
  std::sort(d.begin(), d.end());
  e.p95 = d[std::min(d.size() - 1, std::size_t(0.95 * double(d.size())))];
  return e;
}

}  // namespace envlight::bench
