#include "planners/planner_factory.h"

#include <set>

#include "edges/builtin_edges.h"
#include "framework/input_error.h"
#include "framework/yaml_include.h"
#include "framework/yaml_util.h"
#include "planners/crowd_agent_planner.h"
#include "planners/dwa_planner.h"
#include "planners/homotopy_planner.h"
#include "planners/mpteb_planner.h"
#include "planners/stop_reason.h"
#include "planners/teb_planner.h"
#include "terms/builtin_terms.h"

namespace mpteb {
namespace {

// Top-level keys that are sections, not teb keys.
const std::set<std::string>& SectionKeys() {
  static const std::set<std::string> keys = {"edges", "dwa", "mpteb", "orca",
                                             "sf"};
  return keys;
}

}  // namespace

PlannerParams ReadPlannerParams(const YAML::Node& node,
                                const std::string& source) {
  return ReadPlannerParams(node, source, BuiltinTermRegistry());
}

PlannerParams ReadPlannerParams(const YAML::Node& node,
                                const std::string& source,
                                const TermRegistry& terms) {
  PlannerParams params;
  params.mpteb.term_registry = &terms;
  if (!node || node.IsNull()) return params;
  if (!node.IsMap()) {
    throw InputError(source + ": expected a map of planner parameters");
  }
  const YamlMap root(node, source);
  // The teb keys are everything but the sections.
  YAML::Node teb_keys(YAML::NodeType::Map);
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (SectionKeys().count(key) == 0) teb_keys[key] = item.second;
  }
  params.teb.ApplyYaml(YamlMap(teb_keys, source));
  if (root.Has("edges")) {
    std::vector<std::string> edge_types = BuiltinEdgeRegistry().Names();
    for (const std::string& type : terms.EdgeTypes()) {
      edge_types.push_back(type);
    }
    params.edges = EdgeConfig::FromYaml(node["edges"], edge_types, source);
  }
  if (root.Has("dwa")) params.dwa.ApplyYaml(root.GetMap("dwa"));
  if (root.Has("mpteb")) params.mpteb.ApplyYaml(root.GetMap("mpteb"));
  if (root.Has("orca")) params.orca.ApplyYaml(root.GetMap("orca"));
  if (root.Has("sf")) params.sf.ApplyYaml(root.GetMap("sf"));
  return params;
}

PlannerParams LoadPlannerParams(const std::string& path) {
  if (path.empty()) return PlannerParams();
  return ReadPlannerParams(LoadYamlFileWithIncludes(path), path);
}

std::vector<std::string> PlannerNames() {
  return {"dwa", "teb", "hteb", "mpteb", "orca", "sf"};
}

namespace {

std::unique_ptr<LocalPlanner> CreateBarePlanner(const std::string& name,
                                                const PlannerParams& params) {
  if (name == "dwa") {
    return std::make_unique<DwaPlanner>(params.teb, params.dwa);
  }
  if (name == "teb") {
    return std::make_unique<TebPlanner>(params.teb, &params.edges);
  }
  if (name == "hteb") {
    return std::make_unique<HomotopyTebPlanner>(params.teb, &params.edges,
                                                params.threads);
  }
  if (name == "orca")
    return std::make_unique<OrcaPlanner>(params.teb, params.orca);
  if (name == "sf") {
    return std::make_unique<SocialForcePlanner>(params.teb, params.sf);
  }
  if (name == "mpteb") {
    return std::make_unique<MptebPlanner>(params.teb, params.mpteb,
                                          &params.edges, params.threads);
  }
  std::string known;
  for (const std::string& n : PlannerNames()) {
    known += (known.empty() ? "" : ", ") + n;
  }
  throw InputError("unknown planner '" + name + "' (known: " + known + ")");
}

}  // namespace

std::unique_ptr<LocalPlanner> CreatePlanner(const std::string& name,
                                            const PlannerParams& params) {
  return WithStopReasons(CreateBarePlanner(name, params));
}

}  // namespace mpteb
