// The subcommands of `envlight`. Each registers its options on the CLI11 app and
// returns the action to run once parsing succeeded.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace envlight::cli {

using Action = std::function<int()>;

void addBakeCommand(CLI::App& app, Action& action);
void addBenchCommand(CLI::App& app, Action& action);
void addInfoCommand(CLI::App& app, Action& action);
void addOcclusionCommand(CLI::App& app, Action& action);
void addRenderCommand(CLI::App& app, Action& action);
void addShCommand(CLI::App& app, Action& action);

}  // namespace envlight::cli
