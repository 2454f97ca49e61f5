#include "envlight/sh/irradiance_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "envlight/core/latlong.h"
#include "envlight/core/luminance.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/hygiene.h"
#include "envlight/sh/project.h"
#include "tests/test_paths.h"

namespace envlight::sh {
namespace {

using std::numbers::pi;

double meanLuminance(const std::vector<glm::dvec3>& e) {
  double s = 0.0;
  for (const glm::dvec3& v : e) s += luminance(v);
  return s / double(e.size());
}

// Holds the fast reference to the brute force: each normal within `pointTolerance` of the
// mean irradiance, and the report's figures for an order-2 model within 0.05 percentage
// points.
void expectMatchesBruteForce(const ImageRGB& map, const std::vector<glm::dvec3>& normals,
                             double pointTolerance) {
  const std::vector<glm::dvec3> brute = bruteForceIrradiance(map, normals);
  const std::vector<glm::dvec3> fast = hierarchicalIrradiance(map, normals);
  const double mean = meanLuminance(brute);
  ASSERT_GT(mean, 0.0);
  double worst = 0.0;
  for (std::size_t k = 0; k < normals.size(); ++k)
    worst = std::max(worst, std::abs(luminance(fast[k]) - luminance(brute[k])) / mean);
  EXPECT_LE(worst, pointTolerance);
  for (int order : {1, 2, 4}) {
    LightingModel model;
    model.residual = projectLatLong(map, order);
    const IrradianceError a = irradianceError(model, normals, brute);
    const IrradianceError b = irradianceError(model, normals, fast);
    EXPECT_NEAR(a.meanRelative, b.meanRelative, 5e-4) << "order " << order;
    EXPECT_NEAR(a.maxOfMean, b.maxOfMean, 5e-4) << "order " << order;
  }
}

TEST(FastReference, ConstantMapGivesPiTimesTheRadianceEverywhere) {
  // A uniform radiance L: E(n) = pi L for every n (the cosine's integral over a hemisphere).
  for (const auto& [w, h] : {std::pair{64, 32}, std::pair{300, 150}, std::pair{2048, 1024}}) {
    const ImageRGB map(w, h, glm::vec3(0.25f, 0.5f, 2.0f));
    const std::vector<glm::dvec3> normals = fibonacciSphere(200);
    const std::vector<glm::dvec3> e = hierarchicalIrradiance(map, normals);
    for (std::size_t k = 0; k < normals.size(); ++k) {
      EXPECT_NEAR(e[k].r, pi * 0.25, 2e-4 * pi * 0.25) << w;
      EXPECT_NEAR(e[k].g, pi * 0.5, 2e-4 * pi * 0.5) << w;
      EXPECT_NEAR(e[k].b, pi * 2.0, 2e-4 * pi * 2.0) << w;
    }
  }
}

TEST(FastReference, MatchesTheBruteForceOnTheBundledMaps) {
  for (const char* name : {"city", "park", "sky", "studio", "furnace"}) {
    SCOPED_TRACE(name);
    const std::string path = test::sourcePath(std::string("envmaps/") + name + ".exr");
    ImageRGB map = loadImage(path).image;
    sanitiseEnvironment(map, path);
    expectMatchesBruteForce(map, fibonacciSphere(64), 5e-5);
  }
}

TEST(FastReference, MatchesTheBruteForceOnALargeMap) {
  // studio at 2048 x 1024 (each texel 4 x 4): there the pyramid takes whole blocks across
  // the horizon (irradiance_reference.h), which at 512 x 256 it hardly does.
  const std::string path = test::sourcePath("envmaps/studio.exr");
  ImageRGB small = loadImage(path).image;
  sanitiseEnvironment(small, path);
  ImageRGB map(4 * small.width, 4 * small.height);
  for (int j = 0; j < map.height; ++j)
    for (int i = 0; i < map.width; ++i) map.at(i, j) = small.at(i / 4, j / 4);
  expectMatchesBruteForce(map, fibonacciSphere(32), 5e-5);
}

TEST(FastReference, MatchesTheBruteForceUnderASunOnTheHorizon) {
  // A 2-degree sun of radiance 2000 on a background of 0.5 (most of the flux in the sun),
  // and normals whose horizon passes through the sun: the texels the horizon crosses are
  // the sun's, where the split matters.
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 0.7, -0.4));
  ImageRGB map(512, 256, glm::vec3(0.5f));
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 512; ++i)
      if (glm::dot(latlong::pixelCentreDirection(i, j, 512, 256), axis) >=
          std::cos(2.0 * pi / 180.0))
        map.at(i, j) = glm::vec3(2000.0f);
  std::vector<glm::dvec3> normals = fibonacciSphere(64);
  const glm::dvec3 t1 = glm::normalize(glm::cross(axis, glm::dvec3(0, 0, 1))),
                   t2 = glm::cross(axis, t1);
  for (int k = 0; k < 64; ++k) {  // normals at 85..95 degrees from the sun
    const double a = 2.0 * pi * k / 64, tilt = (85.0 + 10.0 * (k % 9) / 8.0) * pi / 180.0;
    normals.push_back(glm::normalize(std::cos(tilt) * axis +
                                     std::sin(tilt) * (std::cos(a) * t1 + std::sin(a) * t2)));
  }
  expectMatchesBruteForce(map, normals, 5e-5);
}

// The bake's normals come in antipodal pairs (antipodalFibonacciSphere) and the reference
// walks only half of them: the other half, E(-n) = E(n) - n . S, is what walking each one
// alone gives, and matches the brute force as the walked ones do.
TEST(FastReference, PairedNormalsTakeTheirOppositesFromTheFirstMoment) {
  for (const char* name : {"park", "studio"}) {
    SCOPED_TRACE(name);
    const std::string path = test::sourcePath(std::string("envmaps/") + name + ".exr");
    ImageRGB map = loadImage(path).image;
    sanitiseEnvironment(map, path);
    for (int n : {64, 65}) {
      const std::vector<glm::dvec3> normals = antipodalFibonacciSphere(n);
      const std::vector<glm::dvec3> paired = hierarchicalIrradiance(map, normals);
      ASSERT_EQ(paired.size(), std::size_t(n));
      const double mean = meanLuminance(paired);
      for (int k = 0; k < n; ++k) {
        const glm::dvec3 alone = hierarchicalIrradiance(map, {normals[k]})[0];
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(paired[k][c], alone[c], 1e-9 * mean) << k;
      }
    }
    expectMatchesBruteForce(map, antipodalFibonacciSphere(64), 5e-5);
  }
}

// Pairs, unit length, and as even a cover of the sphere as the Fibonacci lattice's: no
// direction farther from the nearest normal than 1.2x the lattice's own farthest.
TEST(FastReference, AntipodalNormalsArePairedAndCoverTheSphere) {
  const auto coverRadius = [](const std::vector<glm::dvec3>& set) {
    double worst = 1.0;  // the smallest, over probe directions, of the largest cosine
    for (const glm::dvec3& d : fibonacciSphere(20000)) {
      double best = -1.0;
      for (const glm::dvec3& n : set) best = std::max(best, glm::dot(d, n));
      worst = std::min(worst, best);
    }
    return std::acos(worst);
  };
  for (int n : {16, 17, 256}) {
    const std::vector<glm::dvec3> set = antipodalFibonacciSphere(n);
    ASSERT_EQ(set.size(), std::size_t(n));
    const int upper = (n + 1) / 2;
    for (int k = 0; k < n; ++k) EXPECT_NEAR(glm::length(set[k]), 1.0, 1e-12);
    for (int k = 0; k < n / 2; ++k) EXPECT_EQ(set[upper + k], -set[k]);
    EXPECT_LE(coverRadius(set), 1.2 * coverRadius(fibonacciSphere(n))) << n;
  }
}

TEST(FastReference, ReportsProgressAndNamesItsKinds) {
  const ImageRGB map(32, 16, glm::vec3(1.0f));
  // Every normal reported, in steps, whether all are walked or (paired) half of them.
  for (const std::vector<glm::dvec3>& normals :
       {fibonacciSphere(200), antipodalFibonacciSphere(301)}) {
    std::size_t last = 0, calls = 0;
    referenceIrradiance(ReferenceKind::Fast, map, normals, [&](std::size_t done, std::size_t all) {
      EXPECT_EQ(all, normals.size());
      EXPECT_GT(done, last);
      last = done;
      ++calls;
    });
    EXPECT_EQ(last, normals.size());
    EXPECT_GE(calls, 2u);
  }
  EXPECT_EQ(parseReferenceKind("brute"), ReferenceKind::BruteForce);
  EXPECT_EQ(referenceKindName(parseReferenceKind("fast")), "fast");
  EXPECT_THROW(parseReferenceKind("exact"), Error);
}

}  // namespace
}  // namespace envlight::sh
