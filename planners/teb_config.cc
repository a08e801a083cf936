#include "planners/teb_config.h"

#include <limits>
#include <variant>
#include <vector>

#include "framework/input_error.h"

namespace mpteb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One YAML key bound to a field, with its allowed range.
struct Field {
  const char* name;
  std::variant<double TebConfig::*, int TebConfig::*, bool TebConfig::*> member;
  double min = -kInf;
  double max = kInf;
};

const std::vector<Field>& Fields() {
  // Limits and tolerances must be positive where teb divides by them or a
  // zero would stop the robot for good; weights are non-negative.
  static const std::vector<Field>* const fields = new std::vector<Field>{
      {"max_vel_x", &TebConfig::max_vel_x, 1e-3, 100},
      {"max_vel_x_backwards", &TebConfig::max_vel_x_backwards, 1e-3, 100},
      {"max_vel_theta", &TebConfig::max_vel_theta, 1e-3, 100},
      {"acc_lim_x", &TebConfig::acc_lim_x, 1e-3, 1000},
      {"acc_lim_theta", &TebConfig::acc_lim_theta, 1e-3, 1000},
      {"min_turning_radius", &TebConfig::min_turning_radius, 0, 1000},
      {"xy_goal_tolerance", &TebConfig::xy_goal_tolerance, 1e-4, 100},
      {"yaw_goal_tolerance", &TebConfig::yaw_goal_tolerance, 1e-4, 3.15},
      {"free_goal_vel", &TebConfig::free_goal_vel},
      {"teb_autosize", &TebConfig::teb_autosize},
      {"dt_ref", &TebConfig::dt_ref, 1e-3, 100},
      {"dt_hysteresis", &TebConfig::dt_hysteresis, 0, 100},
      {"min_samples", &TebConfig::min_samples, 2, 100000},
      {"max_samples", &TebConfig::max_samples, 2, 100000},
      {"global_plan_overwrite_orientation",
       &TebConfig::global_plan_overwrite_orientation},
      {"allow_init_with_backwards_motion",
       &TebConfig::allow_init_with_backwards_motion},
      {"exact_arc_length", &TebConfig::exact_arc_length},
      {"force_reinit_new_goal_dist", &TebConfig::force_reinit_new_goal_dist, 0,
       kInf},
      {"force_reinit_new_goal_angular",
       &TebConfig::force_reinit_new_goal_angular, 0, 7},
      {"feasibility_check_no_poses", &TebConfig::feasibility_check_no_poses, 0,
       100000},
      {"min_obstacle_dist", &TebConfig::min_obstacle_dist, 0, 100},
      {"inflation_dist", &TebConfig::inflation_dist, 0, 100},
      {"dynamic_obstacle_inflation_dist",
       &TebConfig::dynamic_obstacle_inflation_dist, 0, 100},
      {"include_dynamic_obstacles", &TebConfig::include_dynamic_obstacles},
      {"legacy_obstacle_association", &TebConfig::legacy_obstacle_association},
      {"obstacle_association_force_inclusion_factor",
       &TebConfig::obstacle_association_force_inclusion_factor, 0, 1000},
      {"obstacle_association_cutoff_factor",
       &TebConfig::obstacle_association_cutoff_factor, 0, 1000},
      {"obstacle_poses_affected", &TebConfig::obstacle_poses_affected, 0,
       100000},
      {"no_inner_iterations", &TebConfig::no_inner_iterations, 1, 10000},
      {"no_outer_iterations", &TebConfig::no_outer_iterations, 1, 10000},
      {"penalty_epsilon", &TebConfig::penalty_epsilon, 0, 10},
      {"weight_max_vel_x", &TebConfig::weight_max_vel_x, 0, 1e9},
      {"weight_max_vel_theta", &TebConfig::weight_max_vel_theta, 0, 1e9},
      {"weight_acc_lim_x", &TebConfig::weight_acc_lim_x, 0, 1e9},
      {"weight_acc_lim_theta", &TebConfig::weight_acc_lim_theta, 0, 1e9},
      {"weight_kinematics_nh", &TebConfig::weight_kinematics_nh, 0, 1e9},
      {"weight_kinematics_forward_drive",
       &TebConfig::weight_kinematics_forward_drive, 0, 1e9},
      {"weight_kinematics_turning_radius",
       &TebConfig::weight_kinematics_turning_radius, 0, 1e9},
      {"weight_optimaltime", &TebConfig::weight_optimaltime, 0, 1e9},
      {"weight_shortest_path", &TebConfig::weight_shortest_path, 0, 1e9},
      {"weight_obstacle", &TebConfig::weight_obstacle, 0, 1e9},
      {"weight_inflation", &TebConfig::weight_inflation, 0, 1e9},
      {"weight_dynamic_obstacle", &TebConfig::weight_dynamic_obstacle, 0, 1e9},
      {"weight_dynamic_obstacle_inflation",
       &TebConfig::weight_dynamic_obstacle_inflation, 0, 1e9},
      {"weight_viapoint", &TebConfig::weight_viapoint, 0, 1e9},
      {"weight_prefer_rotdir", &TebConfig::weight_prefer_rotdir, 0, 1e9},
      {"weight_adapt_factor", &TebConfig::weight_adapt_factor, 1, 1000},
      {"enable_homotopy_class_planning",
       &TebConfig::enable_homotopy_class_planning},
      {"max_number_classes", &TebConfig::max_number_classes, 1, 100},
      {"selection_cost_hysteresis", &TebConfig::selection_cost_hysteresis, 0,
       1000},
      {"selection_prefer_initial_plan",
       &TebConfig::selection_prefer_initial_plan, 0, 1000},
      {"selection_obst_cost_scale", &TebConfig::selection_obst_cost_scale, 0,
       1e9},
      {"h_signature_threshold", &TebConfig::h_signature_threshold, 0, 1000},
      {"selection_alternative_time_cost",
       &TebConfig::selection_alternative_time_cost},
      {"selection_screening_iterations",
       &TebConfig::selection_screening_iterations, 0, 100},
      {"selection_screening_keep", &TebConfig::selection_screening_keep, 1,
       100},
      {"oscillation_recovery", &TebConfig::oscillation_recovery},
      {"oscillation_v_eps", &TebConfig::oscillation_v_eps, 0, 1},
      {"oscillation_omega_eps", &TebConfig::oscillation_omega_eps, 0, 1},
      {"oscillation_recovery_min_duration",
       &TebConfig::oscillation_recovery_min_duration, 0, 1e6},
      {"oscillation_filter_duration", &TebConfig::oscillation_filter_duration,
       0, 1e6},
      {"num_threads", &TebConfig::num_threads, 1, 256},
      {"optimization_verbose", &TebConfig::optimization_verbose},
      {"retime_band", &TebConfig::retime_band},
      {"init_around_obstacles", &TebConfig::init_around_obstacles},
      {"stall_recovery", &TebConfig::stall_recovery},
      {"stall_v_eps", &TebConfig::stall_v_eps, 0, 100},
      {"stall_recovery_cycles", &TebConfig::stall_recovery_cycles, 1, 1000000},
      {"detour_recovery", &TebConfig::detour_recovery},
      {"detour_recovery_length", &TebConfig::detour_recovery_length, 0, 1000},
      {"segment_obstacle_edges", &TebConfig::segment_obstacle_edges},
      {"skip_zero_hinges", &TebConfig::skip_zero_hinges},
  };
  return *fields;
}

}  // namespace

const std::set<std::string>& TebConfig::IgnoredRosKeys() {
  // teb parameters that configure ROS plumbing, visualisation or the costmap
  // converter: meaningful only inside ROS, accepted so a teb file loads.
  static const std::set<std::string>* const keys = new std::set<std::string>{
      "odom_topic", "map_frame", "global_plan_viapoint_sep",
      "global_plan_prune_distance", "max_global_plan_lookahead_dist",
      "publish_feedback", "shrink_horizon_backup",
      "shrink_horizon_min_duration", "costmap_converter_plugin",
      "costmap_converter_spin_thread", "costmap_converter_rate",
      "costmap_obstacles_behind_robot_dist", "visualize_hc_graph",
      "visualize_with_time_as_z_axis_scale", "via_points_ordered",
      "control_look_ahead_poses", "prevent_look_ahead_poses_near_goal",
      "complete_global_plan", "is_footprint_dynamic", "use_proportional_saturation",
      "transform_tolerance", "optimization_activate",
      "roadmap_graph_no_samples", "roadmap_graph_area_width",
      "roadmap_graph_area_length_scale", "h_signature_prescaler",
      "obstacle_heading_threshold", "switching_blocking_period",
      "viapoints_all_candidates", "delete_detours_backwards",
      "max_ratio_detours_duration_best_duration", "simple_exploration",
      "selection_viapoint_cost_scale", "selection_alternative_time_cost",
      "selection_dropping_probability", "obstacle_keypoint_offset",
      "obstacle_cost_exponent", "weight_velocity_obstacle_ratio",
      "divergence_detection_enable", "divergence_detection_max_chi_squared",
      "max_vel_y", "acc_lim_y", "weight_max_vel_y", "weight_acc_lim_y",
      "wheelbase", "cmd_angle_instead_rotvel", "max_vel_trans",
      "enable_multithreading", "max_number_plans_in_current_class",
      "include_costmap_obstacles"};
  return *keys;
}

std::set<std::string> TebConfig::KnownKeys() {
  std::set<std::string> keys = {"footprint_model", "solver", "solver_backend"};
  for (const Field& f : Fields()) keys.insert(f.name);
  return keys;
}

void TebConfig::ApplyYaml(const YamlMap& input) {
  YamlMap map = input;
  if (input.Has("TebLocalPlannerROS")) {
    map = input.GetMap("TebLocalPlannerROS");
  }
  std::set<std::string> allowed = KnownKeys();
  allowed.insert(IgnoredRosKeys().begin(), IgnoredRosKeys().end());
  map.CheckKeys(allowed);

  for (const Field& f : Fields()) {
    if (!map.Has(f.name)) continue;
    if (auto d = std::get_if<double TebConfig::*>(&f.member)) {
      this->**d = map.GetDouble(f.name, f.min, f.max);
    } else if (auto i = std::get_if<int TebConfig::*>(&f.member)) {
      this->**i = map.GetInt(f.name, static_cast<int>(f.min),
                             static_cast<int>(f.max));
    } else if (auto b = std::get_if<bool TebConfig::*>(&f.member)) {
      this->**b = map.GetBool(f.name);
    }
  }
  if (map.Has("footprint_model")) {
    footprint = ReadFootprint(map.GetMap("footprint_model"));
  }
  solver = map.GetEnum("solver", {"levenberg_marquardt", "dogleg"}, solver);
  solver_backend =
      map.GetEnum("solver_backend", {"sparse_lm", "ceres"}, solver_backend);
  Validate(map.source());
}

void TebConfig::Validate(const std::string& source) const {
  auto fail = [&](const std::string& what) {
    throw InputError(source + ": " + what);
  };
  if (dt_hysteresis >= dt_ref) {
    fail("key 'dt_hysteresis': must be smaller than dt_ref (" +
         std::to_string(dt_ref) + "), got " + std::to_string(dt_hysteresis));
  }
  if (min_samples > max_samples) {
    fail("key 'min_samples': must not exceed max_samples (" +
         std::to_string(max_samples) + ")");
  }
}

RobotFootprint ReadFootprint(const YamlMap& map) {
  const std::string type =
      map.GetEnum("type", {"point", "circular", "two_circles", "polygon"});
  if (type == "point") {
    map.CheckKeys({"type"});
    return RobotFootprint::Point();
  }
  if (type == "circular") {
    map.CheckKeys({"type", "radius"});
    return RobotFootprint::Circular(map.GetDouble("radius", 1e-3, 100));
  }
  if (type == "two_circles") {
    map.CheckKeys({"type", "front_offset", "front_radius", "rear_offset",
                   "rear_radius"});
    return RobotFootprint::TwoCircles(
        map.GetDouble("front_offset", -100, 100),
        map.GetDouble("front_radius", 1e-3, 100),
        map.GetDouble("rear_offset", -100, 100),
        map.GetDouble("rear_radius", 1e-3, 100));
  }
  map.CheckKeys({"type", "vertices"});
  const YAML::Node vertices = map.node()["vertices"];
  if (!vertices || !vertices.IsSequence() || vertices.size() < 3) {
    map.Fail("vertices", "expected a list of at least 3 [x, y] points");
  }
  std::vector<Eigen::Vector2d> points;
  for (const std::vector<double>& xy : map.GetDoubleTuples("vertices", 2)) {
    points.emplace_back(xy[0], xy[1]);
  }
  return RobotFootprint::Polygon(points);
}

}  // namespace mpteb
