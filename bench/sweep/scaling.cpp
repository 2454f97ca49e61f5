// `envlight bench`, scaling group: ms per frame against vertex count (tori of 1k..1M
// vertices) for the disk tree (the library's defaults), brute force while affordable, and
// Embree at 64 rays per vertex.
#include <memory>

#include "envlight/occlusion/mesh_shading.h"

#include "occlusion_scene.h"
#include "plan.h"

namespace envlight::bench {

void addScalingJobs(const BenchSettings& settings, std::vector<BenchJob>& jobs, BenchNotes& notes) {
  if (!settings.wants("scaling")) return;
  const int bruteMax = settings.quick ? 3000 : 10000;
  notes.add("scaling: brute force only up to " + std::to_string(bruteMax) +
            " vertices (its time grows with the square of the vertex count)");
  const int repeats = settings.repeats;
  // --quick stops at 100k: on 2 busy cores the tree takes minutes per frame at 300k and 1M.
  const std::vector<int> sizes =
      settings.quick ? std::vector<int>{1000, 3000, 10000, 30000, 100000}
                     : std::vector<int>{1000, 3000, 10000, 30000, 100000, 300000, 1000000};
  if (settings.quick)
    notes.add(
        "scaling: --quick stops at 100k vertices; the full run (no --quick) goes to 300k and 1M");
  for (int n : sizes) {
    auto scene = std::make_shared<OcclusionScene>();
    scene->name = "torus-" + std::to_string(n);
    jobs.push_back({"scaling " + scene->name + ": mesh, disks, tree", [scene, n](ResultsTable&) {
                      const Mesh mesh = benchTorus(n);
                      prepareScene(*scene, mesh, mesh.positions);
                    }});
    auto add = [&](const std::string& method, const std::string& params) {
      jobs.push_back(
          {"scaling " + scene->name + " " + method + " " + params,
           [scene, method, params, repeats](ResultsTable& table) {
             BenchRow row{.group = "scaling", .method = method, .scene = "torus", .params = params};
             const MeshShadingOptions defaults;
             OcclusionOptions options = defaults.occlusion;
             options.bruteForce = method == "disk-brute";
             if (method == "embree") {
               row.ms = fastestMs(
                   repeats, [&] { embreeFrame(*scene, 64, 1); }, row.repeats);
               row.rays = 64;
             } else {
               row.ms = fastestMs(
                   repeats, [&] { diskFrame(*scene, TreeKind::Uv, defaults.directions, options); },
                   row.repeats);
             }
             row.vertices = (long long)scene->disks.size();
             table.add(row);
           }});
    };
    const MeshShadingOptions d;
    const OcclusionOptions& o = d.occlusion;
    add("disk-cpu",
        diskParams(o.lod, d.directions, TreeKind::Uv, o.combine, o.kernel, o.exactNearField));
    if (n <= bruteMax)
      add("disk-brute",
          diskParams(0.0f, d.directions, TreeKind::Uv, o.combine, o.kernel, o.exactNearField));
    add("embree", "rays=64");
    jobs.push_back({"scaling " + scene->name + ": release",
                    [scene](ResultsTable&) { *scene = OcclusionScene{}; }});
  }
}

}  // namespace envlight::bench
