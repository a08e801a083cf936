#include "framework/edge_config.h"

#include <algorithm>

#include "framework/input_error.h"
#include "framework/yaml_util.h"
#include "glog/logging.h"

namespace mpteb {

EdgeConfig EdgeConfig::FromYaml(const YAML::Node& node,
                                const EdgeRegistry& registry,
                                const std::string& source,
                                const std::string& path) {
  return FromYaml(node, registry.Names(), source, path);
}

EdgeConfig EdgeConfig::FromYaml(const YAML::Node& node,
                                const std::vector<std::string>& known_names,
                                const std::string& source,
                                const std::string& path) {
  EdgeConfig config;
  const YamlMap map(node, source, path);
  std::vector<std::string> known = known_names;
  std::sort(known.begin(), known.end());
  known.erase(std::unique(known.begin(), known.end()), known.end());
  std::string list;
  for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
  for (const auto& item : map.node()) {
    const std::string name = item.first.as<std::string>();
    if (!std::binary_search(known.begin(), known.end(), name)) {
      const std::string nearest = NearestName(name, known);
      map.Fail(name,
               "unknown edge type" +
                   (nearest.empty() ? std::string()
                                    : " (did you mean '" + nearest + "'?)") +
                   "; known edge types: " + list);
    }
    const YamlMap entry = map.GetMap(name);
    entry.CheckKeys({"enabled", "weight_scale"});
    EdgeSetting setting;
    setting.enabled = entry.GetBool("enabled", true);
    setting.weight_scale = entry.GetDouble("weight_scale", 1.0, 0.0, 1e9);
    config.Set(name, setting);
  }
  return config;
}

void EdgeConfig::Set(const std::string& name, const EdgeSetting& setting) {
  CHECK(setting.weight_scale >= 0.0);
  settings_[name] = setting;
}

bool EdgeConfig::Enabled(const std::string& name) const {
  auto it = settings_.find(name);
  return it == settings_.end() || it->second.enabled;
}

double EdgeConfig::WeightScale(const std::string& name) const {
  auto it = settings_.find(name);
  return it == settings_.end() ? 1.0 : it->second.weight_scale;
}

}  // namespace mpteb
