#include "planners/planner_factory.h"

#include <algorithm>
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

std::vector<OptionDoc> DescribePlannerParams(const std::string& planner) {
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

YAML::Node WithTermSettings(const YAML::Node& params, const YAML::Node& terms,
                            const std::string& source,
                            const TermRegistry& registry) {
  YAML::Node out = YAML::Clone(params);
  if (!terms || terms.IsNull()) return out;
  if (!terms.IsMap()) {
    throw InputError(source +
                     ": expected a map of term name -> section (terms: " +
                     registry.NamesList() + ")");
  }
  if (out && !out.IsNull() && !out.IsMap()) {
    throw InputError(source + ": the parameters must be a map");
  }
  std::vector<std::string> listed = MptebConfig().terms;
  // (A default YAML::Node is a defined null, so the list's presence is
  // looked up, not tested on a node.)
  // Looked up on a const node: a non-const operator[] may add the key.
  const YAML::Node& read = out;
  const bool has_list = read && read.IsMap() && read["mpteb"] &&
                        read["mpteb"].IsMap() && read["mpteb"]["terms"];
  // A malformed list is left to ReadPlannerParams to report.
  bool appendable = true;
  if (has_list) {
    const YAML::Node file_list = read["mpteb"]["terms"];
    listed.clear();
    if (!file_list.IsSequence()) appendable = false;
    for (size_t i = 0; appendable && i < file_list.size(); ++i) {
      if (!file_list[i].IsScalar()) {
        appendable = false;
        break;
      }
      listed.push_back(file_list[i].Scalar());
    }
  }
  YAML::Node mpteb_section(YAML::NodeType::Map);
  bool list_changed = false;
  for (const auto& item : terms) {
    const std::string name = item.first.Scalar();
    if (!registry.Contains(name)) {
      const std::string nearest = NearestName(name, registry.Names());
      throw InputError(
          source + ": term '" + name + "': unknown term" +
          (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)") +
          "; known terms: " + registry.NamesList());
    }
    const YAML::Node section = item.second;
    if (!section.IsMap()) {
      throw InputError(source + ": term '" + name +
                       "': expected a map of its keys, e.g. {enabled: true, "
                       "weight: 10}");
    }
    const YAML::Node enabled = section["enabled"];
    const bool disabled =
        enabled && enabled.IsScalar() && enabled.Scalar() == "false";
    const bool is_listed =
        std::find(listed.begin(), listed.end(), name) != listed.end();
    // An unlisted term switched off is off already (and a section for it
    // would be refused).
    if (disabled && !is_listed) continue;
    if (!is_listed && appendable) {
      listed.push_back(name);
      list_changed = true;
    }
    mpteb_section[name] = YAML::Clone(section);
  }
  if (list_changed) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const std::string& t : listed) list.push_back(t);
    mpteb_section["terms"] = list;
  }
  YAML::Node over(YAML::NodeType::Map);
  over["mpteb"] = mpteb_section;
  return MergeYaml(out, over);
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
