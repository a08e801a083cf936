// The mpteb command-line tool.  Exit codes: 0 success, 1 bad input file or a
// failed run, 2 wrong command-line arguments.

#include <exception>
#include <iostream>
#include <string>

#include "CLI/CLI.hpp"
#include "experiments/command.h"
#include "framework/input_error.h"
#include "framework/version.h"

int main(int argc, char** argv) {
  CLI::App app{
      "mpteb: Timed Elastic Band planning with motion prediction for social "
      "robot navigation"};
  app.set_version_flag("--version", std::string("mpteb ") + mpteb::kVersion);
  app.require_subcommand(1);

  mpteb::CommandAction action;
  // Every option's default in --help (subcommands inherit this).
  app.option_defaults()->always_capture_default();
  mpteb::AddPlanCommand(app, &action);
  mpteb::AddRunCommand(app, &action);
  mpteb::AddExperimentCommand(app, &action);
  mpteb::AddMergeCommand(app, &action);
  mpteb::AddTableCommand(app, &action);
  mpteb::AddReportCommand(app, &action);
  mpteb::AddPredictCommand(app, &action);
  mpteb::AddParamsCommand(app, &action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "mpteb: error: " << e.what()
              << " (run 'mpteb --help' for usage)" << std::endl;
    return 2;
  } catch (const mpteb::InputError& e) {
    std::cerr << "mpteb: error: " << e.what() << std::endl;
    return 1;
  }

  if (!action) {
    std::cerr << "mpteb: error: no subcommand given (run 'mpteb --help')"
              << std::endl;
    return 2;
  }
  try {
    return action();
  } catch (const mpteb::InputError& e) {
    std::cerr << "mpteb: error: " << e.what() << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "mpteb: error: " << e.what() << std::endl;
    return 1;
  }
}
