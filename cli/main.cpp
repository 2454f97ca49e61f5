// envlight: the command line. Thin: parse, call the libraries, report, map errors to
// exit codes. Every message goes to stderr as `envlight: error: <file>: <what>`.
#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>
#include <unistd.h>

#include "envlight/core/atomic_file.h"

#include "commands.h"
#include "envlight/core/version.h"
#include "exit_codes.h"

namespace {
// SIGINT/SIGTERM: remove the temporaries of outputs being written, say so, exit 130/143.
// Only async-signal-safe calls.
extern "C" void onInterrupt(int signal) {
  envlight::removeTemporaryFilesForSignal();
  const char message[] = "envlight: interrupted; no output was left half-written\n";
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, message, sizeof message - 1);
  ::_exit(128 + signal);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace envlight::cli;
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  CLI::App app{"envlight: environment lighting, SH baking and anisotropic occlusion", "envlight"};
  app.set_version_flag("--version", std::string("envlight ") + envlight::versionString());
  app.require_subcommand(1);
  Action action;
  addBakeCommand(app, action);
  addBenchCommand(app, action);
  addInfoCommand(app, action);
  addOcclusionCommand(app, action);
  addRenderCommand(app, action);
  addShCommand(app, action);

  // CLI11 reports a mistyped subcommand as "a subcommand is required"; name it instead.
  std::string valid;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    valid += (valid.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "envlight: error: unknown subcommand '" << argv[1] << "' (valid: " << valid << ")\n";
    return kUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "envlight: error: " << e.what() << "\n(run 'envlight --help' for usage)\n";
    return kUsage;
  }

  try {
    return action();
  } catch (const envlight::Error& e) {
    std::cerr << "envlight: error: " << (e.subject().empty() ? "" : e.subject() + ": ") << e.what() << "\n";
    return exitCodeFor(e.kind());
  } catch (const std::bad_alloc&) {
    std::cerr << "envlight: error: out of memory\n";
    return kRuntime;
  } catch (const std::exception& e) {
    std::cerr << "envlight: error: " << e.what() << "\n";
    return kRuntime;
  }
}
