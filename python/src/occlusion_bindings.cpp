// envlight.occlusion: per-vertex anisotropic occlusion of a triangle mesh given as arrays,
// through the path of `envlight occlusion` (occlusion/include/envlight/occlusion/mesh_shading.h)
// with its defaults, so the values equal that command's JSON.
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "envlight/core/error.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/occlusion/mesh_shading.h"

namespace envlight::python {

namespace {

using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

Mesh meshOf(const FloatArray& positions, const py::array& triangles) {
  if (positions.ndim() != 2 || positions.shape(1) != 3) {
    throwUsageError("positions", "expected an (N, 3) float32 array");
  }
  if (triangles.ndim() != 2 || triangles.shape(1) != 3)
    throwUsageError("triangles", "expected an (M, 3) array");
  const char kind = triangles.dtype().kind();
  if (kind != 'i' && kind != 'u') throwUsageError("triangles", "expected integer indices");
  const IndexArray tri = triangles.cast<IndexArray>();
  Mesh mesh;
  mesh.name = "mesh";
  const std::size_t n = std::size_t(positions.shape(0));
  mesh.positions.resize(n);
  const float* p = positions.data();
  for (std::size_t v = 0; v < n; ++v) mesh.positions[v] = {p[3 * v], p[3 * v + 1], p[3 * v + 2]};
  mesh.triangles.resize(std::size_t(tri.shape(0)));
  const std::int64_t* t = tri.data();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const std::int64_t i = t[3 * f + std::size_t(c)];
      if (i < 0 || std::size_t(i) >= n) {
        throwUsageError("triangles", "triangle " + std::to_string(f) + " has index " +
                                         std::to_string(i) + ", outside 0.." +
                                         std::to_string(std::int64_t(n) - 1));
      }
      mesh.triangles[f][c] = std::uint32_t(i);
    }
  }
  for (const glm::vec3& x : mesh.positions) {
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) {
      throwUsageError("positions", "holds a non-finite value");
    }
  }
  mesh.normals = computeVertexNormals(mesh.positions, mesh.triangles);
  validateMesh(mesh, "mesh");
  return mesh;
}

py::dict occlusion(const FloatArray& positions, const py::array& triangles, int dirs, float lod,
                   const std::string& backend, int rays) {
  // The options of `envlight occlusion` (cli/occlusion_command.cpp), with its messages.
  MeshShadingOptions options;
  options.directions = dirs;
  makeHemisphereDirections(dirs);  // Error(Usage, "--dirs") for a count it does not have
  if (!(lod >= 0.0f && lod <= 4.0f))
    throwUsageError("--lod", "must be in [0, 4] (radius over distance; 0 = exact)");
  options.occlusion.lod = lod;
  if (rays < 1 || rays > 65536) throwUsageError("--rays", "must be 1..65536");
  options.rays = rays;
  if (backend == "cpu" || backend == "brute")
    options.backend = OcclusionBackend::Cpu;
  else if (backend == "reference")
    options.backend = OcclusionBackend::Reference;
  else
    throwUsageError("--backend", "unknown backend '" + backend + "' (cpu, brute, reference)");
  options.occlusion.bruteForce = backend == "brute";
  const Mesh mesh = meshOf(positions, triangles);

  MeshShadingResult r;
  {
    py::gil_scoped_release release;
    r = shadeMesh(mesh, mesh.positions, nullptr, options);
  }
  const py::ssize_t v = py::ssize_t(r.disks.size());
  py::dict out;
  out["visibility"] = arrayTakingOver(std::move(r.occlusion.visibility), v, r.dirs.count);
  out["ao"] = arrayTakingOver(std::move(r.occlusion.ao), v);
  out["positions"] = arrayTakingOver(std::move(r.disks.position));
  out["normals"] = arrayTakingOver(std::move(r.disks.normal));
  out["vertex_disk"] =
      arrayTakingOver(std::move(r.disks.diskOfVertex), py::ssize_t(mesh.vertexCount()));
  out["directions"] = arrayTakingOver(std::move(r.dirs.local));
  out["backend"] = backend;
  if (options.backend != OcclusionBackend::Reference)
    out["tree"] = r.treeKind == TreeKind::Uv ? "uv" : "spatial";
  return out;
}

}  // namespace

void addOcclusionFunction(py::module_& m) {
  m.def("occlusion", &occlusion, py::arg("positions"), py::arg("triangles"), py::arg("dirs") = 16,
        py::arg("lod") = OcclusionOptions{}.lod, py::arg("backend") = "cpu", py::arg("rays") = 64,
        "Anisotropic occlusion of a mesh's welded vertices, as `envlight occlusion` computes it.\n"
        "positions (N, 3) float32, triangles (M, 3) integer (CCW front faces); dirs hemisphere\n"
        "directions (a square: 4, 9, 16, 25, 36, 64); lod the tree's threshold (0 = exact);\n"
        "backend 'cpu' (the disk tree), 'brute' (every disk) or 'reference' (Embree, `rays`\n"
        "rays per direction cell). Returns a dict: visibility (V, dirs) and ao (V,) of the V\n"
        "welded vertices at positions (V, 3) with normals (V, 3); vertex_disk (N,) maps each\n"
        "input vertex to its row; directions (dirs, 3) in the tangent frame of each normal.");
}

}  // namespace envlight::python
