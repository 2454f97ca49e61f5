// "No ringing by default" on maps made to ring, not only the bundled ones: a sun 10^4 x
// the mean of a dim sky, a thin bright strip window, a black room with one softbox. The
// default `envlight bake MAP --out DIR` (order and lights auto, window auto), `--order 2`,
// `--order auto` without lights and with them keep the reconstructed radiance >= -1 % of
// the map's mean radiance everywhere, per channel (the residual's exact minimum over the
// sphere, sh/sphere_minimum.h; extracted lights only add radiance), while pure SH at order
// 2 with `--window none` gives the raw projection, which rings well below that on every
// one of them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>

#include "envlight/core/image.h"
#include "envlight/core/image_io.h"
#include "envlight/core/latlong.h"
#include "envlight/sh/sh_json.h"
#include "envlight/sh/sphere_minimum.h"
#include "tests/cli/cli_run.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

using std::numbers::pi;

constexpr int kWidth = 256, kHeight = 128;
constexpr double kDeg = pi / 180.0;

struct Map {
  std::string name;
  std::function<glm::dvec3(const glm::dvec3&)> radiance;  // of a direction
};

// Elevation above the horizon (+Y is up) and azimuth (the lat-long map's, atan2(x, -z)).
double elevation(const glm::dvec3& d) {
  return std::asin(std::clamp(d.y, -1.0, 1.0));
}
double azimuth(const glm::dvec3& d) {
  return std::atan2(d.x, -d.z);
}

std::vector<Map> maps() {
  const glm::dvec3 sunAxis(std::cos(30 * kDeg) * std::sin(40 * kDeg), std::sin(30 * kDeg),
                           -std::cos(30 * kDeg) * std::cos(40 * kDeg));
  return {
      // A dim sky (mean about 0.02), its sun a 1.5-degree disk 10^4 x that, warm.
      {"sun",
       [=](const glm::dvec3& d) {
         if (glm::dot(d, sunAxis) > std::cos(1.5 * kDeg)) return glm::dvec3(1.0, 0.9, 0.75) * 200.0;
         return d.y > 0.0 ? glm::dvec3(0.02, 0.025, 0.035) * (1.0 + d.y) : glm::dvec3(0.008);
       }},
      // A room of radiance 0.05, a 3 x 60 degree strip window 4000 x brighter.
      {"strip",
       [](const glm::dvec3& d) {
         const double e = elevation(d), a = azimuth(d);
         if (e > 10 * kDeg && e < 13 * kDeg && std::abs(a) < 30 * kDeg) return glm::dvec3(200.0);
         return glm::dvec3(0.05);
       }},
      // Black but for one 20 x 20 degree softbox.
      {"softbox",
       [](const glm::dvec3& d) {
         const double e = elevation(d), a = azimuth(d);
         if (e > 20 * kDeg && e < 40 * kDeg && std::abs(a - 90 * kDeg) < 10 * kDeg)
           return glm::dvec3(20.0);
         return glm::dvec3(0.0);
       }},
  };
}

// The map, and its mean radiance per channel with the texels' exact solid angles.
ImageRGB render(const Map& map, glm::dvec3& mean) {
  ImageRGB image(kWidth, kHeight);
  mean = glm::dvec3(0.0);
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i) {
      const glm::dvec3 l = map.radiance(latlong::pixelCentreDirection(i, j, kWidth, kHeight));
      image.at(i, j) = glm::vec3(l);
      mean +=
          glm::dvec3(image.at(i, j)) * latlong::rowTexelSolidAngle(j, kWidth, kHeight) / (4.0 * pi);
    }
  return image;
}

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The lowest reconstructed radiance of the bake in `out`, per channel, over the mean.
glm::dvec3 lowestOverMean(const std::filesystem::path& out, const glm::dvec3& mean) {
  const sh::ShFile file = sh::readShJson(readText(out / "sh.json"), "sh.json");
  return sh::minimumPerChannel(file.model.windowedResidual()) / mean;
}

TEST(BakeRinging, DefaultAndAutoBakesStayAboveMinusOnePercentOfTheMeanOnMapsMadeToRing) {
  const auto dir = test::scratchDir();
  for (const Map& map : maps()) {
    glm::dvec3 mean;
    const ImageRGB image = render(map, mean);
    const std::string path = (dir / (map.name + ".exr")).string();
    writeLinearImage(path, image);
    const auto bake = [&](const std::string& name, const std::string& options) {
      const std::filesystem::path out = dir / (map.name + "-" + name);
      const test::CliRun r = test::runCli("bake " + path + options +
                                          " --format latlong --size 8 -q --out " + out.string());
      EXPECT_EQ(r.exitCode, 0) << map.name << " " << name << "\n" << r.output;
      const glm::dvec3 lowest = lowestOverMean(out, mean);
      std::printf("%s %s: lowest radiance / mean %.4f %.4f %.4f\n", map.name.c_str(), name.c_str(),
                  lowest.r, lowest.g, lowest.b);
      return lowest;
    };
    // Pure SH at order 2, not windowed: it does ring.
    const glm::dvec3 raw = bake("raw", " --order 2 --extract-lights 0 --window none");
    EXPECT_LT(std::min({raw.r, raw.g, raw.b}), -0.05) << map.name;
    // The default is the auto order and lights; the window's default is auto at any order.
    for (const auto& [name, options] : {std::pair<std::string, std::string>{"default", ""},
                                        {"order-2", " --order 2 --extract-lights 0"},
                                        {"auto", " --order auto --extract-lights 0"},
                                        {"auto-lights", " --order auto --extract-lights auto"}}) {
      // The window search holds the floor to within 1e-9 of the mean (sh/window.h,
      // autoWindow): the bake aims at the floor itself, so it lands on it (-0.0100).
      const glm::dvec3 lowest = bake(name, options);
      for (int c = 0; c < 3; ++c)
        EXPECT_GE(lowest[c], -0.01 - 1e-9) << map.name << " " << name << " " << c;
    }
    // The default bake is the auto one: the same order, lights and coefficients.
    const auto model = [&](const std::string& name) {
      return sh::readShJson(readText(dir / (map.name + "-" + name) / "sh.json"), "sh.json").model;
    };
    const sh::LightingModel byDefault = model("default"), automatic = model("auto-lights");
    EXPECT_EQ(byDefault.residual.order, automatic.residual.order) << map.name;
    EXPECT_EQ(byDefault.lights.size(), automatic.lights.size()) << map.name;
    // To the bit: the projection sums in a fixed order (sh/src/project.cpp), so the same
    // command gives the same bake; it once chose order 1 or 4 for the strip from run to run.
    EXPECT_EQ(byDefault.residual.coeffs, automatic.residual.coeffs) << map.name;
  }
}

}  // namespace
}  // namespace envlight
