#ifndef MPTEB_PLANNERS_PLANNER_FACTORY_H_
#define MPTEB_PLANNERS_PLANNER_FACTORY_H_

#include <memory>
#include <string>
#include <vector>

#include "framework/edge_config.h"
#include "framework/options.h"
#include "planners/crowd_agent_config.h"
#include "planners/dwa_config.h"
#include "planners/mpteb_config.h"
#include "planners/planner.h"
#include "planners/teb_config.h"
#include "terms/term_registry.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {

// Everything a planner parameter file sets, for every planner at once:
//
//   max_vel_x: 0.4         # teb_local_planner names, flat or under
//   ...                    # TebLocalPlannerROS:, shared by teb/hteb/mpteb
//   edges:                 # ablation switches (framework/edge_config.h)
//     velocity: {weight_scale: 2.0}
//
// Each planner's own section (e.g. `dwa:`, `mpteb:`) sits beside them.
struct PlannerParams {
  TebConfig teb;
  EdgeConfig edges;
  DwaConfig dwa;      // the `dwa:` section
  MptebConfig mpteb;  // the `mpteb:` section
  OrcaPlannerConfig orca;       // the `orca:` section
  SocialForcePlannerConfig sf;  // the `sf:` section
  // TBB threads of hteb (and of MP-TEB's hteb base): not a file key, the
  // tool's --threads.
  int threads = 2;
};

// Parses a parameter map (a file's root); InputError naming `source` and the
// key for anything unknown or out of range.  MP-TEB's terms come from the
// built-in registry.
PlannerParams ReadPlannerParams(const YAML::Node& node,
                                const std::string& source);
// The same with a program's own registry of terms (its own terms and, if
// it registered them, the built-in ones), which must outlive the result;
// `edges:` then also takes the edge types of its terms.
PlannerParams ReadPlannerParams(const YAML::Node& node,
                                const std::string& source,
                                const TermRegistry& terms);
// ReadPlannerParams of a file; an empty path gives the defaults.
PlannerParams LoadPlannerParams(const std::string& path);

// Every key of a parameter file with its default, unit, range and one line
// of help, section by section (`include`, the top-level teb keys, `edges`,
// `dwa`, `mpteb`, `orca`, `sf`), for `planner` ("" for all): what `mpteb
// params --list` prints, from the tables that read the file.
std::vector<OptionDoc> DescribePlannerParams(const std::string& planner = "");

// `params` (a parameter map or null) with MP-TEB's terms switched and
// weighted as `terms` says: a map of term name -> section, e.g.
// {predicted_human: {weight: 50}, personal_space: {enabled: true}}, merged
// into `mpteb: {<name>: ...}`; a term whose section does not say `enabled:
// false` is appended to `mpteb.terms` (the file's list, else the default
// one) when that does not list it.  InputError naming `source` for a name
// `registry` does not know or a section that is not a map; the values are
// checked when the result is read (ReadPlannerParams).
YAML::Node WithTermSettings(const YAML::Node& params, const YAML::Node& terms,
                            const std::string& source,
                            const TermRegistry& registry);

// The planner names the tool accepts, in the order they are listed.
std::vector<std::string> PlannerNames();

// A planner by name (see PlannerNames()); InputError for an unknown name,
// listing the known ones.  `params` must outlive the planner.  Its stops,
// turns on the spot and reverses carry a reason (planners/stop_reason.h).
std::unique_ptr<LocalPlanner> CreatePlanner(const std::string& name,
                                            const PlannerParams& params);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_PLANNER_FACTORY_H_
