#include "planners/dwa_config.h"

#include <variant>
#include <vector>

namespace mpteb {
namespace {

struct Field {
  const char* name;
  std::variant<double DwaConfig::*, int DwaConfig::*, bool DwaConfig::*> member;
  double min = 0.0;
  double max = 0.0;
};

const std::vector<Field>& Fields() {
  static const std::vector<Field>* fields = new std::vector<Field>{
      {"sim_time", &DwaConfig::sim_time, 0.1, 20.0},
      {"sim_granularity", &DwaConfig::sim_granularity, 1e-3, 1.0},
      {"angular_sim_granularity", &DwaConfig::angular_sim_granularity, 1e-3,
       3.2},
      {"sim_period", &DwaConfig::sim_period, 1e-3, 10.0},
      {"vx_samples", &DwaConfig::vx_samples, 1, 200},
      {"vth_samples", &DwaConfig::vth_samples, 1, 400},
      {"path_distance_bias", &DwaConfig::path_distance_bias, 0.0, 1e6},
      {"goal_distance_bias", &DwaConfig::goal_distance_bias, 0.0, 1e6},
      {"occdist_scale", &DwaConfig::occdist_scale, 0.0, 1e6},
      {"forward_point_distance", &DwaConfig::forward_point_distance, 0.0, 10.0},
      {"forward_velocity_bias", &DwaConfig::forward_velocity_bias, 0.0, 1e6},
      {"obstacle_cost_range", &DwaConfig::obstacle_cost_range, 1e-3, 100.0},
      {"lookahead_bias", &DwaConfig::lookahead_bias, 0.0, 1e6},
      {"lookahead_distance", &DwaConfig::lookahead_distance, 0.0, 100.0},
      {"collision_margin", &DwaConfig::collision_margin, 0.0, 10.0},
      {"local_goal_distance", &DwaConfig::local_goal_distance, 0.1, 1000.0},
      {"rotate_in_place_angle", &DwaConfig::rotate_in_place_angle, 0.0, 3.2},
      {"allow_backwards", &DwaConfig::allow_backwards},
  };
  return *fields;
}

}  // namespace

std::set<std::string> DwaConfig::KnownKeys() {
  std::set<std::string> keys;
  for (const Field& f : Fields()) keys.insert(f.name);
  return keys;
}

void DwaConfig::ApplyYaml(const YamlMap& map) {
  map.CheckKeys(KnownKeys());
  for (const Field& f : Fields()) {
    if (!map.Has(f.name)) continue;
    if (auto d = std::get_if<double DwaConfig::*>(&f.member)) {
      this->** d = map.GetDouble(f.name, f.min, f.max);
    } else if (auto i = std::get_if<int DwaConfig::*>(&f.member)) {
      this->** i =
          map.GetInt(f.name, static_cast<int>(f.min), static_cast<int>(f.max));
    } else if (auto b = std::get_if<bool DwaConfig::*>(&f.member)) {
      this->** b = map.GetBool(f.name);
    }
  }
}

}  // namespace mpteb
