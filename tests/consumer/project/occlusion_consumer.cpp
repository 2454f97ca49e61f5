// Links envlight::occlusion. A single triangle occludes nothing: every disk lies in the
// plane of the others, which subtend no solid angle from it, so every visibility is 1.
#include <cmath>
#include <cstdio>

#include <envlight/occlusion/mesh.h>
#include <envlight/occlusion/mesh_shading.h>

int main() {
  envlight::Mesh mesh;
  mesh.positions = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}};
  mesh.triangles = {{0u, 1u, 2u}};
  mesh.normals = envlight::computeVertexNormals(mesh.positions, mesh.triangles);
  envlight::MeshShadingOptions options;
  const envlight::MeshShadingResult r = envlight::shadeMesh(mesh, mesh.positions, nullptr, options);
  int failures =
      r.disks.size() == 3 && r.occlusion.visibility.size() == 3u * std::size_t(r.dirs.count) ? 0
                                                                                             : 1;
  for (float v : r.occlusion.visibility) failures += std::abs(v - 1.0f) > 1e-6f;
  for (float a : r.occlusion.ao) failures += std::abs(a - 1.0f) > 1e-6f;
  std::printf("occlusion_consumer: %s\n", failures ? "FAILED" : "a lone triangle is unoccluded");
  return failures ? 1 : 0;
}
