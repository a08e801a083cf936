#ifndef MPTEB_FRAMEWORK_EDGE_CONFIG_H_
#define MPTEB_FRAMEWORK_EDGE_CONFIG_H_

#include <map>
#include <string>
#include <vector>

#include "framework/edge_registry.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {

// Switches for ablations, applied when a graph is turned into a Ceres
// problem, whatever planner built the graph: an edge type can be switched
// off, or its weights scaled, without recompiling.  In YAML:
//
//   edges:
//     priority_side: {enabled: false}
//     velocity: {weight_scale: 2.0}
//
// The absolute weights are the planner's parameters (weight_max_vel_x, ...);
// weight_scale multiplies whatever the planner set.
struct EdgeSetting {
  bool enabled = true;
  double weight_scale = 1.0;
};

class EdgeConfig {
 public:
  EdgeConfig() = default;

  // Parses the map under `edges:`.  An unknown edge name, an unknown key or a
  // bad value throws InputError naming `source`, the key and what is
  // expected (listing the known edge names).  `path` is the key path of the
  // node itself, for messages.
  static EdgeConfig FromYaml(const YAML::Node& node,
                             const EdgeRegistry& registry,
                             const std::string& source,
                             const std::string& path = "edges");
  // The same with the known edge type names given directly: a registry's
  // names and those of the edges that a program's own cost terms add.
  static EdgeConfig FromYaml(const YAML::Node& node,
                             const std::vector<std::string>& known_names,
                             const std::string& source,
                             const std::string& path = "edges");

  void Set(const std::string& name, const EdgeSetting& setting);
  bool Enabled(const std::string& name) const;
  double WeightScale(const std::string& name) const;
  const std::map<std::string, EdgeSetting>& settings() const {
    return settings_;
  }

 private:
  std::map<std::string, EdgeSetting> settings_;
};

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_EDGE_CONFIG_H_
