#include "envlight/occlusion/mesh_shading.h"

#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/gpu_occlusion.h"
#include "envlight/occlusion/ray_reference.h"
#include "envlight/sh/lights.h"

namespace envlight {

namespace {

// Embree: visibility per cell and per light from rays against the mesh itself.
void traceReference(const Mesh& mesh, const std::vector<glm::vec3>& positions, const sh::LightingModel* lighting,
                    const MeshShadingOptions& options, MeshShadingResult& r) {
  const RayScene scene(positions, mesh.triangles);
  RayReferenceOptions ro;
  ro.raysPerCell = options.rays;
  RayReferenceResult rays = traceVisibility(scene, r.disks.position, r.disks.normal, r.dirs, ro);
  r.occlusion.visibility = std::move(rays.visibility);
  r.occlusion.ao = std::move(rays.ao);
  r.rays = rays.rays;
  if (!lighting) return;
  for (const sh::Light& l : lighting->lights) {
    r.lightVisibility.push_back(traceLightVisibility(scene, r.disks.position, r.disks.normal, l, options.rays, ro));
  }
}

// The disk tree on the CPU or the GPU, and a cone query per light through it.
void traverseTree(const Mesh& mesh, const sh::LightingModel* lighting, const MeshShadingOptions& options,
                  MeshShadingResult& r) {
  const Stopwatch treeTime;
  const std::vector<glm::vec2> uvs = diskUvs(r.disks, mesh.uvs);
  // An animated mesh's tree is built on the rest pose (by which the disks are welded) and
  // refitted to the pose, as the GPU pipeline does: one topology, and one auto choice,
  // for every frame (paper, sec. 2: topology once, refit per frame).
  DiskTree tree;
  if (mesh.animated()) {
    const DiskSet rest = buildDisks(mesh.positions, mesh.triangles, r.disks.diskOfVertex, r.disks.size());
    tree = buildNamedDiskTree(options.tree, rest, uvs);
    refit(tree, r.disks);
  } else {
    tree = buildNamedDiskTree(options.tree, r.disks, uvs);
  }
  r.treeKind = tree.kind;
  r.treeDepth = tree.depth;
  r.treeNodes = tree.nodeCount();
  r.treeMs = treeTime.milliseconds();
  // The exact near field's mesh pieces (near_field.h; the GPU pass measures them too).
  DiskRegions regions;
  if (options.occlusion.exactNearField) regions = buildDiskRegions(mesh.triangles, r.disks.diskOfVertex, r.disks.size());
  const OcclusionOptions& occlusion = options.occlusion;
  if (options.backend == OcclusionBackend::Gpu) {
    GpuOcclusion pass;
    r.occlusion = pass.compute(r.disks, tree, r.dirs, occlusion, &regions);
    r.gpuMs = pass.lastGpuMilliseconds();
  } else {
    r.occlusion = computeOcclusion(r.disks, tree, r.dirs, occlusion, &regions);
  }
  if (!lighting) return;
  for (const sh::Light& l : lighting->lights) {
    std::vector<glm::vec3> axes(r.disks.size());
    std::vector<float> radii(r.disks.size());
    for (std::size_t i = 0; i < r.disks.size(); ++i) {
      const sh::CapView cap = sh::capAsSeenFrom(l, glm::dvec3(r.disks.position[i]));
      axes[i] = glm::vec3(cap.axis);
      radii[i] = float(cap.radius);  // a positioned sphere subtends a cap of its own from each receiver
    }
    r.lightVisibility.push_back(coneVisibility(r.disks, tree, axes, radii, occlusion, &regions));
  }
}

}  // namespace

MeshShadingResult shadeMesh(const Mesh& mesh, const std::vector<glm::vec3>& positions,
                            const sh::LightingModel* lighting, const MeshShadingOptions& options) {
  MeshShadingResult r;
  r.dirs = makeHemisphereDirections(options.directions);
  if (lighting) {
    for (const sh::Light& l : lighting->lights) {
      if (l.type == sh::LightType::Hemisphere) throwUsageError("--lights", "hemisphere lights are not supported by occlusion yet");
    }
  }
  std::size_t diskCount = 0;
  const std::vector<std::uint32_t> weld = weldByPosition(mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0], &diskCount);
  r.disks = buildDisks(positions, mesh.triangles, weld, diskCount);

  const Stopwatch occlusionTime;
  if (options.backend == OcclusionBackend::Reference) {
    traceReference(mesh, positions, lighting, options, r);
  } else {
    traverseTree(mesh, lighting, options, r);
  }
  r.occlusionMs = occlusionTime.milliseconds() - r.treeMs;

  if (lighting) {
    const Stopwatch shadeTime;
    const ShadingInput input{lighting, options.albedo, options.mode, options.radianceCube};
    r.diskRadiance = shadeReceivers(input, r.disks.position, r.disks.normal, r.dirs, r.occlusion.visibility,
                                    r.occlusion.ao, r.lightVisibility);
    r.vertexRadiance.resize(mesh.vertexCount());
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) r.vertexRadiance[v] = r.diskRadiance[r.disks.diskOfVertex[v]];
    r.shadeMs = shadeTime.milliseconds();
  }
  return r;
}

}  // namespace envlight
