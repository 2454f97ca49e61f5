// `envlight bench`: the options, the interrupt policy and the messages of the sweep that
// bench/sweep/run.h runs (results.csv, fronts.csv, report.md and the charts).
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "bench/sweep/run.h"
#include "commands.h"
#include "envlight/core/atomic_file.h"
#include "gl_options.h"

namespace envlight::cli {

namespace {

std::atomic<int> gInterrupts{0};

// First SIGINT/SIGTERM: finish the measurement under way, then write what finished.
// Second: leave at once (as every other command does). Async-signal-safe only.
extern "C" void onBenchInterrupt(int signal) {
  if (gInterrupts.fetch_add(1) == 0) {
    const char message[] =
        "envlight: bench: interrupted; finishing the current measurement (again to quit now)\n";
    [[maybe_unused]] const auto w = ::write(STDERR_FILENO, message, sizeof message - 1);
    return;
  }
  removeTemporaryFilesForSignal();
  ::_exit(128 + signal);
}

int runBench(bench::SweepRequest request) {
  request.glOptions = glOptions();
  gInterrupts = 0;
  std::signal(SIGINT, onBenchInterrupt);
  std::signal(SIGTERM, onBenchInterrupt);
  bench::SweepHooks hooks;
  hooks.progress = [](const std::string& text) { std::cerr << text << std::flush; };
  hooks.interrupts = &gInterrupts;
  const bench::SweepSummary s = bench::runSweep(request, hooks);
  std::printf("wrote %s (%zu rows), %s, %s; %zu of %zu jobs in %.0f s%s\n", s.csvPath.c_str(),
              s.rows, s.frontsPath.c_str(), s.reportPath.c_str(), s.jobsDone, s.jobsTotal,
              s.seconds, s.interrupted ? " (interrupted)" : "");
  std::printf("charts: %s\n", s.charts.c_str());
  return s.interrupted ? 130 : 0;
}

}  // namespace

void addBenchCommand(CLI::App& app, Action& action) {
  auto o = std::make_shared<bench::SweepRequest>();
  CLI::App* cmd = app.add_subcommand("bench", "Speed-against-accuracy sweeps, charts and a report");
  cmd->add_flag("--quick", o->quick, "The reduced sweep (under 10 minutes on 2 cores)");
  cmd->add_option("--scenes", o->scenes,
                  "Comma-separated subset: groups sh, occlusion, scaling; maps city, furnace, "
                  "park, sky, studio; "
                  "scenes torus, shapes, bunny, sydney[-f0|-f40|-f120], torus-100k");
  cmd->add_option("--repeats", o->repeats,
                  "Timing repeats per configuration (the fastest counts; default 3)");
  cmd->add_option("-o,--out", o->outDir, "Output folder: results.csv, fronts.csv, report.md, *.png")
      ->required();
  cmd->callback([o, &action] { action = [o] { return runBench(*o); }; });
}

}  // namespace envlight::cli
