// `mpteb params --list [--planner dwa|teb|hteb|mpteb] [--section KEY]`:
// every key of a planner parameter file with its default, unit, range and
// one line of help, from the same option tables that read the file
// (framework/options.h), so the listing is what the reader accepts.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "edges/builtin_edges.h"
#include "experiments/command.h"
#include "framework/options.h"
#include "planners/crowd_agent_config.h"
#include "planners/dwa_config.h"
#include "planners/mpteb_config.h"
#include "planners/planner_factory.h"
#include "planners/teb_config.h"
#include "terms/builtin_terms.h"

namespace mpteb {
namespace {

struct ParamsOptions {
  bool list = false;
  std::string planner;
  std::string section;
};

// The keys of a parameter file, section by section: `include`, the
// top-level teb keys, `edges`, `dwa`, `mpteb`, `orca` and `sf`, for
// `planner` ("" for all).
std::vector<OptionDoc> EveryKey(const std::string& planner) {
  std::vector<OptionDoc> docs;
  docs.push_back({"include", "-", "", "file|list",
                  "start from these parameter files (relative to this one), "
                  "then apply this file's keys"});
  const std::vector<OptionDoc> teb = TebConfig().Describe();
  docs.insert(docs.end(), teb.begin(), teb.end());
  // The edges are the optimiser's: dwa, orca and sf have none.
  if (planner.empty() || planner == "teb" || planner == "hteb" ||
      planner == "mpteb") {
    docs.push_back({"edges.<type>.enabled", "true", "", "true|false",
                    "false: no edge of this type in any graph (types: " +
                        BuiltinEdgeRegistry().NamesList() + ")"});
    docs.push_back({"edges.<type>.weight_scale", "1", "", "[0, 1e+09]",
                    "multiplies the weights the planner gives this type"});
  }
  if (planner.empty() || planner == "dwa") {
    DwaConfig().Options().Describe(DwaConfig(), "dwa.", &docs);
  }
  if (planner.empty() || planner == "mpteb") {
    const std::vector<OptionDoc> mpteb = MptebConfig().Describe("mpteb.");
    docs.insert(docs.end(), mpteb.begin(), mpteb.end());
  }
  if (planner.empty() || planner == "orca") {
    OrcaPlannerConfig::Options().Describe(OrcaPlannerConfig(), "orca.", &docs);
  }
  if (planner.empty() || planner == "sf") {
    SocialForcePlannerConfig::Options().Describe(SocialForcePlannerConfig(),
                                                 "sf.", &docs);
  }
  return docs;
}

int RunParams(const ParamsOptions& options) {
  if (!options.list) {
    std::cerr << "mpteb params: nothing to do (give --list)" << std::endl;
    return 2;
  }
  std::vector<OptionDoc> docs;
  for (const OptionDoc& d : EveryKey(options.planner)) {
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
