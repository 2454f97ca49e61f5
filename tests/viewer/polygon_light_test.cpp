// Rect lights in the viewer: made and edited by script commands, kept by the settings, and
// turned with the environment when extracted from it, their irradiance Lambert's exact one.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "environment_model.h"
#include "envlight/core/error.h"
#include "envlight/sh/polygon_light.h"
#include "polygon_lights.h"
#include "script.h"
#include "settings.h"
#include "tests/test_paths.h"

namespace envlight::view {
namespace {

ScriptLine line(std::vector<std::string> words) {
  return {"t.txt", 1, std::move(words)};
}

// Irradiance under the centre of a parallel square of half side a at height h facing the
// receiver (Howell's catalogue, C-11, four corner rectangles): E = pi L F.
double squareIrradiance(double radiance, double a, double h) {
  const double x = a / h, s = std::sqrt(1.0 + x * x);
  return 4.0 * radiance * x / s * std::atan(x / s);
}

TEST(ViewerPolygonLights, ScriptMakesAndMovesARectWithItsExactIrradiance) {
  ViewState s;
  applyCommand(line({"light", "rect", "pos=0,2,0", "u=0.25,0,0", "v=0,0,0.25", "intensity=3"}), s);
  ASSERT_EQ(s.lights.size(), 1u);
  const sh::Light rect = s.lights[0];
  ASSERT_EQ(rect.type, sh::LightType::Polygon);
  ASSERT_EQ(rect.vertices.size(), 4u);
  EXPECT_EQ(polygonCentre(rect), glm::dvec3(0.0, 2.0, 0.0));
  const glm::dvec3 up(0.0, 1.0, 0.0);
  EXPECT_NEAR(sh::exactIrradiance(rect, glm::dvec3(0.0), up).g, squareIrradiance(3.0, 0.25, 2.0),
              1e-12);
  applyCommand(line({"light-edit", "0", "pos=1,2,0"}), s);  // moved by +1 along x
  const sh::Light& moved = s.lights[0];
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(moved.vertices[i], rect.vertices[i] + glm::dvec3(1.0, 0.0, 0.0)) << i;
  EXPECT_NEAR(sh::exactIrradiance(moved, {1.0, 0.0, 0.0}, up).g, squareIrradiance(3.0, 0.25, 2.0),
              1e-12);
  // Seen from above, its back: nothing.
  EXPECT_EQ(sh::exactIrradiance(moved, {1.0, 3.0, 0.0}, up).g, 0.0);
  EXPECT_THROW(applyCommand(line({"light", "rect", "u=1,0,0", "v=2,0,0"}), s), Error);
}

TEST(ViewerPolygonLights, SettingsKeepAPolygonsCorners) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "envlight" / "view.json").string();
  ViewState s;
  applyCommand(line({"light", "rect", "pos=0,3,1", "u=0.5,0,0", "v=0,0,0.2"}), s);
  saveSettings(path, s);
  ViewState back;
  std::vector<std::string> warnings;
  loadSettings(path, back, warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(back.lights.size(), 1u);
  EXPECT_EQ(back.lights[0].type, sh::LightType::Polygon);
  EXPECT_TRUE(back.lights[0].rect);
  EXPECT_EQ(back.lights[0].vertices, s.lights[0].vertices);
  EXPECT_EQ(back.lights[0].rectAxes[1], glm::dvec3(0.0, 0.0, 0.2));
}

TEST(ViewerPolygonLights, AnExtractedRectTurnsWithTheEnvironment) {
  EnvironmentModel model;
  model.residual = sh::ShRgb(0);
  sh::Light rect;  // a distant rect of directions about (0.6, 0.8, 0)
  rect.intensity = 2.0;
  sh::setRectCorners(rect, {0.6, 0.8, 0.0}, {0.0, 0.0, 0.1}, {-0.08, 0.06, 0.0});
  model.extracted = {rect};
  const sh::LightingModel a = lightingFor(model, 0.0f, 1.0f, {});
  const sh::LightingModel b = lightingFor(model, 90.0f, 1.0f, {});
  // +90 degrees about +Y takes d to (d.z, d.y, -d.x): the corners follow, and so does the
  // irradiance on a normal turned with them.
  for (std::size_t i = 0; i < 4; ++i) {
    const glm::dvec3 d = a.lights[0].vertices[i];
    EXPECT_NEAR(glm::length(b.lights[0].vertices[i] - glm::dvec3(d.z, d.y, -d.x)), 0.0, 1e-12);
  }
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.5, 0.7, 0.2));
  const double ea = a.irradiance(n).g, eb = b.irradiance({n.z, n.y, -n.x}).g;
  EXPECT_GT(ea, 0.0);
  EXPECT_NEAR(eb, ea, 1e-9 * ea);
}

}  // namespace
}  // namespace envlight::view
