// The display transform: known answers on the CPU (the sRGB curve, exposure, gamma, Raw
// as identity, ACES compressing highlights) and the GPU path equal to the CPU within 1/255.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/common.hpp>

#include "envlight/color/display_transform.h"
#include "envlight/color/gpu_display_transform.h"
#include "envlight/gl/context.h"
#include "tests/test_paths.h"

namespace envlight::color {
namespace {

// IEC 61966-2-1 inverse EOTF: the known answer for the "Standard (sRGB)" view.
float srgbEncode(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// Grey and coloured ramps from 1e-4 to 64, plus negatives and pure primaries.
ImageRGB testImage() {
  ImageRGB image(64, 8);
  for (int x = 0; x < 64; ++x) {
    const float v = 1e-4f * std::pow(64.0f / 1e-4f, float(x) / 63.0f);
    image.at(x, 0) = glm::vec3(v);
    image.at(x, 1) = glm::vec3(v, 0.5f * v, 0.1f * v);
    image.at(x, 2) = glm::vec3(0.05f * v, v, 0.3f * v);
    image.at(x, 3) = glm::vec3(0.2f * v, 0.1f * v, v);
    image.at(x, 4) = glm::vec3(v, 0.0f, 0.0f);
    image.at(x, 5) = glm::vec3(0.0f, 0.0f, v);
    image.at(x, 6) = glm::vec3(-0.01f * v, v, 0.5f * v);
    image.at(x, 7) = glm::vec3(float(x) / 63.0f);
  }
  return image;
}

TEST(DisplayTransform, StandardViewIsTheSrgbCurve) {
  const ImageRGB in = testImage();
  const ImageRGB out =
      applyDisplayTransform(ColorConfig::builtin(), {.view = "Standard (sRGB)"}, in);
  for (int x = 0; x < in.width; ++x) {
    for (int y : {0, 7}) {
      EXPECT_NEAR(out.at(x, y).x, srgbEncode(in.at(x, y).x), 2e-4f) << x << "," << y;
      EXPECT_NEAR(out.at(x, y).y, srgbEncode(in.at(x, y).y), 2e-4f) << x << "," << y;
    }
  }
}

TEST(DisplayTransform, ExposureDoublesAndGammaIsAPower) {
  const ColorConfig config = ColorConfig::builtin();
  const ImageRGB in = testImage();
  const ImageRGB plain = applyDisplayTransform(config, {}, in);
  ImageRGB doubled = in;
  for (glm::vec3& p : doubled.pixels) p *= 2.0f;
  const ImageRGB exposed = applyDisplayTransform(config, {.exposureEv = 1.0f}, in);
  const ImageRGB reference = applyDisplayTransform(config, {}, doubled);
  const ImageRGB gamma = applyDisplayTransform(config, {.gamma = 2.2f}, in);
  for (std::size_t i = 0; i < in.pixels.size(); ++i) {
    EXPECT_NEAR(exposed.pixels[i].x, reference.pixels[i].x, 1e-5f);
    EXPECT_NEAR(gamma.pixels[i].y, std::pow(plain.pixels[i].y, 1.0f / 2.2f), 1e-4f);
  }
}

TEST(DisplayTransform, RawIsIdentityClamped) {
  const ImageRGB in = testImage();
  const ImageRGB out = applyDisplayTransform(ColorConfig::builtin(), {.view = "Raw"}, in);
  for (std::size_t i = 0; i < in.pixels.size(); ++i) {
    EXPECT_EQ(out.pixels[i], glm::clamp(in.pixels[i], glm::vec3(0.0f), glm::vec3(1.0f)));
  }
}

TEST(DisplayTransform, AcesCompressesHighlightsInsteadOfClipping) {
  const ImageRGB in = testImage();
  const ImageRGB aces =
      applyDisplayTransform(ColorConfig::builtin(), {.view = "ACES 1.0 SDR-video"}, in);
  // Monotonic in the grey ramp, below white at 4x diffuse white, and mid grey lands in
  // the middle of the display range (ACES 1.0 puts 0.18 at about 0.39 on sRGB).
  for (int x = 1; x < in.width; ++x) EXPECT_GE(aces.at(x, 0).x, aces.at(x - 1, 0).x);
  ImageRGB probe(2, 1);
  probe.at(0, 0) = glm::vec3(0.18f);
  probe.at(1, 0) = glm::vec3(4.0f);
  const ImageRGB p =
      applyDisplayTransform(ColorConfig::builtin(), {.view = "ACES 1.0 SDR-video"}, probe);
  EXPECT_GT(p.at(0, 0).x, 0.3f);
  EXPECT_LT(p.at(0, 0).x, 0.5f);
  EXPECT_LT(p.at(1, 0).x, 0.99f);
}

TEST(GpuDisplayTransform, EqualsTheCpuPathWithin1Over255ForEveryView) {
  auto context = gl::createHeadlessContext();
  const ColorConfig config = ColorConfig::builtin();
  const ImageRGB in = testImage();
  std::vector<ViewSettings> cases;
  for (const std::string& view : config.views("sRGB")) cases.push_back({.view = view});
  cases.push_back({.view = "ACES 1.0 SDR-video", .look = "ACES 1.3 Reference Gamut Compression"});
  cases.push_back({.view = "Standard (sRGB)", .exposureEv = -2.5f, .gamma = 1.8f});
  for (const ViewSettings& s : cases) {
    const ImageRGB cpu = applyDisplayTransform(config, s, in);
    const GpuDisplayTransform gpu(config, s);
    const ImageRGB onGpu = gpu.apply(in);
    ASSERT_EQ(onGpu.width, cpu.width);
    float worst = 0.0f;
    for (std::size_t i = 0; i < cpu.pixels.size(); ++i) {
      const glm::vec3 d = glm::abs(onGpu.pixels[i] - cpu.pixels[i]);
      worst = std::max({worst, d.x, d.y, d.z});
    }
    EXPECT_LE(worst, 1.0f / 255.0f) << s.view << " look '" << s.look << "'";
    EXPECT_EQ(gpu.settings().display, "sRGB");
  }
}

float worstDifference(const ImageRGB& a, const ImageRGB& b) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < b.pixels.size(); ++i) {
    const glm::vec3 d = glm::abs(a.pixels[i] - b.pixels[i]);
    worst = std::max({worst, d.x, d.y, d.z});
  }
  return worst;
}

// Exposure and gamma through OCIO's dynamic properties (no rebuild) against a processor
// built afresh with those values fixed, on the CPU and the GPU, for a curve-less view and
// a tone-mapped one.
TEST(DisplayTransform, DynamicExposureAndGammaEqualAFreshlyBuiltProcessor) {
  auto context = gl::createHeadlessContext();
  const ColorConfig config = ColorConfig::builtin();
  const ImageRGB in = testImage();
  for (const std::string view : {"Standard (sRGB)", "ACES 1.0 SDR-video"}) {
    CpuDisplayTransform cpu(config, {.view = view});
    GpuDisplayTransform gpu(config, {.view = view});
    for (const auto& [ev, gamma] :
         {std::pair{-2.5f, 1.0f}, {1.25f, 2.2f}, {0.0f, 0.6f}, {-6.0f, 1.0f}}) {
      cpu.setExposure(ev);
      cpu.setGamma(gamma);
      gpu.setExposure(ev);
      gpu.setGamma(gamma);
      const ViewSettings fixed{.view = view, .exposureEv = ev, .gamma = gamma};
      const ImageRGB fresh = applyDisplayTransform(config, fixed, in);
      EXPECT_LE(worstDifference(cpu.apply(in), fresh), 1e-5f)
          << view << " ev " << ev << " gamma " << gamma;
      EXPECT_LE(worstDifference(gpu.apply(in), GpuDisplayTransform(config, fixed).apply(in)), 1e-5f)
          << view << " ev " << ev << " gamma " << gamma;
      EXPECT_EQ(cpu.settings().exposureEv, ev);
    }
    // The property does change the picture (the test would pass on a constant).
    cpu.setExposure(0.0f);
    const ImageRGB base = cpu.apply(in);
    cpu.setExposure(2.0f);
    EXPECT_GT(worstDifference(cpu.apply(in), base), 0.05f);
  }
}

}  // namespace
}  // namespace envlight::color
