// Links envlight::sh only. A constant map of radiance L projects to L00 = sqrt(4 pi) L and
// nothing else (sh/include/envlight/sh/project.h: exact texel integrals), and its
// irradiance is pi L for every normal.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>

#include <envlight/sh/basis.h>
#include <envlight/sh/coefficients.h>
#include <envlight/sh/project.h>

int main() {
  const glm::vec3 radiance(0.5f, 1.0f, 2.0f);
  const envlight::ImageRGB map(64, 32, radiance);
  const envlight::sh::ShRgb sh = envlight::sh::projectLatLong(map, 2);
  const double root4pi = std::sqrt(4.0 * std::numbers::pi);
  int failures = 0;
  for (int c = 0; c < 3; ++c) {
    const double dc = sh.coeffs[0][c], want = root4pi * radiance[c];
    if (std::abs(dc - want) > 1e-9 * want) {
      std::printf("L00[%d] = %.12g, expected sqrt(4 pi) L = %.12g\n", c, dc, want);
      ++failures;
    }
  }
  for (int k = 1; k < envlight::sh::coefficientCount(2); ++k) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(sh.coeffs[std::size_t(k)][c]) > 1e-9) {
        std::printf("coefficient %d[%d] = %.3g, expected 0\n", k, c, sh.coeffs[std::size_t(k)][c]);
        ++failures;
      }
    }
  }
  const glm::dvec3 e =
      envlight::sh::irradianceFromRadiance(sh).eval(glm::normalize(glm::dvec3(0.3, -0.8, 0.5)));
  for (int c = 0; c < 3; ++c) {
    if (std::abs(e[c] - std::numbers::pi * radiance[c]) > 1e-9 * radiance[c]) {
      std::printf("E[%d] = %.12g, expected pi L = %.12g\n", c, e[c],
                  std::numbers::pi * radiance[c]);
      ++failures;
    }
  }
  std::printf("sh_consumer: %s\n", failures ? "FAILED" : "L00 = sqrt(4 pi) L, E = pi L");
  return failures ? 1 : 0;
}
