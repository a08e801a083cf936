#include "planners/mpteb_config.h"

#include <limits>
#include <utility>
#include <vector>

namespace mpteb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct DoubleField {
  const char* name;
  double MptebConfig::*member;
  double min;
  double max;
};

const std::vector<DoubleField>& DoubleFields() {
  static const std::vector<DoubleField> fields = {
      {"delta_mp", &MptebConfig::delta_mp, 0.0, 1e6},
      {"weight_human_like", &MptebConfig::weight_human_like, 0.0, 1e6},
      {"human_like_tolerance", &MptebConfig::human_like_tolerance, 0.0, 100.0},
      {"human_like_min_path", &MptebConfig::human_like_min_path, 0.0, 1000.0},
      {"weight_predicted_human", &MptebConfig::weight_predicted_human, 0.0,
       1e6},
      {"weight_predicted_human_inflation",
       &MptebConfig::weight_predicted_human_inflation, 0.0, 1e6},
      {"min_human_dist", &MptebConfig::min_human_dist, 0.0, 100.0},
      {"human_inflation_dist", &MptebConfig::human_inflation_dist, 0.0, 100.0},
      {"constant_velocity_sample", &MptebConfig::constant_velocity_sample, 0.0,
       0.99},
      {"weight_priority_side", &MptebConfig::weight_priority_side, 0.0, 1e6},
      {"priority_margin", &MptebConfig::priority_margin, 1e-3, 100.0},
      {"priority_range", &MptebConfig::priority_range, 1e-3, 1000.0},
      {"priority_oncoming_angle_deg", &MptebConfig::priority_oncoming_angle_deg,
       0.0, 180.0},
      {"weight_personal_space", &MptebConfig::weight_personal_space, 0.0, 1e6},
      {"personal_space_sigma_front", &MptebConfig::personal_space_sigma_front,
       1e-3, 100.0},
      {"personal_space_sigma_rear", &MptebConfig::personal_space_sigma_rear,
       1e-3, 100.0},
      {"personal_space_sigma_side", &MptebConfig::personal_space_sigma_side,
       1e-3, 100.0},
      {"people_range", &MptebConfig::people_range, 0.0, kInf},
      {"social_horizon", &MptebConfig::social_horizon, 0.0, kInf},
      {"class_meeting_horizon", &MptebConfig::class_meeting_horizon, 0.0, 60.0},
      {"class_person_inflation", &MptebConfig::class_person_inflation, -1.0,
       100.0},
      {"give_way_range", &MptebConfig::give_way_range, 0.0, 1000.0},
      {"give_way_width", &MptebConfig::give_way_width, -1.0, 100.0},
      {"give_way_advance", &MptebConfig::give_way_advance, 0.0, 100.0},
      {"weight_optimaltime_factor", &MptebConfig::weight_optimaltime_factor,
       0.0, 1e6},
  };
  return fields;
}

}  // namespace

std::set<std::string> MptebConfig::KnownKeys() {
  std::set<std::string> keys = {"base_planner",
                                "traffic_side",
                                "max_samples",
                                "priority_while_reversing",
                                "priority_frame",
                                "give_way",
                                "give_way_band_ignores_people",
                                "select_clear_of_predictions",
                                "priority_margin_within_walls"};
  for (const DoubleField& f : DoubleFields()) keys.insert(f.name);
  return keys;
}

void MptebConfig::ApplyYaml(const YamlMap& map) {
  map.CheckKeys(KnownKeys());
  for (const DoubleField& f : DoubleFields()) {
    if (map.Has(f.name)) this->*f.member = map.GetDouble(f.name, f.min, f.max);
  }
  base_planner = map.GetEnum("base_planner", {"teb", "hteb"}, base_planner);
  traffic_side = map.GetEnum("traffic_side", {"right", "left"}, traffic_side);
  priority_frame =
      map.GetEnum("priority_frame", {"robot", "person"}, priority_frame);
  max_samples = map.GetInt("max_samples", max_samples, 1, 100);
  priority_while_reversing =
      map.GetBool("priority_while_reversing", priority_while_reversing);
  give_way = map.GetBool("give_way", give_way);
  give_way_band_ignores_people =
      map.GetBool("give_way_band_ignores_people", give_way_band_ignores_people);
  select_clear_of_predictions =
      map.GetBool("select_clear_of_predictions", select_clear_of_predictions);
  priority_margin_within_walls =
      map.GetBool("priority_margin_within_walls", priority_margin_within_walls);
  if (human_inflation_dist < min_human_dist) {
    map.Fail("human_inflation_dist",
             "must be >= min_human_dist (" + std::to_string(min_human_dist) +
                 ")");
  }
}

}  // namespace mpteb
