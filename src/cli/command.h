// How the autopath program's subcommands plug in: each Add...Command registers its CLI11 subcommand and,
// when that subcommand is chosen, sets `*run` to the function that carries it out. The function returns
// the exit code (0 ran and met the scenario's goal, 1 ran and failed it, 2 bad input) and may throw
// autopath::InputError, which main turns into one line on stderr and exit code 2.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace autopath::cli {

using CommandFn = std::function<int()>;

void AddRunCommand(CLI::App& app, CommandFn* run);
void AddValidateCommand(CLI::App& app, CommandFn* run);
void AddSuiteCommand(CLI::App& app, CommandFn* run);  // suite_command.cc
void AddImportCommand(CLI::App& app, CommandFn* run);

}  // namespace autopath::cli
