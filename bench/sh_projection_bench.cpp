// Google Benchmark: SH projection of lat-long maps (sh/src/project.cpp).
#include <benchmark/benchmark.h>

#include <cmath>

#include "envlight/sh/accuracy.h"
#include "envlight/sh/irradiance_reference.h"
#include "envlight/sh/project.h"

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

}  // namespace
