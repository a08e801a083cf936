#include "planners/teb_config.h"

#include <limits>
#include <vector>

#include "framework/input_error.h"

namespace mpteb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

const OptionTable<TebConfig>& TebConfig::Options() {
  // Limits and tolerances must be positive where teb divides by them or a
  // zero would stop the robot for good; weights are non-negative.
  static const OptionTable<TebConfig>* const table =
      &(*new OptionTable<TebConfig>())
           .Double("max_vel_x", &TebConfig::max_vel_x, "m/s", 1e-3, 100,
                   "forward velocity limit")
           .Double("max_vel_x_backwards", &TebConfig::max_vel_x_backwards,
                   "m/s", 1e-3, 100, "backward velocity limit")
           .Double("max_vel_theta", &TebConfig::max_vel_theta, "rad/s", 1e-3,
                   100, "angular velocity limit")
           .Double("acc_lim_x", &TebConfig::acc_lim_x, "m/s^2", 1e-3, 1000,
                   "linear acceleration limit")
           .Double("acc_lim_theta", &TebConfig::acc_lim_theta, "rad/s^2", 1e-3,
                   1000, "angular acceleration limit")
           .Double("min_turning_radius", &TebConfig::min_turning_radius, "m", 0,
                   1000,
                   "> 0: car-like kinematics with this radius; 0: diff drive")
           .Double("xy_goal_tolerance", &TebConfig::xy_goal_tolerance, "m",
                   1e-4, 100, "goal reached within this distance")
           .Double("yaw_goal_tolerance", &TebConfig::yaw_goal_tolerance, "rad",
                   1e-4, 3.15, "and within this heading")
           .Bool("free_goal_vel", &TebConfig::free_goal_vel,
                 "the band may arrive at the goal with any velocity")
           .Bool("teb_autosize", &TebConfig::teb_autosize,
                 "insert and remove poses to keep dT near dt_ref")
           .Double("dt_ref", &TebConfig::dt_ref, "s", 1e-3, 100,
                   "the time step the band is resized to")
           .Double("dt_hysteresis", &TebConfig::dt_hysteresis, "s", 0, 100,
                   "resize only when dT leaves dt_ref +- this")
           .Int("min_samples", &TebConfig::min_samples, "", 2, 100000,
                "the band's fewest poses")
           .Int("max_samples", &TebConfig::max_samples, "", 2, 100000,
                "the band's most poses (teb's name: poses, not predictions)")
           .Bool("global_plan_overwrite_orientation",
                 &TebConfig::global_plan_overwrite_orientation,
                 "recompute the global plan's headings")
           .Bool("allow_init_with_backwards_motion",
                 &TebConfig::allow_init_with_backwards_motion,
                 "a goal behind the robot starts a backwards band")
           .Bool("init_turn_on_the_spot", &TebConfig::init_turn_on_the_spot,
                 "a cold band whose path leaves behind the robot starts "
                 "with a turn on the spot")
           .Bool("exact_arc_length", &TebConfig::exact_arc_length,
                 "velocities from the arc, not the chord, between poses")
           .Double("force_reinit_new_goal_dist",
                   &TebConfig::force_reinit_new_goal_dist, "m", 0, kInf,
                   "a goal moved farther than this starts a new band")
           .Double("force_reinit_new_goal_angular",
                   &TebConfig::force_reinit_new_goal_angular, "rad", 0, 7,
                   "or turned more than this")
           .Int("feasibility_check_no_poses",
                &TebConfig::feasibility_check_no_poses, "", 0, 100000,
                "poses checked against moving obstacles (people) before a band "
                "is commanded")
           .Double("min_obstacle_dist", &TebConfig::min_obstacle_dist, "m", 0,
                   100, "clearance wanted from obstacles (robot surface)")
           .Double("inflation_dist", &TebConfig::inflation_dist, "m", 0, 100,
                   "soft clearance beyond min_obstacle_dist")
           .Double("dynamic_obstacle_inflation_dist",
                   &TebConfig::dynamic_obstacle_inflation_dist, "m", 0, 100,
                   "soft clearance from moving obstacles")
           .Bool("include_dynamic_obstacles",
                 &TebConfig::include_dynamic_obstacles,
                 "moving obstacles get constant-velocity terms")
           .Bool("legacy_obstacle_association",
                 &TebConfig::legacy_obstacle_association,
                 "teb's old association: each obstacle on the poses around its "
                 "nearest")
           .Double(
               "obstacle_association_force_inclusion_factor",
               &TebConfig::obstacle_association_force_inclusion_factor, "", 0,
               1000,
               "obstacles within this x min_obstacle_dist always get a term")
           .Double("obstacle_association_cutoff_factor",
                   &TebConfig::obstacle_association_cutoff_factor, "", 0, 1000,
                   "none beyond this x min_obstacle_dist")
           .Int("obstacle_poses_affected", &TebConfig::obstacle_poses_affected,
                "", 0, 100000, "legacy association: poses per obstacle")
           .Int("no_inner_iterations", &TebConfig::no_inner_iterations, "", 1,
                10000, "solver iterations per outer iteration")
           .Int("no_outer_iterations", &TebConfig::no_outer_iterations, "", 1,
                10000, "rebuild-and-solve rounds per planning call")
           .Double("penalty_epsilon", &TebConfig::penalty_epsilon, "", 0, 10,
                   "safety margin added inside the hinge penalties")
           .Double("weight_max_vel_x", &TebConfig::weight_max_vel_x, "", 0, 1e9,
                   "weight of the linear velocity limit")
           .Double("weight_max_vel_theta", &TebConfig::weight_max_vel_theta, "",
                   0, 1e9, "weight of the angular velocity limit")
           .Double("weight_acc_lim_x", &TebConfig::weight_acc_lim_x, "", 0, 1e9,
                   "weight of the linear acceleration limit")
           .Double("weight_acc_lim_theta", &TebConfig::weight_acc_lim_theta, "",
                   0, 1e9, "weight of the angular acceleration limit")
           .Double("weight_kinematics_nh", &TebConfig::weight_kinematics_nh, "",
                   0, 1e9, "weight of the nonholonomic constraint")
           .Double("weight_kinematics_forward_drive",
                   &TebConfig::weight_kinematics_forward_drive, "", 0, 1e9,
                   "weight against driving backwards")
           .Double("weight_kinematics_turning_radius",
                   &TebConfig::weight_kinematics_turning_radius, "", 0, 1e9,
                   "weight of the minimum turning radius")
           .Double("weight_optimaltime", &TebConfig::weight_optimaltime, "", 0,
                   1e9,
                   "weight of the time term (teb, hteb; mpteb uses "
                   "mpteb.weight_optimaltime)")
           .Double("weight_shortest_path", &TebConfig::weight_shortest_path, "",
                   0, 1e9, "weight of the path length term")
           .Double("weight_obstacle", &TebConfig::weight_obstacle, "", 0, 1e9,
                   "weight of the obstacle clearance")
           .Double("weight_inflation", &TebConfig::weight_inflation, "", 0, 1e9,
                   "weight of the soft obstacle clearance")
           .Double("weight_dynamic_obstacle",
                   &TebConfig::weight_dynamic_obstacle, "", 0, 1e9,
                   "weight of the moving-obstacle clearance")
           .Double("weight_dynamic_obstacle_inflation",
                   &TebConfig::weight_dynamic_obstacle_inflation, "", 0, 1e9,
                   "weight of its soft clearance")
           .Double("weight_viapoint", &TebConfig::weight_viapoint, "", 0, 1e9,
                   "weight of the via-point attraction")
           .Double("weight_prefer_rotdir", &TebConfig::weight_prefer_rotdir, "",
                   0, 1e9,
                   "weight of the preferred turning direction (oscillation "
                   "recovery)")
           .Double(
               "weight_adapt_factor", &TebConfig::weight_adapt_factor, "", 1,
               1000,
               "penalty weights are multiplied by this every outer iteration")
           .Bool("enable_homotopy_class_planning",
                 &TebConfig::enable_homotopy_class_planning,
                 "hteb: plan several homotopy classes (false: the shortest "
                 "alone)")
           .Int("max_number_classes", &TebConfig::max_number_classes, "", 1,
                100, "hteb: at most this many classes per cycle")
           .Double("selection_cost_hysteresis",
                   &TebConfig::selection_cost_hysteresis, "", 0, 1000,
                   "hteb: the class in use competes at cost x this")
           .Double("selection_prefer_initial_plan",
                   &TebConfig::selection_prefer_initial_plan, "", 0, 1000,
                   "hteb: the global plan's class competes at cost x this")
           .Double("selection_obst_cost_scale",
                   &TebConfig::selection_obst_cost_scale, "", 0, 1e9,
                   "accepted, not used (planners/README.md)")
           .Double("h_signature_threshold", &TebConfig::h_signature_threshold,
                   "", 0, 1000, "accepted, not used (planners/README.md)")
           .Bool("selection_alternative_time_cost",
                 &TebConfig::selection_alternative_time_cost,
                 "bands compared with the time cost replaced by their duration")
           .Int("selection_screening_iterations",
                &TebConfig::selection_screening_iterations, "", 0, 100,
                "hteb: outer iterations every class gets before the selection "
                "(0: all in full)")
           .Int("selection_screening_keep",
                &TebConfig::selection_screening_keep, "", 1, 100,
                "hteb: the best this many then get the rest")
           .Bool("oscillation_recovery", &TebConfig::oscillation_recovery,
                 "detect oscillating commands and prefer one turning direction")
           .Double("oscillation_v_eps", &TebConfig::oscillation_v_eps, "m/s", 0,
                   1, "oscillation: linear commands below this count as zero")
           .Double("oscillation_omega_eps", &TebConfig::oscillation_omega_eps,
                   "rad/s", 0, 1,
                   "oscillation: angular commands below this count as zero")
           .Double("oscillation_recovery_min_duration",
                   &TebConfig::oscillation_recovery_min_duration, "s", 0, 1e6,
                   "oscillation: keep the preferred direction this long")
           .Double("oscillation_filter_duration",
                   &TebConfig::oscillation_filter_duration, "s", 0, 1e6,
                   "accepted, not used (the detector looks at the last 10 "
                   "commands)")
           .Int("num_threads", &TebConfig::num_threads, "", 1, 256,
                "Ceres' threads per solve (solver_backend ceres only)")
           .Bool("optimization_verbose", &TebConfig::optimization_verbose,
                 "print the solver's progress")
           .Bool("retime_band", &TebConfig::retime_band,
                 "stretch intervals after the solve so the band keeps its "
                 "limits exactly")
           .Bool("init_around_obstacles", &TebConfig::init_around_obstacles,
                 "teb: a cold band starts on the shortest path around the "
                 "obstacles")
           .Bool("stall_recovery", &TebConfig::stall_recovery,
                 "drop a warm band that holds the robot still")
           .Double("stall_v_eps", &TebConfig::stall_v_eps, "m/s", 0, 100,
                   "stall: robot velocities below this count as still")
           .Int("stall_recovery_cycles", &TebConfig::stall_recovery_cycles, "",
                1, 1000000, "stall: after this many calls in a row")
           .Bool("detour_recovery", &TebConfig::detour_recovery,
                 "a warm band driving backwards meets a band started cold")
           .Double("detour_recovery_length", &TebConfig::detour_recovery_length,
                   "m", 0, 1000,
                   "detour: when it drives backwards over more than this")
           .Bool("segment_obstacle_edges", &TebConfig::segment_obstacle_edges,
                 "obstacle terms between band poses too")
           .Bool("skip_zero_hinges", &TebConfig::skip_zero_hinges,
                 "sparse_lm: no Jacobian for a penalty term at rest")
           .Enum("solver", &TebConfig::solver,
                 {"levenberg_marquardt", "dogleg"}, "the trust-region strategy")
           .Enum("solver_backend", &TebConfig::solver_backend,
                 {"sparse_lm", "ceres"},
                 "who runs it: the framework's own LM loop or ceres::Solve");
  return *table;
}

const std::set<std::string>& TebConfig::IgnoredRosKeys() {
  // teb parameters that configure ROS plumbing, visualisation or the costmap
  // converter: meaningful only inside ROS, accepted so a teb file loads.
  static const std::set<std::string>* const keys =
      new std::set<std::string>{"odom_topic",
                                "map_frame",
                                "global_plan_viapoint_sep",
                                "global_plan_prune_distance",
                                "max_global_plan_lookahead_dist",
                                "publish_feedback",
                                "shrink_horizon_backup",
                                "shrink_horizon_min_duration",
                                "costmap_converter_plugin",
                                "costmap_converter_spin_thread",
                                "costmap_converter_rate",
                                "costmap_obstacles_behind_robot_dist",
                                "visualize_hc_graph",
                                "visualize_with_time_as_z_axis_scale",
                                "via_points_ordered",
                                "control_look_ahead_poses",
                                "prevent_look_ahead_poses_near_goal",
                                "complete_global_plan",
                                "is_footprint_dynamic",
                                "use_proportional_saturation",
                                "transform_tolerance",
                                "optimization_activate",
                                "roadmap_graph_no_samples",
                                "roadmap_graph_area_width",
                                "roadmap_graph_area_length_scale",
                                "h_signature_prescaler",
                                "obstacle_heading_threshold",
                                "switching_blocking_period",
                                "viapoints_all_candidates",
                                "delete_detours_backwards",
                                "max_ratio_detours_duration_best_duration",
                                "simple_exploration",
                                "selection_viapoint_cost_scale",
                                "selection_alternative_time_cost",
                                "selection_dropping_probability",
                                "obstacle_keypoint_offset",
                                "obstacle_cost_exponent",
                                "weight_velocity_obstacle_ratio",
                                "divergence_detection_enable",
                                "divergence_detection_max_chi_squared",
                                "max_vel_y",
                                "acc_lim_y",
                                "weight_max_vel_y",
                                "weight_acc_lim_y",
                                "wheelbase",
                                "cmd_angle_instead_rotvel",
                                "max_vel_trans",
                                "enable_multithreading",
                                "max_number_plans_in_current_class",
                                "include_costmap_obstacles"};
  return *keys;
}

std::set<std::string> TebConfig::KnownKeys() {
  std::set<std::string> keys = Options().Keys();
  keys.insert("footprint_model");
  return keys;
}

std::vector<OptionDoc> TebConfig::Describe() const {
  std::vector<OptionDoc> docs;
  Options().Describe(*this, "", &docs);
  docs.push_back({"footprint_model", "{type: point}", "m",
                  "point|circular|two_circles|polygon",
                  "the robot's outline: {type: circular, radius: r}, ... "
                  "(README.md, scene files)"});
  return docs;
}

void TebConfig::ApplyYaml(const YamlMap& input) {
  YamlMap map = input;
  if (input.Has("TebLocalPlannerROS")) {
    // Keys beside it would be ignored: the file is one or the other.
    for (const auto& item : input.node()) {
      const std::string key = item.first.as<std::string>();
      if (key != "TebLocalPlannerROS") {
        input.Fail(key,
                   "a teb key beside TebLocalPlannerROS: put it under "
                   "TebLocalPlannerROS or give every teb key at the top level");
      }
    }
    map = input.GetMap("TebLocalPlannerROS");
  }
  std::set<std::string> extra = IgnoredRosKeys();
  extra.insert("footprint_model");
  Options().Read(map, this, extra);
  if (map.Has("footprint_model")) {
    footprint = ReadFootprint(map.GetMap("footprint_model"));
  }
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
    map.CheckKeys(
        {"type", "front_offset", "front_radius", "rear_offset", "rear_radius"});
    return RobotFootprint::TwoCircles(map.GetDouble("front_offset", -100, 100),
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
