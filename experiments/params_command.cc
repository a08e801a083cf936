// `mpteb params --list [--planner dwa|teb|hteb|mpteb] [--section KEY]`:
// every key of a planner parameter file with its default, unit, range and
// one line of help, from the same option tables that read the file
// (framework/options.h), so the listing is what the reader accepts.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "experiments/command.h"
#include "framework/options.h"
#include "planners/planner_factory.h"

namespace mpteb {
namespace {

struct ParamsOptions {
  bool list = false;
  std::string planner;
  std::string section;
};

int RunParams(const ParamsOptions& options) {
  if (!options.list) {
    std::cerr << "mpteb params: nothing to do (give --list)" << std::endl;
    return 2;
  }
  std::vector<OptionDoc> docs;
  for (const OptionDoc& d : DescribePlannerParams(options.planner)) {
    const std::string& s = options.section;
    if (s.empty() || d.key == s ||
        (d.key.size() > s.size() && d.key.compare(0, s.size(), s) == 0 &&
         d.key[s.size()] == '.')) {
      docs.push_back(d);
    }
  }
  if (docs.empty()) {
    std::cerr
        << "mpteb params: no key '" << options.section
        << "' (sections: edges, dwa, mpteb, mpteb.<group>, orca, sf; or a key)"
        << std::endl;
    return 2;
  }
  std::cout << FormatOptionDocs(docs);
  return 0;
}

}  // namespace

void AddParamsCommand(CLI::App& app, CommandAction* selected) {
  auto options = std::make_shared<ParamsOptions>();
  CLI::App* sub = app.add_subcommand(
      "params", "List every planner parameter with its default and unit");
  sub->add_flag("--list", options->list,
                "Print every key: default, unit, range, one line of help");
  sub->add_option("--planner", options->planner,
                  "Only the keys this planner reads")
      ->check(CLI::IsMember(PlannerNames()));
  sub->add_option("--section", options->section,
                  "Only this key or section (e.g. mpteb, mpteb.give_way, dwa)");
  sub->callback([options, selected] {
    *selected = [options] { return RunParams(*options); };
  });
}

}  // namespace mpteb
