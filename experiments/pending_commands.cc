// Subcommands whose issues have not landed yet.  They exist so that the
// command-line surface is fixed from the start; each one says plainly that
// it is not available and exits with code 2.  Each moves to its own
// <name>_command.cc when it is built.

#include <iostream>
#include <string>

#include "experiments/command.h"

namespace mpteb {
namespace {

void AddPending(CLI::App& app, const std::string& name,
                const std::string& description, CommandAction* selected) {
  CLI::App* sub = app.add_subcommand(name, description + " (not available yet)");
  sub->allow_extras();
  sub->callback([name, selected] {
    *selected = [name] {
      std::cerr << "mpteb " << name << ": not available yet in this version"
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

}  // namespace mpteb
