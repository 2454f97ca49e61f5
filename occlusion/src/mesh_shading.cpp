#include "envlight/occlusion/mesh_shading.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/gpu_occlusion.h"
#include "envlight/occlusion/light_cone.h"
#include "envlight/occlusion/ray_reference.h"
#include "envlight/sh/lights.h"

namespace envlight {

namespace {

// Embree: visibility per cell and per light from rays against the mesh itself.
void traceReference(const Mesh& mesh, const std::vector<glm::vec3>& positions,
                    const sh::LightingModel* lighting, const MeshShadingOptions& options,
                    MeshShadingResult& r) {
  const RayScene scene(positions, mesh.triangles);
  RayReferenceOptions ro;
  ro.raysPerCell = options.rays;
  RayReferenceResult rays = traceVisibility(scene, r.disks.position, r.disks.normal, r.dirs, ro);
  r.occlusion.visibility = std::move(rays.visibility);
  r.occlusion.ao = std::move(rays.ao);
  r.rays = rays.rays;
  if (!lighting) return;
  for (const sh::Light& l : lighting->lights) {
    r.lightVisibility.push_back(
        traceLightVisibility(scene, r.disks.position, r.disks.normal, l, options.rays, ro));
  }
}

// The disk tree on the CPU or the GPU, and a cone query per light through it.
void traverseTree(const Mesh& mesh, const sh::LightingModel* lighting,
                  const MeshShadingOptions& options, MeshShadingResult& r) {
  const Stopwatch treeTime;
  const std::vector<glm::vec2> uvs = diskUvs(r.disks, mesh.uvs);
  // An animated mesh's tree is built on the rest pose (by which the disks are welded) and
  // refitted to the pose, as the GPU pipeline does: one topology, and one auto choice,
  // for every frame (paper, sec. 2: topology once, refit per frame).
  DiskTree tree;
  if (mesh.animated()) {
    const DiskSet rest =
        buildDisks(mesh.positions, mesh.triangles, r.disks.diskOfVertex, r.disks.size());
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
  if (options.occlusion.exactNearField)
    regions = buildDiskRegions(mesh.triangles, r.disks.diskOfVertex, r.disks.size());
  const OcclusionOptions& occlusion = options.occlusion;
  if (options.backend == OcclusionBackend::Gpu) {
    GpuOcclusion pass;
    r.occlusion = pass.compute(r.disks, tree, r.dirs, occlusion, &regions);
    r.gpuMs = pass.lastGpuMilliseconds();
  } else {
    r.occlusion = computeOcclusion(r.disks, tree, r.dirs, occlusion, &regions);
  }
  r.tree = std::make_shared<const DiskTree>(std::move(tree));
  r.regions = std::make_shared<const DiskRegions>(std::move(regions));
  if (!lighting) return;
  for (const sh::Light& l : lighting->lights)
    r.lightVisibility.push_back(queryLightVisibility(r, l, options.occlusion));
}

}  // namespace

MeshShadingResult shadeMesh(const Mesh& mesh, const std::vector<glm::vec3>& positions,
                            const sh::LightingModel* lighting, const MeshShadingOptions& options) {
  MeshShadingResult r;
  r.dirs = makeHemisphereDirections(options.directions);
  if (lighting) {
    for (const sh::Light& l : lighting->lights) {
      if (l.type == sh::LightType::Hemisphere)
        throwUsageError("--lights", "hemisphere lights are not supported by occlusion yet");
    }
  }
  std::size_t diskCount = 0;
  const std::vector<std::uint32_t> weld =
      weldByPosition(mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0], &diskCount);
  r.disks = buildDisks(positions, mesh.triangles, weld, diskCount);

  const Stopwatch occlusionTime;
  if (options.backend == OcclusionBackend::Reference) {
    traceReference(mesh, positions, lighting, options, r);
  } else {
    traverseTree(mesh, lighting, options, r);
  }
  r.occlusionMs = occlusionTime.milliseconds() - r.treeMs;

  if (lighting) shadeFromVisibility(mesh, *lighting, options, r);
  return r;
}

std::vector<float> queryLightVisibility(const MeshShadingResult& r, const sh::Light& light,
                                        const OcclusionOptions& options) {
  if (!r.tree)
    throwUsageError("--lights", "light queries need the disk tree (not the reference's rays)");
  if (light.type == sh::LightType::Hemisphere)
    throwUsageError("--lights", "hemisphere lights are not supported by occlusion yet");
  std::vector<glm::vec3> axes(r.disks.size());
  std::vector<float> radii(r.disks.size());
  for (std::size_t i = 0; i < r.disks.size(); ++i) {
    // A positioned sphere subtends a cap of its own from each receiver, and a polygon the
    // cone that bounds its corners there (light_cone.h; docs/design.md, "Polygon lights'
    // visibility": one query at a sphere light's cost, exact for open and fully shadowed
    // receivers, its penumbra that of the bounding cone).
    const LightCone cone = lightConeAsSeenFrom(light, glm::dvec3(r.disks.position[i]));
    axes[i] = glm::vec3(cone.axis);
    radii[i] = float(cone.radius);
  }
  return coneVisibility(r.disks, *r.tree, axes, radii, options, r.regions.get());
}

namespace {

// The inverse of directions.cpp's concentricSquareToDisk: a point of the unit disk to
// [0, 1]^2 (each branch undoes one of its two cases, r of either sign).
glm::vec2 concentricDiskToSquare(glm::vec2 d) {
  const float rho = std::min(glm::length(d), 1.0f);
  if (rho == 0.0f) return glm::vec2(0.5f);
  constexpr float quarterPi = std::numbers::pi_v<float> / 4.0f;
  float phi = std::atan2(d.y, d.x);  // (-pi, pi]
  glm::vec2 p;
  if (phi >= -quarterPi && phi < quarterPi) {  // |x| > |y|, r > 0
    p.x = rho;
    p.y = p.x * phi / quarterPi;
  } else if (phi >= quarterPi && phi < 3.0f * quarterPi) {  // r = y > 0
    p.y = rho;
    p.x = p.y * (2.0f * quarterPi - phi) / quarterPi;
  } else if (phi >= 3.0f * quarterPi || phi < -3.0f * quarterPi) {  // |x| > |y|, r < 0
    if (phi < 0.0f) phi += 2.0f * std::numbers::pi_v<float>;
    p.x = -rho;
    p.y = p.x * (phi - std::numbers::pi_v<float>) / quarterPi;
  } else {  // r = y < 0
    p.y = -rho;
    p.x = p.y * (2.0f * quarterPi - (phi + std::numbers::pi_v<float>)) / quarterPi;
  }
  return 0.5f * (p + glm::vec2(1.0f));
}

}  // namespace

std::vector<float> interpolatedLightVisibility(const MeshShadingResult& r, const sh::Light& light) {
  const int s = r.dirs.side;
  std::vector<float> out(r.disks.size(), 1.0f);
  if (s < 1 || r.occlusion.visibility.size() != r.disks.size() * std::size_t(r.dirs.count))
    return out;
  for (std::size_t i = 0; i < r.disks.size(); ++i) {
    const glm::vec3 n = r.disks.normal[i];
    glm::vec3 t, b;
    tangentFrame(n, t, b);
    const glm::vec3 w(lightConeAsSeenFrom(light, glm::dvec3(r.disks.position[i])).axis);
    glm::vec2 disk(glm::dot(w, t), glm::dot(w, b));
    if (glm::dot(w, n) <= 0.0f && glm::length(disk) > 0.0f)
      disk = glm::normalize(disk);  // at the horizon
    const glm::vec2 cell = concentricDiskToSquare(disk) * float(s) - glm::vec2(0.5f);
    const int x0 = std::clamp(int(std::floor(cell.x)), 0, s - 1),
              y0 = std::clamp(int(std::floor(cell.y)), 0, s - 1);
    const int x1 = std::min(x0 + 1, s - 1), y1 = std::min(y0 + 1, s - 1);
    const float fx = std::clamp(cell.x - float(x0), 0.0f, 1.0f),
                fy = std::clamp(cell.y - float(y0), 0.0f, 1.0f);
    const float* v = &r.occlusion.visibility[i * std::size_t(r.dirs.count)];
    const float top = (1.0f - fx) * v[y0 * s + x0] + fx * v[y0 * s + x1];
    const float bottom = (1.0f - fx) * v[y1 * s + x0] + fx * v[y1 * s + x1];
    out[i] = (1.0f - fy) * top + fy * bottom;
  }
  return out;
}

bool castsSameShadows(const sh::Light& a, const sh::Light& b) {
  return a.type == b.type && a.direction == b.direction && a.angularRadius == b.angularRadius &&
         a.positioned == b.positioned && a.position == b.position && a.radius == b.radius &&
         a.spotAxis == b.spotAxis && a.coneAngle == b.coneAngle && a.up == b.up &&
         a.vertices == b.vertices;
}

void shadeFromVisibility(const Mesh& mesh, const sh::LightingModel& lighting,
                         const MeshShadingOptions& options, MeshShadingResult& r) {
  if (r.lightVisibility.size() != lighting.lights.size()) {
    throwUsageError("--lights", "the kept visibility has " +
                                    std::to_string(r.lightVisibility.size()) + " light rows for " +
                                    std::to_string(lighting.lights.size()) + " lights");
  }
  const Stopwatch shadeTime;
  const ShadingInput input{&lighting, options.albedo, options.mode, options.radianceCube};
  r.diskRadiance = shadeReceivers(input, r.disks.position, r.disks.normal, r.dirs,
                                  r.occlusion.visibility, r.occlusion.ao, r.lightVisibility);
  r.vertexRadiance.resize(mesh.vertexCount());
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
    r.vertexRadiance[v] = r.diskRadiance[r.disks.diskOfVertex[v]];
  r.shadeMs = shadeTime.milliseconds();
}

}  // namespace envlight
