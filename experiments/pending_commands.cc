// The closed-loop subcommands in a build without the simulator or the
// predictors (MPTEB_SKIP_FOLDERS): they exist so that the command-line
// surface is the same, and each says plainly that it is not available in
// this build and exits with code 2.

#include <iostream>
#include <string>

#include "experiments/command.h"

namespace mpteb {
namespace {

void AddPending(CLI::App& app, const std::string& name,
                const std::string& description, CommandAction* selected) {
  CLI::App* sub = app.add_subcommand(
      name, description + " (not in this build: needs sim/ and predictors/)");
  sub->allow_extras();
  sub->callback([name, selected] {
    *selected = [name] {
      std::cerr << "mpteb " << name
                << ": not available in this build (built without the "
                   "simulator or the predictors)"
                << std::endl;
      return 2;
    };
  });
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandAction* selected) {
  AddPending(app, "run", "Run one closed-loop episode in the simulator",
             selected);
}

void AddExperimentCommand(CLI::App& app, CommandAction* selected) {
  AddPending(app, "experiment", "Run a grid of episodes from a sweep file",
             selected);
}

void AddMergeCommand(CLI::App& app, CommandAction* selected) {
  AddPending(app, "merge", "Merge sharded experiment outputs", selected);
}

void AddTableCommand(CLI::App& app, CommandAction* selected) {
  AddPending(app, "table", "Reproduce the paper's Table 1", selected);
}

void AddReportCommand(CLI::App& app, CommandAction* selected) {
  AddPending(app, "report", "Write a browser viewer of an output folder",
             selected);
}

}  // namespace mpteb
