// `envlight bench`: speed-against-accuracy sweeps (placeholder until the sweeps land).
#include "commands.h"
#include "envlight/core/error.h"

namespace envlight::cli {

void addBenchCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("bench", "Speed-against-accuracy sweeps, charts and a report");
  cmd->callback([&action] {
    action = []() -> int { throw Error(ErrorKind::Runtime, "bench", "not built yet"); };
  });
}

}  // namespace envlight::cli
