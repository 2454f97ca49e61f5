// Google Benchmark: SH projection of lat-long maps (sh/src/project.cpp) and cube maps
// (sh/src/cubemap_projection.cpp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

#include "envlight/core/cubemap.h"
#include "envlight/core/latlong.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/cubemap_projection.h"
#include "envlight/sh/irradiance_reference.h"
#include "envlight/sh/project.h"
#include "envlight/sh/quality.h"

namespace {

envlight::ImageRGB syntheticMap(int width, int height) {
  envlight::ImageRGB map(width, height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      map.at(i, j) = glm::vec3(1.0f + std::sin(0.1f * i), 1.0f + std::cos(0.07f * j), 0.5f);
    }
  }
  return map;
}

void BM_ProjectLatLong(benchmark::State& state) {
  const int width = int(state.range(0)), order = int(state.range(1));
  const envlight::ImageRGB map = syntheticMap(width, width / 2);
  for (auto _ : state) benchmark::DoNotOptimize(envlight::sh::projectLatLong(map, order));
  state.SetItemsProcessed(state.iterations() * map.width * map.height);
}
BENCHMARK(BM_ProjectLatLong)
    ->Args({512, 2})
    ->Args({2048, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A cube of `size` px faces (6 size^2 texels: 512 is about a 2048 x 1024 map's count,
// 6.3 million against 2.1) resampled from the synthetic map, projected as `envlight bake`
// projects a cube input.
void BM_ProjectCube(benchmark::State& state) {
  const int size = int(state.range(0)), order = int(state.range(1));
  const envlight::Cubemap cube =
      envlight::cubemapFromLatLong(syntheticMap(4 * size, 2 * size), size);
  for (auto _ : state) benchmark::DoNotOptimize(envlight::sh::projectCubemap(cube, order));
  state.SetItemsProcessed(state.iterations() * 6 * std::int64_t(size) * size);
}
BENCHMARK(BM_ProjectCube)
    ->Args({128, 2})
    ->Args({512, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The accuracy report's reference (sh/irradiance_reference.h) at `envlight bake`'s 1024
// normals, on the synthetic map with a 1-degree sun of 1000x its radiance.
void BM_ReferenceIrradiance(benchmark::State& state) {
  const int width = int(state.range(0));
  envlight::ImageRGB map = syntheticMap(width, width / 2);
  for (int j = 0; j < width / 2; ++j)
    for (int i = 0; i < width; ++i)
      if (std::hypot(i - 0.3 * width, j - 0.2 * width) < width / 360.0)
        map.at(i, j) = glm::vec3(1000.0f);
  const std::vector<glm::dvec3> normals = envlight::sh::fibonacciSphere(1024);
  for (auto _ : state) benchmark::DoNotOptimize(envlight::sh::hierarchicalIrradiance(map, normals));
  state.SetItemsProcessed(state.iterations() * 1024);
}
BENCHMARK(BM_ReferenceIrradiance)
    ->Arg(512)
    ->Arg(2048)
    ->Arg(8192)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The auto bake's search (sh/quality.h: reference irradiance at 1024 normals, extraction,
// projections, windows or deringing; the bake minus loading and writing) on a 2048 x 1024
// studio-like map: a dark room, a lit floor, a rectangular softbox and a small bright
// lamp, the edges and sources that make every candidate work. Compare with
// BM_ProjectLatLong/2048/8 of the same run (docs/results.md, "Bake time").
void BM_AutoQuality(benchmark::State& state) {
  const int width = int(state.range(0)), height = width / 2;
  envlight::ImageRGB map(width, height, glm::vec3(0.02f));
  const glm::dvec3 lamp = glm::normalize(glm::dvec3(-0.7, 0.65, 0.1));
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const glm::dvec3 d = envlight::latlong::pixelCentreDirection(i, j, width, height);
      glm::vec3& t = map.at(i, j);
      if (d.y < -0.25) t = glm::vec3(0.8f, 0.8f, 0.75f);  // the lit floor
      if (std::abs(d.y) < 0.2 && d.x > 0.85 && std::abs(d.z) < 0.3) t = glm::vec3(40.0f);
      if (glm::dot(d, lamp) > std::cos(0.05)) t = glm::vec3(2000.0f, 2300.0f, 2600.0f);
    }
  }
  envlight::sh::QualityRequest request;  // the bake's defaults: 1 %, auto window, 1024 normals
  envlight::sh::QualityChoice choice;
  for (auto _ : state) benchmark::DoNotOptimize(choice = envlight::sh::chooseQuality(map, request));
  state.counters["order"] = choice.order;
  state.counters["lights"] = choice.extractedLights;
  state.counters["deringed"] = choice.deringedAbove >= 0 || choice.deringedByLeastChange;
  state.counters["mean_error_pct"] = 100.0 * choice.error.meanRelative;
}
BENCHMARK(BM_AutoQuality)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
