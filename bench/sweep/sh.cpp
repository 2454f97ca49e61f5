// `envlight bench`, SH group: order 1..8 x window x light extraction on every bundled map,
// the irradiance error of each model against the exact integral of the map
// (sh::irradianceError against sh::hierarchicalIrradiance, as `envlight bake` measures it)
// against its bake time; the windows at the strengths sh::windowFor gives them.
#include <filesystem>
#include <memory>

#include "cli/environment_input.h"
#include "envlight/core/data_paths.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/extract.h"
#include "envlight/sh/irradiance_reference.h"
#include "envlight/sh/project.h"
#include "envlight/sh/window.h"
#include "plan.h"

namespace envlight::bench {

namespace {

constexpr int kMaxLights = 4;   // "auto" extraction: every qualifying source, up to 4
constexpr int kNormals = 1024;  // as `envlight bake --normals` by default
constexpr int kQuickNormals = 256;

struct MapState {
  std::string name, path;
  ImageRGB image;
  std::vector<glm::dvec3> normals, reference;
};

void measure(const MapState& map, int order, bool extract, int repeats, ResultsTable& table) {
  int runs = 0;
  ImageRGB residual;
  std::vector<sh::Light> lights;
  const double extractMs = fastestMs(
      repeats,
      [&] {
        residual = map.image;
        lights.clear();
        if (extract) {
          for (sh::ExtractedLight& l : sh::extractLights(residual, kMaxLights))
            lights.push_back(l.light);
        }
      },
      runs);
  sh::ShRgb coeffs;
  const double projectMs = fastestMs(
      repeats, [&] { coeffs = sh::projectLatLong(residual, order); }, runs);
  for (sh::WindowKind kind : {sh::WindowKind::None, sh::WindowKind::Hann, sh::WindowKind::Lanczos,
                              sh::WindowKind::Gaussian, sh::WindowKind::Auto}) {
    sh::LightingModel model;
    model.residual = coeffs;
    model.lights = lights;
    const double windowMs = fastestMs(
        repeats, [&] { model.window = sh::windowFor(kind, coeffs).factors; }, runs);
    const sh::IrradianceError e = sh::irradianceError(model, map.normals, map.reference);
    BenchRow row{.group = "sh",
                 .method = "sh",
                 .scene = map.name,
                 .params = "order=" + std::to_string(order) +
                           ";window=" + std::string(sh::windowKindName(kind)) +
                           ";lights=" + (extract ? "auto" : "0")};
    row.ms = extractMs + projectMs + windowMs;
    row.error = e.meanRelative;
    row.errorMax = e.maxOfMean;
    row.coeffs = (order + 1) * (order + 1);
    row.lights = int(lights.size());
    row.repeats = runs;
    table.add(row);
  }
}

}  // namespace

void addShJobs(const BenchSettings& settings, std::vector<BenchJob>& jobs) {
  namespace fs = std::filesystem;
  std::vector<fs::path> maps;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(bundledPath("envmaps"), ec)) {
    if (entry.path().extension() == ".exr" && settings.wants(entry.path().stem().string()))
      maps.push_back(entry.path());
  }
  std::sort(maps.begin(), maps.end());
  const int repeats = settings.repeats;
  const int normals = settings.quick ? kQuickNormals : kNormals;
  for (const fs::path& path : maps) {
    auto map = std::make_shared<MapState>();
    map->name = path.stem().string();
    map->path = path.string();
    jobs.push_back(
        {"sh " + map->name + " reference irradiance at " + std::to_string(normals) + " normals",
         [map, normals](ResultsTable&) {
           map->image = cli::loadEnvironment(map->path).image;
           map->normals = sh::fibonacciSphere(normals);
           map->reference = sh::hierarchicalIrradiance(map->image, map->normals);
         }});
    for (bool extract : {false, true}) {
      for (int order = 1; order <= 8; ++order) {
        jobs.push_back({"sh " + map->name + " order=" + std::to_string(order) +
                            ";lights=" + (extract ? "auto" : "0") + " (5 windows)",
                        [map, order, extract, repeats](ResultsTable& table) {
                          if (order > sh::maxSupportedOrder(map->image.width, map->image.height))
                            return;
                          measure(*map, order, extract, repeats, table);
                        }});
      }
    }
  }
}

}  // namespace envlight::bench
