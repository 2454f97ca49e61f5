// envlight: the command line. Thin: parse, call the libraries, report, map errors to
// exit codes. Every message goes to stderr as `envlight: error: <file>: <what>`.
#include <CLI/CLI.hpp>

#include <unistd.h>
#include <csignal>
#include <cstring>
#include <ctime>
#include <iostream>

#include "envlight/core/atomic_file.h"

#include "commands.h"
#include "envlight/core/version.h"
#include "exit_codes.h"

namespace {
// What the interrupt handler reports: the running subcommand and when it started. Fixed
// storage, written before the action runs, so the handler only reads it.
char g_command[32] = "envlight";
timespec g_start{};

// Appends text to a fixed buffer without allocating (signal handler).
void append(char* buf, std::size_t cap, std::size_t& len, const char* text) {
  for (; *text && len + 1 < cap; ++text) buf[len++] = *text;
}

// SIGINT/SIGTERM/SIGHUP: remove the temporaries of outputs being written, say what was
// interrupted after how long, exit 128 + the signal (130 for SIGINT). Only
// async-signal-safe calls (clock_gettime, unlink, write, _exit); the number is
// formatted by hand, not with printf.
extern "C" void onInterrupt(int signal) {
  envlight::removeTemporaryFilesForSignal();
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  const long tenths =
      long(now.tv_sec - g_start.tv_sec) * 10 + (now.tv_nsec - g_start.tv_nsec) / 100000000L;
  char digits[24];
  int n = 0;
  for (long t = tenths < 0 ? 0 : tenths; n == 0 || t > 0 || n < 2; t /= 10)
    digits[n++] = char('0' + t % 10);
  char message[160];
  std::size_t len = 0;
  append(message, sizeof message, len, "envlight: ");
  append(message, sizeof message, len, g_command);
  append(message, sizeof message, len, " interrupted after ");
  while (n > 1) message[len++] = digits[--n];
  message[len++] = '.';
  message[len++] = digits[0];
  append(message, sizeof message, len, " s; no output was left half-written\n");
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, message, len);
  ::_exit(128 + signal);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace envlight::cli;
  ::clock_gettime(CLOCK_MONOTONIC, &g_start);
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  std::signal(SIGHUP, onInterrupt);  // the terminal closed: the same clean-up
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

  // CLI11 reports a mistyped subcommand as "a subcommand is required"; name it instead,
  // at the top level and one below (`sh eval`).
  const CLI::App* level = &app;
  for (int arg = 1; arg < argc && argv[arg][0] != '-' && !level->get_subcommands({}).empty();
       ++arg) {
    std::string valid;
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : level->get_subcommands({})) {
      valid += (valid.empty() ? "" : ", ") + sub->get_name();
      if (sub->get_name() == argv[arg]) next = sub;
    }
    if (!next) {
      std::cerr << "envlight: error: unknown subcommand '" << argv[arg] << "' (valid: " << valid
                << ")\n";
      return kUsage;
    }
    level = next;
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

  for (const CLI::App* sub : app.get_subcommands()) {
    std::strncpy(g_command, sub->get_name().c_str(), sizeof g_command - 1);
  }
  try {
    return action();
  } catch (const envlight::Error& e) {
    std::cerr << "envlight: error: " << (e.subject().empty() ? "" : e.subject() + ": ") << e.what()
              << "\n";
    return exitCodeFor(e.kind());
  } catch (const std::bad_alloc&) {
    std::cerr << "envlight: error: out of memory\n";
    return kRuntime;
  } catch (const std::exception& e) {
    std::cerr << "envlight: error: " << e.what() << "\n";
    return kRuntime;
  }
}
