// envlight-view: the interactive relighting viewer (GLFW + Dear ImGui). Parses the
// command line, reads the settings and the script, runs the App, and turns errors into
// `envlight-view: error: SUBJECT: what` and the exit codes of the command line
// (1 usage, 2 bad input files, script lines included, 3 runtime).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "app.h"
#include "envlight/core/data_paths.h"
#include "envlight/core/error.h"
#include "scene_source.h"
#include "script.h"
#include "settings.h"

namespace {

using namespace envlight;
using namespace envlight::view;

int run(int argc, char** argv) {
  CLI::App cli{
      "envlight-view: interactive environment relighting viewer (F1 in the window lists the "
      "shortcuts)",
      "envlight-view"};
  std::string meshPath = bundledPath("meshes/bunny.obj");
  std::string envPath = bundledPath("envmaps/studio.exr");
  std::string screenshot, scriptPath, mode, size = "1280x720";
  int frames = 3;
  float exposure = 0.0f;
  bool noSettings = false, helpScript = false;
  cli.add_option("mesh", meshPath,
                 "Mesh file, or a builtin scene: torus, shapes, room, twisting-torus, bending-tube")
      ->capture_default_str();
  auto* envOpt =
      cli.add_option("env", envPath, "Environment map (lat-long), or a bundled map's name")
          ->capture_default_str();
  std::string shPath, lightsPath;
  cli.add_option("--sh", shPath,
                 "A bake's output folder or its sh.json: the lighting, instead of the map's "
                 "own projection (the map, by default the one baked, stays the background)");
  cli.add_option("--lights", lightsPath, "lights.json: the user lights to start with");
  auto* modeOpt = cli.add_option("--mode", mode, "Shading: none, ao, aniso, reference");
  auto* exposureOpt =
      cli.add_option("--exposure", exposure,
                     "Exposure in EV (default: the lit mesh's log-average luminance at mid-grey)")
          ->check(CLI::Range(-64.0f, 64.0f));
  bool ground = false;
  cli.add_flag("--ground", ground, "A ground under the mesh that catches its shadows");
  cli.add_option("--size", size, "Window size WxH")->capture_default_str();
  cli.add_option("--script", scriptPath, "Run the commands of FILE (see --help-script)");
  cli.add_option("--screenshot", screenshot,
                 "Render a few frames, save this PNG (and an EXR beside it) and exit");
  cli.add_option("--frames", frames, "Frames rendered before --screenshot saves")
      ->check(CLI::Range(1, 10000));
  cli.add_flag("--no-settings", noSettings, "Neither read nor write the remembered settings");
  cli.add_flag("--help-script", helpScript, "List the script commands and exit");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);
    std::cerr << "envlight-view: error: " << e.what() << "\n";
    return 1;
  }
  if (helpScript) {
    for (const std::string& line : scriptCommandHelp()) std::cout << line << "\n";
    return 0;
  }

  AppOptions options;
  if (std::sscanf(size.c_str(), "%dx%d", &options.width, &options.height) != 2 ||
      options.width < 1 || options.height < 1 || options.width > 16384 || options.height > 16384) {
    throwUsageError("--size", "expected WxH, e.g. 1280x720, not '" + size + "'");
  }

  ViewState state;
  const std::string settingsFile = noSettings ? "" : settingsPath();
  std::vector<std::string> warnings;
  loadSettings(settingsFile, state, warnings);
  for (const std::string& w : warnings) std::cerr << "envlight-view: warning: " << w << "\n";
  state.meshPath = meshPath;
  if (!shPath.empty()) {
    const BakeFile bake = checkBake(shPath);
    state.env.bake = bake.path;
    // The map the bake was made from, where no other is given and it is still there.
    std::error_code ec;
    if (!envOpt->count() && std::filesystem::is_regular_file(bake.sourceMap, ec))
      envPath = bake.sourceMap;
  }
  if (!lightsPath.empty()) state.lights = loadLightsFile(lightsPath);
  state.env.path = resolveEnvironmentArgument(envPath);
  if (modeOpt->count()) state.mode = parseViewMode(mode);
  if (exposureOpt->count()) {
    state.display.exposureEv = exposure;
    state.display.autoExposure = false;
  }
  if (ground) state.ground = true;

  if (!scriptPath.empty() && !screenshot.empty())
    throwUsageError("--script", "use --script or --screenshot, not both");
  if (!scriptPath.empty()) {
    options.script = loadScript(scriptPath, state);
  } else if (!screenshot.empty()) {
    // --screenshot is the script "frames N; screenshot PATH; quit".
    auto line = [&](std::vector<std::string> words) {
      return ScriptLine{"--screenshot", 0, std::move(words)};
    };
    options.script = {line({"frames", std::to_string(frames)}), line({"screenshot", screenshot}),
                      line({"quit"})};
  }
  // Scripts and screenshots are automation: they leave the remembered settings alone.
  if (options.script.empty()) options.settingsPath = settingsFile;

  App app(options, std::move(state));
  return app.run();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const envlight::Error& e) {
    std::cerr << "envlight-view: error: " << (e.subject().empty() ? "" : e.subject() + ": ")
              << e.what() << "\n";
    return e.kind() == envlight::ErrorKind::Usage   ? 1
           : e.kind() == envlight::ErrorKind::Input ? 2
                                                    : 3;
  } catch (const std::exception& e) {
    std::cerr << "envlight-view: error: " << e.what() << "\n";
    return 3;
  }
}
