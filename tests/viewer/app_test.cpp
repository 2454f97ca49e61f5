// The viewer's window-free parts: script commands, settings round trip and corruption,
// the orbit camera, the environment model's rotation and a bake read as the lighting.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <glm/geometric.hpp>

#include "auto_quality_setting.h"
#include "environment_model.h"
#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "envlight/occlusion/auto_quality.h"
#include "envlight/occlusion/scenes.h"
#include "envlight/sh/quality.h"
#include "envlight/sh/sh_json.h"
#include "orbit_camera.h"
#include "scene_source.h"
#include "script.h"
#include "settings.h"
#include "tests/test_paths.h"

namespace envlight::view {
namespace {

ScriptLine line(std::vector<std::string> words) {
  return {"t.txt", 1, std::move(words)};
}

TEST(Script, CommandsEditTheState) {
  ViewState s;
  applyCommand(line({"mode", "ao"}), s);
  EXPECT_EQ(s.mode, ViewMode::Ao);
  applyCommand(line({"env-rotate", "370"}), s);
  EXPECT_FLOAT_EQ(s.envRotationDegrees, 10.0f);
  applyCommand(line({"light", "spot", "pos=0,3,0", "dir=0,-2,0", "angle=20", "color=1,0.5,0",
                     "intensity=7"}),
               s);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, sh::LightType::Spot);
  EXPECT_EQ(s.lights[0].spotAxis, glm::dvec3(0, -1, 0));  // normalised
  EXPECT_NEAR(s.lights[0].coneAngle, 20.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_EQ(s.lights[0].intensity, 7.0);
  applyCommand(line({"light-edit", "0", "intensity=2"}), s);
  EXPECT_EQ(s.lights[0].intensity, 2.0);
  applyCommand(line({"view", "Standard", "(sRGB)"}), s);
  EXPECT_EQ(s.display.view, "Standard (sRGB)");
  applyCommand(line({"camera", "orbit", "45", "-30"}), s);
  EXPECT_EQ(s.camera.azimuth, 45.0f);
  applyCommand(line({"split", "reference", "0.3"}), s);
  EXPECT_EQ(s.compare, CompareKind::Split);
  EXPECT_EQ(s.compareMode, ViewMode::Reference);
  EXPECT_EQ(applyCommand(line({"frames", "7"}), s).count, 7);
  EXPECT_EQ(applyCommand(line({"screenshot", "a.png"}), s).kind, ScriptAction::Screenshot);
  applyCommand(line({"quality", "2%"}), s);
  EXPECT_FLOAT_EQ(s.occlusion.autoTolerance, 0.02f);
  applyCommand(line({"quality", "off"}), s);
  EXPECT_EQ(s.occlusion.autoTolerance, 0.0f);
}

// "auto": the viewer takes auto_quality.h's choice for the mesh, as `envlight render
// --quality` does, and leaves the settings alone when off. The choice is timed, so the
// test checks the rule, not one configuration: what the settings hold is the cheapest of
// the measured candidates that meet the tolerance.
TEST(AutoQuality, TheViewerTakesTheLibrarysChoiceForTheMesh) {
  const Mesh torus = makeTorus();
  OcclusionSettings settings;
  settings.lod = 0.77f;
  settings.directions = 49;
  EXPECT_FALSE(applyAutoQuality(settings, torus, torus.positions));
  EXPECT_EQ(settings.lod, 0.77f);
  EXPECT_EQ(settings.directions, 49);
  settings.autoTolerance = 0.02f;
  const std::optional<OcclusionQualityChoice> choice =
      applyAutoQuality(settings, torus, torus.positions);
  ASSERT_TRUE(choice);
  EXPECT_EQ(settings.lod, choice->lod);
  EXPECT_EQ(settings.directions, choice->directions);
  ASSERT_TRUE(choice->met) << describe(*choice);
  EXPECT_LE(choice->meanError, 0.02);
  for (const OcclusionCandidate& c : choice->candidates) {
    if (c.meanError <= 0.02) {
      EXPECT_LE(choice->ms, c.ms) << "lod " << c.lod << ", " << c.directions << " directions";
    }
  }
}

TEST(Script, BadArgumentsAreUsageErrors) {
  ViewState s;
  for (const auto& words :
       std::vector<std::vector<std::string>>{{"mode"},
                                             {"mode", "x"},
                                             {"dirs", "0"},
                                             {"dirs", "2.5"},
                                             {"lod", "abc"},
                                             {"light", "laser"},
                                             {"light", "directional", "dir=0,0,0"},
                                             {"light", "directional", "colour=-1,0,0"},
                                             {"light-remove", "0"},
                                             {"camera", "spin"},
                                             {"camera", "orbit", "0", "95"},
                                             {"combine", "max"},
                                             {"window", "box"},
                                             {"frames", "0"},
                                             {"quality", "150%"},
                                             {"quality"},
                                             {"nonsense"}}) {
    EXPECT_THROW(applyCommand(line(words), s), Error) << words[0];
  }
}

TEST(Script, LoadNamesTheLineOfTheFirstBadCommand) {
  const auto dir = test::scratchDir();
  std::ofstream(dir / "s.txt") << "# c\n\nmode aniso  # ok\nexposure 1e9\n";
  try {
    loadScript((dir / "s.txt").string(), ViewState{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.subject(), (dir / "s.txt").string() + ":4");
  }
}

TEST(Settings, RoundTripAndCorruption) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "envlight" / "view.json").string();
  ViewState s;
  s.mode = ViewMode::Ao;
  s.envRotationDegrees = 33.0f;
  s.display.view = "Raw";
  s.occlusion.directions = 24;
  s.camera.azimuth = -12.0f;
  applyCommand(line({"order", "3"}), s);  // by hand: auto, the default, is left
  applyCommand(line({"light", "point", "pos=1,2,3", "intensity=5"}), s);
  saveSettings(path, s);
  ViewState back;
  std::vector<std::string> warnings;
  loadSettings(path, back, warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(back.mode, ViewMode::Ao);
  EXPECT_EQ(back.envRotationDegrees, 33.0f);
  EXPECT_EQ(back.display.view, "Raw");
  EXPECT_EQ(back.occlusion.directions, 24);
  EXPECT_EQ(back.camera.azimuth, -12.0f);
  EXPECT_FALSE(back.env.automatic);
  EXPECT_EQ(back.env.order, 3);
  ASSERT_EQ(back.lights.size(), 1u);
  EXPECT_EQ(back.lights[0].position, glm::dvec3(1, 2, 3));

  std::ofstream(path) << "{\"mode\": \"shiny\", \"dirs\": 3, \"order\": \"x\", \"lod\": 0.5}";
  ViewState partial;
  warnings.clear();
  loadSettings(path, partial, warnings);
  EXPECT_EQ(warnings.size(), 2u);  // mode and order; unknown keys are ignored
  EXPECT_EQ(partial.mode, ViewMode::Aniso);
  EXPECT_EQ(partial.occlusion.lod, 0.5f);

  std::ofstream(path) << "not json";
  warnings.clear();
  loadSettings(path, partial, warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("using the defaults"), std::string::npos);
}

TEST(OrbitCamera, FramesTheMeshAndZoomAndPanMoveIt) {
  Bounds b;
  b.min = glm::vec3(-1.0f);
  b.max = glm::vec3(1.0f);
  OrbitPose pose;
  const viewer::Camera framed = cameraFor(pose, b);
  EXPECT_NEAR(glm::length(framed.target - b.centre()), 0.0f, 1e-6f);
  zoomBy(pose, 3.0f);
  const viewer::Camera zoomed = cameraFor(pose, b);
  EXPECT_LT(glm::length(zoomed.eye - zoomed.target), glm::length(framed.eye - framed.target));
  panBy(pose, 100.0f, 0.0f, 500);
  EXPECT_GT(glm::length(cameraFor(pose, b).target - b.centre()), 0.1f);
  frameMesh(pose);
  EXPECT_NEAR(glm::length(cameraFor(pose, b).eye - framed.eye), 0.0f, 1e-4f);
}

TEST(EnvironmentModel, RotationTurnsTheLightingAndTheExtractedLights) {
  ImageRGB map = loadImage(test::sourcePath("envmaps/sky.exr")).image;
  for (glm::vec3& p : map.pixels) p = glm::max(p, glm::vec3(0.0f));
  EnvironmentSettings settings;
  settings.order = 3;
  settings.extractLights = 1;
  const EnvironmentModel model =
      buildEnvironment(map, settings, computeAccuracyReference(map, "sky", 32));
  ASSERT_EQ(model.extracted.size(), 1u);
  EXPECT_GT(model.accuracyNormals, 0);
  const sh::LightingModel a = lightingFor(model, 0.0f, 1.0f, {});
  const sh::LightingModel b = lightingFor(model, 90.0f, 2.0f, {});
  // Turning by +90 degrees about +Y (right-handed) takes direction d to R d: the light
  // and the SH follow, and the intensity scales both.
  const glm::dvec3 d = a.lights[0].direction;
  const glm::dvec3 rd(d.z, d.y, -d.x);
  EXPECT_NEAR(glm::length(b.lights[0].direction - rd), 0.0, 1e-9);
  EXPECT_NEAR(b.lights[0].intensity, 2.0 * a.lights[0].intensity, 1e-9);
  const glm::dvec3 n(0.3, 0.5, 0.8);
  const glm::dvec3 rn(n.z, n.y, -n.x);
  const glm::dvec3 ea = a.irradiance(glm::normalize(n)), eb = b.irradiance(glm::normalize(rn));
  EXPECT_NEAR(eb.g, 2.0 * ea.g, 1e-6 * ea.g);
}

// `order auto` (the panel's "auto" box) is the bake's own choice for the map shown, as
// `envlight bake --order auto --extract-lights auto` makes it (sh::chooseQuality at its
// defaults): on an interior lit through windows, its windows as rect lights, which the
// order, window and extract settings cannot give; `order N` goes back to them.
TEST(EnvironmentModel, AutoIsTheBakesOwnChoice) {
  ImageRGB map = loadImage(test::sourcePath("envmaps/studio.exr")).image;
  for (glm::vec3& p : map.pixels) p = glm::max(p, glm::vec3(0.0f));
  ViewState s;
  EXPECT_TRUE(s.env.automatic);  // the default, as `envlight bake`'s
  applyCommand(line({"extract", "2"}), s);
  EXPECT_FALSE(s.env.automatic);  // a setting by hand leaves it
  applyCommand(line({"order", "auto"}), s);
  ASSERT_TRUE(s.env.automatic);
  applyCommand(line({"window", "hann"}), s);
  EXPECT_FALSE(s.env.automatic);
  applyCommand(line({"order", "auto"}), s);
  const EnvironmentModel model = buildEnvironment(map, s.env, {});
  const sh::QualityChoice choice = sh::chooseQuality(map, sh::QualityRequest{});
  EXPECT_EQ(model.settings.order, choice.order);
  // To the bit: the projection sums in a fixed order (sh/src/project.cpp).
  EXPECT_EQ(model.residual.coeffs, choice.model.residual.coeffs);
  EXPECT_EQ(model.window, choice.model.window);
  ASSERT_EQ(model.extracted.size(), choice.model.lights.size());
  ASSERT_FALSE(model.extracted.empty());
  bool anyRect = false;
  for (std::size_t k = 0; k < model.extracted.size(); ++k) {
    EXPECT_LT(glm::length(model.extracted[k].direction - choice.model.lights[k].direction), 1e-9);
    anyRect = anyRect || model.extracted[k].rect;
  }
  EXPECT_TRUE(anyRect);  // studio's softbox, which the sphere-light extraction cannot give
  EXPECT_NE(model.choice.find("extracted light"), std::string::npos) << model.choice;
  applyCommand(line({"order", "3"}), s);
  EXPECT_FALSE(s.env.automatic);
  EXPECT_EQ(buildEnvironment(map, s.env, {}).residual.order, 3);
  EXPECT_THROW(applyCommand(line({"order", "automatic"}), s), Error);
}

// A bake (`envlight-view --sh`, the script's `sh`) stands for the map's projection whole:
// the viewer lights every normal as the file's own model does, a distant rect among its
// lights, whatever the order, window and extract settings say; turning the map turns the
// bake's lights with it; `sh none` goes back to the map. A file that is no bake is an input
// error naming it, and `lights FILE` takes a lights.json's lights as the user lights.
TEST(EnvironmentModel, ABakeIsTheLightingAsItsFileHoldsIt) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("envlight-view-bake-" + std::to_string(::getpid()));
  fs::create_directories(dir / "bake");
  glm::dvec3 probe;
  const std::string lightsJson = R"({"lights": [
    {"type": "rect", "distant": true, "center": [0.3, 0.9, 0.3],
     "axes": [[0.2, 0, -0.2], [0.09, -0.06, 0.09]], "intensity": 40},
    {"type": "directional", "direction": [-1, 0.2, 0], "intensity": 2}]})";
  sh::ShFile file;
  file.model.residual = sh::ShRgb(2);
  for (std::size_t c = 0; c < file.model.residual.coeffs.size(); ++c)
    file.model.residual.coeffs[c] =
        glm::dvec3(c == 0 ? 1.0 : 0.1 / double(c), 0.2, 0.05 * double(c));
  file.model.lights = sh::parseLightsJson(lightsJson, "l.json", probe);
  file.sourceFile = "the-map.exr";
  std::ofstream(dir / "bake" / "sh.json") << sh::toShJson(file);
  std::ofstream(dir / "lights.json") << lightsJson;
  std::ofstream(dir / "bad.json") << "{\"format\": \"envlight-sh\", \"order\": 2,";

  ViewState s;
  s.env.automatic = false;  // the settings by hand...
  s.env.order = 6;          // ...and the bake's order 2 wins
  s.env.extractLights = 4;
  applyCommand(line({"sh", (dir / "bake").string()}), s);  // a bake's folder: its sh.json
  EXPECT_EQ(s.env.bake, (dir / "bake" / "sh.json").string());
  const ImageRGB map(32, 16, glm::vec3(0.5f));
  const EnvironmentModel model =
      buildEnvironment(map, s.env, computeAccuracyReference(map, "flat", 32));
  EXPECT_EQ(model.residual.order, 2);
  EXPECT_EQ(model.bakeSource, "the-map.exr");
  ASSERT_EQ(model.extracted.size(), 2u);
  EXPECT_TRUE(model.extracted[0].rect);
  const sh::LightingModel a = lightingFor(model, 0.0f, 1.0f, {});
  const sh::LightingModel b = lightingFor(model, 90.0f, 1.0f, {});
  for (const glm::dvec3& n : sh::fibonacciSphere(64)) {
    const glm::dvec3 want = file.model.irradiance(n);
    EXPECT_NEAR(a.irradiance(n).g, want.g, 1e-9 * (1.0 + want.g));
    const glm::dvec3 rn(n.z, n.y, -n.x);  // +90 degrees about +Y
    EXPECT_NEAR(b.irradiance(rn).r, want.r, 1e-9 * (1.0 + want.r));
  }
  // The map's own irradiance is 0.5 pi everywhere; the bake's is not, and the accuracy says so.
  EXPECT_GT(model.accuracy.meanRelative, 0.1);

  applyCommand(line({"sh", "none"}), s);
  EXPECT_TRUE(s.env.bake.empty());
  EXPECT_EQ(buildEnvironment(map, s.env, {}).residual.order, 6);

  for (const std::string& bad : {(dir / "bad.json").string(), (dir / "missing.json").string()}) {
    try {
      applyCommand(line({"sh", bad}), s);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input);
      EXPECT_EQ(e.subject(), bad);
    }
  }
  EXPECT_TRUE(s.env.bake.empty());

  s.lights.assign(3, sh::Light{});
  applyCommand(line({"lights", (dir / "lights.json").string()}), s);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_TRUE(s.lights[0].rect);
  EXPECT_EQ(s.lights[1].type, sh::LightType::Directional);
  EXPECT_THROW(applyCommand(line({"lights", (dir / "bad.json").string()}), s), Error);

  // Dropped on the window, each is taken for what it is.
  std::ofstream(dir / "named-otherwise.json") << sh::toShJson(file);
  std::ofstream(dir / "MAP.EXR") << "";
  EXPECT_EQ(droppedKind((dir / "bake").string()), DroppedKind::Bake);
  EXPECT_EQ(droppedKind((dir / "bake" / "sh.json").string()), DroppedKind::Bake);
  EXPECT_EQ(droppedKind((dir / "named-otherwise.json").string()), DroppedKind::Bake);
  EXPECT_EQ(droppedKind((dir / "lights.json").string()), DroppedKind::Lights);
  EXPECT_EQ(droppedKind((dir / "bad.json").string()), DroppedKind::Lights);  // refused on load
  EXPECT_EQ(droppedKind((dir / "MAP.EXR").string()), DroppedKind::Environment);
  EXPECT_EQ(droppedKind((dir / "bunny.obj").string()), DroppedKind::Mesh);
  EXPECT_THROW(droppedKind((dir / "missing.json").string()), Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace envlight::view
