#include "planners/crowd_agent_config.h"

#include <variant>
#include <vector>

namespace mpteb {
namespace {

// One key of a section: where it goes and its range.
template <typename Config>
struct Field {
  const char* name;
  std::variant<double Config::*, int Config::*, bool Config::*> member;
  double min = 0.0;
  double max = 0.0;
};

template <typename Config>
std::vector<Field<Config>> WithTracking(std::vector<Field<Config>> fields) {
  fields.push_back({"lookahead", &Config::lookahead, 0.0, 100.0});
  fields.push_back({"heading_gain", &Config::heading_gain, 1e-3, 100.0});
  fields.push_back({"control_period", &Config::control_period, 1e-3, 10.0});
  return fields;
}

template <typename Config>
std::set<std::string> Names(const std::vector<Field<Config>>& fields) {
  std::set<std::string> names;
  for (const auto& f : fields) names.insert(f.name);
  return names;
}

template <typename Config>
void Apply(const std::vector<Field<Config>>& fields, const YamlMap& map,
           Config* config) {
  map.CheckKeys(Names(fields));
  for (const auto& f : fields) {
    if (!map.Has(f.name)) continue;
    if (auto d = std::get_if<double Config::*>(&f.member)) {
      config->*(*d) = map.GetDouble(f.name, f.min, f.max);
    } else if (auto i = std::get_if<int Config::*>(&f.member)) {
      config->*(*i) =
          map.GetInt(f.name, static_cast<int>(f.min), static_cast<int>(f.max));
    } else if (auto b = std::get_if<bool Config::*>(&f.member)) {
      config->*(*b) = map.GetBool(f.name);
    }
  }
}

using Orca = OrcaPlannerConfig;
const std::vector<Field<Orca>>& OrcaFields() {
  static const auto* fields = new std::vector<Field<Orca>>(WithTracking<Orca>({
      {"neighbor_dist", &Orca::neighbor_dist, 0.0, 1e3},
      {"max_neighbors", &Orca::max_neighbors, 0, 10000},
      {"time_horizon", &Orca::time_horizon, 1e-3, 1e3},
      {"time_horizon_obst", &Orca::time_horizon_obst, 1e-3, 1e3},
      {"radius_margin", &Orca::radius_margin, 0.0, 10.0},
      {"people_reciprocal", &Orca::people_reciprocal},
  }));
  return *fields;
}

using Sf = SocialForcePlannerConfig;
const std::vector<Field<Sf>>& SocialForceFields() {
  static const auto* fields = new std::vector<Field<Sf>>(WithTracking<Sf>({
      {"tau", &Sf::tau, 1e-3, 100.0},
      {"strength", &Sf::strength, 0.0, 1e3},
      {"lambda", &Sf::lambda, 0.0, 100.0},
      {"gamma", &Sf::gamma, 1e-3, 100.0},
      {"n", &Sf::n, 0.0, 100.0},
      {"n_prime", &Sf::n_prime, 0.0, 100.0},
      {"reference_radius", &Sf::reference_radius, 0.0, 5.0},
      {"fov_deg", &Sf::fov_deg, 0.0, 360.0},
      {"behind_weight", &Sf::behind_weight, 0.0, 1.0},
      {"wall_strength", &Sf::wall_strength, 0.0, 1e4},
      {"wall_range", &Sf::wall_range, 1e-3, 10.0},
      {"wall_cutoff", &Sf::wall_cutoff, 0.0, 100.0},
      {"slow_for_bodies", &Sf::slow_for_bodies},
      {"collision_time", &Sf::collision_time, 1e-3, 10.0},
  }));
  return *fields;
}

}  // namespace

std::set<std::string> OrcaPlannerConfig::KnownKeys() {
  return Names(OrcaFields());
}
void OrcaPlannerConfig::ApplyYaml(const YamlMap& map) {
  Apply(OrcaFields(), map, this);
}

std::set<std::string> SocialForcePlannerConfig::KnownKeys() {
  return Names(SocialForceFields());
}
void SocialForcePlannerConfig::ApplyYaml(const YamlMap& map) {
  Apply(SocialForceFields(), map, this);
}

}  // namespace mpteb
