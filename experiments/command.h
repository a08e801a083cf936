#ifndef MPTEB_EXPERIMENTS_COMMAND_H_
#define MPTEB_EXPERIMENTS_COMMAND_H_

#include <functional>

#include "CLI/CLI.hpp"

namespace mpteb {

// What a parsed subcommand runs: returns the process exit code (0 ok, 1 bad
// input or failed run).  It may throw InputError; main() turns that into one
// line on stderr and exit code 1.
using CommandAction = std::function<int()>;

// Each subcommand lives in its own <name>_command.cc and is added to the app
// by one of these.  The function adds the subcommand and its options; when
// the subcommand is parsed, its callback stores the action in *selected.
void AddPlanCommand(CLI::App& app, CommandAction* selected);
void AddRunCommand(CLI::App& app, CommandAction* selected);
void AddExperimentCommand(CLI::App& app, CommandAction* selected);
void AddMergeCommand(CLI::App& app, CommandAction* selected);
void AddTableCommand(CLI::App& app, CommandAction* selected);
void AddReportCommand(CLI::App& app, CommandAction* selected);
void AddPredictCommand(CLI::App& app, CommandAction* selected);
void AddParamsCommand(CLI::App& app, CommandAction* selected);

}  // namespace mpteb

#endif  // MPTEB_EXPERIMENTS_COMMAND_H_
