// envlight-view in a real window under Xvfb (llvmpipe): scripts drive the UI's state and
// the screenshots must change as the script says. One viewer run covers most checks
// (start-up dominates the cost on llvmpipe); each TEST reads its screenshots.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/common.hpp>

#include "envlight/core/image_io.h"
#include "tests/image_metrics.h"

namespace {

namespace fs = std::filesystem;
using envlight::ImageRGB;
using envlight::test::meanAbsDifference;
using envlight::test::meanLuminance;

struct ViewerRun {
  int exitCode = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs envlight-view under xvfb-run with `args`; `env` is prefixed (VAR=value ...).
ViewerRun runViewer(const fs::path& dir, const std::string& args, const std::string& env = "",
                    bool xvfb = true) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt", code = dir / "exit-code.txt";
  ViewerRun r;
  if (!xvfb) {
    const std::string command =
        env + " " + ENVLIGHT_VIEW + " " + args + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(command.c_str());
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  } else {
    // The viewer's own exit code, written from inside the X session: xvfb-run's may be
    // its own ("problem while cleaning up temporary directory" when runs overlap).
    const std::string command = env + " " + std::string(ENVLIGHT_XVFB_RUN) +
                                " -a -s '-screen 0 640x480x24' sh -c '\"$0\" \"$@\" >" +
                                out.string() + " 2>" + err.string() + "; echo $? >" +
                                code.string() + "' " + ENVLIGHT_VIEW + " " + args +
                                " >/dev/null 2>&1";
    fs::remove(code);
    std::system(command.c_str());
    const std::string text = slurp(code);
    r.exitCode = text.empty() ? -1 : std::atoi(text.c_str());
  }
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

class ViewerWindow : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("envlight-view-window-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "config" / "envlight");
    // A corrupt settings file: a warning, never a failure (and a script never rewrites it).
    std::ofstream(dir_ / "config" / "envlight" / "view.json") << "{ this is not json";
    const std::string d = dir_.string() + "/";
    // A bake of one distant rect over the mesh and nothing else, and the same rect as a
    // lights.json.
    const std::string rect = R"({"type": "rect", "distant": true, "center": [0, 1, 0], )"
                             R"("axes": [[0.3, 0, 0], [0, 0, 0.3]], "intensity": 10})";
    fs::create_directories(dir_ / "bake");
    std::ofstream(dir_ / "bake" / "sh.json")
        << R"({"format": "envlight-sh", "order": 0, "residual_coefficients": [[0, 0, 0]], )"
        << R"("lights": [)" << rect << "]}\n";
    std::ofstream(dir_ / "rect.json") << R"({"lights": [)" << rect << "]}\n";
    std::ofstream(dir_ / "script.txt") << "# the window test's script\n"
                                          "mode none\n"
                                          "screenshot "
                                       << d
                                       << "none.png\n"
                                          "\n"
                                          "mode aniso   # the paper's method\n"
                                          "screenshot "
                                       << d
                                       << "aniso.png\n"
                                          "env-rotate 90\n"
                                          "screenshot "
                                       << d
                                       << "rot90.png\n"
                                          "env-rotate 0\n"
                                          "frames 2\n"
                                          "screenshot "
                                       << d
                                       << "aniso_again.png\n"
                                          "light directional dir=0,1,0 color=1,1,1 intensity=3\n"
                                          "screenshot "
                                       << d
                                       << "light.png\n"
                                          "light-clear\n"
                                          "split none 0.5\n"
                                          "screenshot "
                                       << d
                                       << "split.png\n"
                                          "compare off\n"
                                          "exposure 1\n"
                                          "screenshot "
                                       << d
                                       << "exposure.png\n"
                                          "exposure 0\n"
                                          "background black\n"
                                          "screenshot "
                                       << d
                                       << "black.png\n"
                                          "background map\n"
                                          "camera orbit 120 10\n"
                                          "screenshot "
                                       << d
                                       << "orbit.png\n"
                                          "camera reset\n"
                                          "rays 4\n"
                                          "error-map 0.5\n"
                                          "screenshot "
                                       << d
                                       << "error.png\n"
                                          "compare off\n"
                                          "background sh\n"
                                          "screenshot "
                                       << d
                                       << "shbg.png\n"
                                          "background map\n"
                                          "order 1\n"
                                          "extract 0\n"
                                          "screenshot "
                                       << d
                                       << "order1.png\n"
                                          "order auto\n"
                                          "screenshot "
                                       << d
                                       << "auto.png\n"
                                          "order 4\n"
                                          "extract 3\n"
                                          "env sky\n"
                                          "screenshot "
                                       << d
                                       << "sky.png\n"
                                          "env studio\n"
                                          "resize 200 160\n"
                                          "frames 2\n"
                                          "screenshot "
                                       << d
                                       << "small.png\n"
                                          "print-stats\n"
                                          "resize 160 120\n"
                                          "dirs 4\n"
                                          "screenshot "
                                       << d
                                       << "cpu4.png\n"
                                          "pipeline on\n"
                                          "culling off\n"
                                          "screenshot "
                                       << d
                                       << "gpu4.png\n"
                                          "pipeline off\n"
                                          "dirs 16\n"
                                          "screenshot "
                                       << d
                                       << "standard.png\n"
                                          "view Raw\n"
                                          "screenshot "
                                       << d
                                       << "raw.png\n"
                                          "view Standard (sRGB)\n"
                                          "background black\n"
                                          "screenshot "
                                       << d
                                       << "mapblack.png\n"
                                          "sh "
                                       << d
                                       << "bake\n"
                                          "screenshot "
                                       << d
                                       << "bake.png\n"
                                          "sh none\n"
                                          "intensity 0\n"
                                          "lights "
                                       << d
                                       << "rect.json\n"
                                          "screenshot "
                                       << d
                                       << "userrect.png\n"
                                          "light-clear\n"
                                          "intensity 1\n"
                                          "background map\n"
                                          "mesh twisting-torus\n"
                                          "frame 0\n"
                                          "screenshot "
                                       << d
                                       << "tt0.png\n"
                                          "frame 15\n"
                                          "screenshot "
                                       << d
                                       << "tt15.png\n"
                                          "play\n"
                                          "frames 3\n"
                                          "pause\n"
                                          "screenshot "
                                       << d
                                       << "ttplay.png\n"
                                          "pipeline on\n"
                                          "frame 0\n"
                                          "screenshot "
                                       << d
                                       << "ttgpu0.png\n"
                                          "frame 15\n"
                                          "screenshot "
                                       << d
                                       << "ttgpu15.png\n"
                                          "pipeline off\n"
                                          "screenshot "
                                       << d
                                       << "ttback15.png\n"
                                          "quit\n";
    run_ = runViewer(dir_, "--size 320x240 --script " + d + "script.txt",
                     "XDG_CONFIG_HOME=" + d + "config");
  }
  static void TearDownTestSuite() {
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_);
  }
  static ImageRGB shot(const std::string& name) {
    return envlight::loadImage((dir_ / name).string()).image;
  }

  static fs::path dir_;
  static ViewerRun run_;
};
fs::path ViewerWindow::dir_;
ViewerRun ViewerWindow::run_;

TEST_F(ViewerWindow, RunsTheScriptAndExitsZero) {
  ASSERT_EQ(run_.exitCode, 0) << run_.err;
  EXPECT_NE(run_.out.find("wrote " + (dir_ / "none.png").string() + " and " +
                          (dir_ / "none.exr").string()),
            std::string::npos)
      << run_.out;
  EXPECT_TRUE(fs::exists(dir_ / "aniso.exr"));
  EXPECT_NE(run_.out.find("stats: mesh bunny vertices 1839"), std::string::npos) << run_.out;
}

TEST_F(ViewerWindow, CorruptSettingsAreAWarningAndScriptsLeaveThemAlone) {
  EXPECT_NE(run_.err.find("warning"), std::string::npos) << run_.err;
  EXPECT_NE(run_.err.find("view.json"), std::string::npos) << run_.err;
  EXPECT_EQ(slurp(dir_ / "config" / "envlight" / "view.json"), "{ this is not json");
}

TEST_F(ViewerWindow, ScreenshotsHaveTheWindowSize) {
  const ImageRGB none = shot("none.png");
  EXPECT_EQ(none.width, 320);
  EXPECT_EQ(none.height, 240);
  const ImageRGB small = shot("small.png");  // after `resize 200 160`
  EXPECT_EQ(small.width, 200);
  EXPECT_EQ(small.height, 160);
}

TEST_F(ViewerWindow, AnisoIsDarkerThanNone) {
  const double none = meanLuminance(shot("none.png")), aniso = meanLuminance(shot("aniso.png"));
  EXPECT_LT(aniso, none * 0.995) << "none " << none << " aniso " << aniso;
}

TEST_F(ViewerWindow, RotatingTheEnvironmentChangesTheImage) {
  EXPECT_GT(meanAbsDifference(shot("aniso.png"), shot("rot90.png")), 0.01);
}

TEST_F(ViewerWindow, TheSameStateGivesTheIdenticalImage) {
  const ImageRGB a = shot("aniso.png"), b = shot("aniso_again.png");
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_EQ(a.pixels, b.pixels);
}

TEST_F(ViewerWindow, AddingALightChangesTheImage) {
  const ImageRGB base = shot("aniso.png"), lit = shot("light.png");
  EXPECT_GT(meanAbsDifference(base, lit), 1e-3);
  EXPECT_GT(meanLuminance(lit), meanLuminance(base));  // a light only adds
}

TEST_F(ViewerWindow, SplitShowsTheCurrentModeLeftAndTheOtherRight) {
  const ImageRGB split = shot("split.png"), aniso = shot("aniso.png"), none = shot("none.png");
  for (int y = 0; y < split.height; ++y) {
    for (int x = 0; x < split.width; ++x) {
      if (std::abs(x - split.width / 2) <= 1) continue;  // the divider
      const ImageRGB& expected = x < split.width / 2 ? aniso : none;
      ASSERT_EQ(split.at(x, y), expected.at(x, y)) << x << "," << y;
    }
  }
}

TEST_F(ViewerWindow, ExposureBrightens) {
  EXPECT_GT(meanLuminance(shot("exposure.png")), meanLuminance(shot("aniso.png")) * 1.2);
}

TEST_F(ViewerWindow, BlackBackgroundLeavesOnlyTheMesh) {
  const ImageRGB black = shot("black.png");
  EXPECT_EQ(black.at(0, 0), glm::vec3(0.0f));
  EXPECT_EQ(black.at(black.width - 1, black.height - 1), glm::vec3(0.0f));
  EXPECT_GT(meanLuminance(black), 0.0);
}

TEST_F(ViewerWindow, OrbitingMovesTheCamera) {
  EXPECT_GT(meanAbsDifference(shot("aniso.png"), shot("orbit.png")), 0.01);
}

TEST_F(ViewerWindow, ErrorMapAgainstTheReferenceIsFalseColourWithoutAnExr) {
  const ImageRGB error = shot("error.png");
  EXPECT_EQ(error.at(0, 0), glm::vec3(0.0f));  // background: no error
  EXPECT_GT(meanLuminance(error), 0.0);        // the mesh: some
  EXPECT_FALSE(fs::exists(dir_ / "error.exr"));
}

TEST_F(ViewerWindow, EnvironmentControlsChangeTheImage) {
  const ImageRGB aniso = shot("aniso.png");
  EXPECT_GT(meanAbsDifference(aniso, shot("shbg.png")), 0.01);  // SH reconstruction behind the mesh
  EXPECT_GT(meanAbsDifference(aniso, shot("order1.png")), 1e-3);  // order 1, no extracted lights
  EXPECT_GT(meanAbsDifference(aniso, shot("sky.png")), 0.01);     // another bundled map
  EXPECT_GT(meanAbsDifference(aniso, shot("auto.png")), 1e-3);    // the bake's own choice
}

// A bake stands for the map's lighting (`sh DIR`): lit by a bake of one distant rect, the
// mesh is what it is under that rect as a user light with the map turned off.
TEST_F(ViewerWindow, ABakeLightsTheMeshAsItsLightsWould) {
  const ImageRGB bake = envlight::loadImage((dir_ / "bake.exr").string()).image;
  const ImageRGB user = envlight::loadImage((dir_ / "userrect.exr").string()).image;
  const ImageRGB map = envlight::loadImage((dir_ / "mapblack.exr").string()).image;
  ASSERT_EQ(bake.pixels.size(), user.pixels.size());
  EXPECT_LT(meanAbsDifference(bake, user), 1e-5);
  EXPECT_GT(meanLuminance(bake), 0.01);
  EXPECT_GT(meanAbsDifference(bake, map), 0.01);
}

TEST_F(ViewerWindow, TheGpuFramePipelineMatchesTheCpuShading) {
  const ImageRGB cpu = envlight::loadImage((dir_ / "cpu4.exr").string()).image;
  const ImageRGB gpu = envlight::loadImage((dir_ / "gpu4.exr").string()).image;
  ASSERT_EQ(cpu.pixels.size(), gpu.pixels.size());
  EXPECT_LT(meanAbsDifference(cpu, gpu), 1e-3);
}

TEST_F(ViewerWindow, TheOcioViewChangesTheImage) {
  // Raw: no view transform, clipped; the default view tone-maps.
  EXPECT_GT(meanAbsDifference(shot("standard.png"), shot("raw.png")), 0.005);
}

TEST_F(ViewerWindow, KeyframesAndPlaybackMoveTheAnimatedMesh) {
  const ImageRGB f0 = shot("tt0.png"), f15 = shot("tt15.png"), played = shot("ttplay.png");
  EXPECT_GT(meanAbsDifference(f0, f15), 1e-3);
  EXPECT_GT(meanAbsDifference(f15, played), 1e-4);  // 3 frames at 1/60 s: 1.5 keyframes on
}

TEST_F(ViewerWindow, ThePipelineAnimatesAndHandsThePoseBackToTheCpu) {
  // With the pipeline on only the GPU poses the mesh; turned off at frame 15, the CPU
  // poses it then and shows what it showed at frame 15 before.
  const ImageRGB g0 = shot("ttgpu0.png"), g15 = shot("ttgpu15.png");
  EXPECT_GT(meanAbsDifference(g0, g15), 1e-3);
  EXPECT_LT(meanAbsDifference(g15, shot("tt15.png")), 2e-3);
  EXPECT_LT(meanAbsDifference(shot("ttback15.png"), shot("tt15.png")), 1e-5);
}

TEST(ViewerScript, AnUnknownOcioViewFailsWithItsLine) {
  const fs::path dir =
      fs::temp_directory_path() / ("envlight-view-view-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "v.txt") << "mode none\nview No Such View\nquit\n";
  const ViewerRun r =
      runViewer(dir, "--no-settings --size 64x48 --script " + (dir / "v.txt").string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("v.txt:2: unknown OCIO view 'No Such View'"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// Script errors are found before the window opens: no Xvfb needed.
TEST(ViewerScript, AnUnknownCommandFailsWithItsFileAndLine) {
  const fs::path dir =
      fs::temp_directory_path() / ("envlight-view-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "bad.txt") << "# comment\nmode ao\n\nfrobnicate 3\nquit\n";
  const ViewerRun r =
      runViewer(dir, "--no-settings --script " + (dir / "bad.txt").string(), "", false);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("envlight-view: error: " + (dir / "bad.txt").string() +
                       ":4: unknown command 'frobnicate'"),
            std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

TEST(ViewerScript, ABadArgumentFailsWithItsFileAndLine) {
  const fs::path dir =
      fs::temp_directory_path() / ("envlight-view-badarg-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "bad.txt") << "mode shiny\n";
  ViewerRun r = runViewer(dir, "--no-settings --script " + (dir / "bad.txt").string(), "", false);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad.txt:1: unknown value 'shiny' (expected none, ao, aniso, reference)"),
            std::string::npos)
      << r.err;
  std::ofstream(dir / "bad.txt") << "light directional dir=0,0\n";
  r = runViewer(dir, "--no-settings --script " + (dir / "bad.txt").string(), "", false);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad.txt:1: expected x,y,z, not '0,0'"), std::string::npos) << r.err;
  r = runViewer(dir, "--no-settings --script " + (dir / "missing.txt").string(), "", false);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("missing.txt: cannot read the script"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// --sh and --lights name their file when it is not what they take, before any window opens.
TEST(ViewerScript, ABadBakeOrLightsFileIsAnInputError) {
  const fs::path dir =
      fs::temp_directory_path() / ("envlight-view-badbake-" + std::to_string(::getpid()));
  fs::create_directories(dir / "bake");
  std::ofstream(dir / "bake" / "sh.json") << "{\"format\": \"envlight-sh\", \"order\": 99}";
  std::ofstream(dir / "lights.json") << "{\"lights\": [{\"type\": \"lamp\"}]}";
  ViewerRun r = runViewer(dir, "--no-settings --sh " + (dir / "bake").string(), "", false);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("envlight-view: error: " + (dir / "bake" / "sh.json").string()),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("order"), std::string::npos) << r.err;
  r = runViewer(dir, "--no-settings --lights " + (dir / "lights.json").string(), "", false);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("envlight-view: error: " + (dir / "lights.json").string()),
            std::string::npos)
      << r.err;
  r = runViewer(dir, "--no-settings --sh " + (dir / "nothere").string(), "", false);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("nothere: no such file"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(ViewerScript, AMissingMeshIsAnInputError) {
  const fs::path dir =
      fs::temp_directory_path() / ("envlight-view-nomesh-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "q.txt") << "quit\n";
  const ViewerRun r = runViewer(dir, "--no-settings " + (dir / "nothere.obj").string() +
                                         " --script " + (dir / "q.txt").string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("envlight-view: error: " + (dir / "nothere.obj").string()),
            std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

// The number after `key ` in a print-stats line.
long statField(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(" " + key + " ");
  return at == std::string::npos ? -1 : std::atol(line.c_str() + at + key.size() + 2);
}

std::vector<std::string> statLines(const std::string& out) {
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("stats: ", 0) == 0) lines.push_back(l);
  }
  return lines;
}

// Relighting (issue: a lighting change re-shades, it never re-traces): every lighting-only
// change leaves occlusion_runs as it was (a moved light is one light query), the display
// transform is not rebuilt for exposure or gamma, and a geometry change does run.
TEST(ViewerRelight, LightingOnlyChangesLeaveOcclusionRunsUnchanged) {
  const fs::path dir =
      fs::temp_directory_path() / ("envlight-view-relight-" + std::to_string(::getpid()));
  fs::create_directories(dir / "bake");
  // A bake of SH alone (no lights to query): loading it and leaving it are lighting too.
  std::ofstream(dir / "bake" / "sh.json")
      << R"({"format": "envlight-sh", "order": 1, )"
      << R"("residual_coefficients": [[1, 1, 1], [0, 0, 0], [0.4, 0.4, 0.4], [0, 0, 0]]})";
  std::ofstream(dir / "r.txt")
      << "mesh shapes\n"
         "wait\n"
         "print-stats\n"
         "extract 0\n"  // no extracted sun: turning the map then moves no light
         "env-rotate 90\n"
         "intensity 2\n"
         "background sh\n"
         "order 2\n"
         "window hann\n"
         "sh "
      << (dir / "bake").string()
      << "\n"
         "frames 2\n"
         "sh none\n"
         "light directional dir=0,1,0 intensity=2\n"
         "light-edit 0 color=1,0.5,0.2\n"
         "light-edit 0 dir=1,1,0\n"
         "albedo 0.5\n"
         "mode ao\n"
         "exposure 1\n"
         "gamma 1.2\n"
         "frames 3\n"
         "wait\n"
         "print-stats\n"
         "lod 0.5\n"
         "wait\n"
         "print-stats\n"
         "ground on\n"
         "wait\n"
         "print-stats\n"
         "pipeline on\n"
         "culling off\n"
         "frames 2\n"
         "print-stats\n"
         "env-rotate 135\n"
         "order auto\n"  // the bake's choice: new lights, a cone query each, no pass
         "intensity 0.7\n"
         "albedo 0.7\n"
         "light-edit 0 color=0.2,1,0.2\n"
         "mode aniso\n"
         "frames 2\n"
         "print-stats\n"
         "quit\n";
  const ViewerRun r =
      runViewer(dir, "--no-settings --size 160x120 --script " + (dir / "r.txt").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::vector<std::string> stats = statLines(r.out);
  ASSERT_EQ(stats.size(), 6u) << r.out;
  const long before = statField(stats[0], "occlusion_runs"),
             after = statField(stats[1], "occlusion_runs");
  EXPECT_GT(before, 0) << stats[0];
  EXPECT_EQ(after, before) << stats[1];
  EXPECT_GT(statField(stats[2], "occlusion_runs"), after) << stats[2];  // lod: geometry
  // The new and the moved light were queried (alone), the recoloured one was not.
  EXPECT_EQ(statField(stats[1], "light_queries") - statField(stats[0], "light_queries"), 2)
      << stats[1];
  EXPECT_EQ(statField(stats[1], "display_builds"), statField(stats[0], "display_builds"))
      << stats[1];
  EXPECT_EQ(statField(stats[1], "busy"), 0);
  EXPECT_NE(stats[1].find(" frame_ms "), std::string::npos);
  // The ground is geometry: more vertices, and the occlusion runs again.
  EXPECT_GT(statField(stats[3], "occlusion_runs"), statField(stats[2], "occlusion_runs"))
      << stats[3];
  EXPECT_GT(statField(stats[3], "vertices"), statField(stats[2], "vertices")) << stats[3];
  // The GPU pipeline relights live (setLighting, reshade): its occlusion passes stay.
  EXPECT_GT(statField(stats[4], "occlusion_runs"), statField(stats[3], "occlusion_runs"))
      << stats[4];
  EXPECT_EQ(statField(stats[5], "occlusion_runs"), statField(stats[4], "occlusion_runs"))
      << stats[5];
  fs::remove_all(dir);
}

// Auto exposure (on by default): the same scene under a map four times as bright is the
// same picture; --exposure turns it off.
TEST(ViewerRelight, AutoExposureGivesTheSameImageUnderAMapScaledByFour) {
  const fs::path dir =
      fs::temp_directory_path() / ("envlight-view-exposure-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ImageRGB map =
      envlight::loadImage(std::string(ENVLIGHT_SOURCE_DIR) + "/envmaps/studio.exr").image;
  for (glm::vec3& p : map.pixels) p *= 4.0f;
  envlight::writeLinearImage((dir / "studio4.exr").string(), map);
  const std::string studio = std::string(ENVLIGHT_SOURCE_DIR) + "/envmaps/studio.exr";
  std::vector<ImageRGB> shots;
  for (const auto& [env, extra] : {std::pair{studio, ""},
                                   {(dir / "studio4.exr").string(), ""},
                                   {(dir / "studio4.exr").string(), "--exposure 0"}}) {
    const fs::path png = dir / ("shot" + std::to_string(shots.size()) + ".png");
    std::ofstream(dir / "e.txt") << "screenshot " << png.string() << "\nquit\n";
    const ViewerRun r =
        runViewer(dir, std::string("--no-settings --size 96x72 ") + extra + " torus " + env +
                           " --script " + (dir / "e.txt").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    shots.push_back(envlight::loadImage(png.string()).image);
  }
  EXPECT_LE(envlight::test::maxDifference(shots[0], shots[1]), 1.5 / 255.0);
  EXPECT_GT(meanLuminance(shots[2]), 1.5 * meanLuminance(shots[1]));  // fixed at 0 EV: brighter
  fs::remove_all(dir);
}

}  // namespace
