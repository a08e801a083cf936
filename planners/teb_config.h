#ifndef MPTEB_PLANNERS_TEB_CONFIG_H_
#define MPTEB_PLANNERS_TEB_CONFIG_H_

#include <set>
#include <string>
#include <vector>

#include "edges/robot_footprint.h"
#include "framework/options.h"
#include "framework/yaml_util.h"

namespace mpteb {

// The TEB planner's parameters, with teb_local_planner's names and defaults
// (its teb_config.h), so that a user's teb YAML works as it is.  Read with
// ApplyYaml: a flat map of these names, optionally under a
// `TebLocalPlannerROS:` key as in a ROS parameter file.
struct TebConfig {
  // Robot.
  double max_vel_x = 0.4;            // m/s
  double max_vel_x_backwards = 0.2;  // m/s
  double max_vel_theta = 0.3;        // rad/s
  double acc_lim_x = 0.5;            // m/s^2
  double acc_lim_theta = 0.5;        // rad/s^2
  double min_turning_radius = 0.0;   // m; > 0 selects car-like kinematics
  RobotFootprint footprint = RobotFootprint::Point();

  // Goal tolerance.
  double xy_goal_tolerance = 0.2;   // m
  double yaw_goal_tolerance = 0.2;  // rad
  bool free_goal_vel = false;

  // Trajectory.
  bool teb_autosize = true;
  double dt_ref = 0.3;         // s
  double dt_hysteresis = 0.1;  // s
  int min_samples = 3;
  int max_samples = 500;
  bool global_plan_overwrite_orientation = true;
  bool allow_init_with_backwards_motion = false;
  // mpteb's own: a cold band whose path leaves behind the robot (more than
  // 90 degrees from its heading) starts with a turn on the spot
  // (TimedElasticBand::TurnOnTheSpotFirst); started facing away, the band
  // settles for reversing along its path, and warm starts keep it.
  bool init_turn_on_the_spot = true;
  bool exact_arc_length = false;
  double force_reinit_new_goal_dist = 1.0;                              // m
  double force_reinit_new_goal_angular = 0.5 * 3.14159265358979323846;  // rad
  int feasibility_check_no_poses = 5;

  // Obstacles.
  double min_obstacle_dist = 0.5;                // m
  double inflation_dist = 0.6;                   // m
  double dynamic_obstacle_inflation_dist = 0.6;  // m
  bool include_dynamic_obstacles = true;
  bool legacy_obstacle_association = false;
  double obstacle_association_force_inclusion_factor = 1.5;
  double obstacle_association_cutoff_factor = 5.0;
  int obstacle_poses_affected = 25;

  // Optimisation.
  int no_inner_iterations = 5;
  int no_outer_iterations = 4;
  double penalty_epsilon = 0.05;
  double weight_max_vel_x = 2.0;
  double weight_max_vel_theta = 1.0;
  double weight_acc_lim_x = 1.0;
  double weight_acc_lim_theta = 1.0;
  double weight_kinematics_nh = 1000.0;
  double weight_kinematics_forward_drive = 1.0;
  double weight_kinematics_turning_radius = 1.0;
  double weight_optimaltime = 1.0;
  double weight_shortest_path = 0.0;
  double weight_obstacle = 50.0;
  double weight_inflation = 0.1;
  double weight_dynamic_obstacle = 50.0;
  double weight_dynamic_obstacle_inflation = 0.1;
  double weight_viapoint = 1.0;
  double weight_prefer_rotdir = 50.0;
  double weight_adapt_factor = 2.0;

  // Homotopy class planning (used by the hteb planner).
  bool enable_homotopy_class_planning = true;
  int max_number_classes = 5;
  double selection_cost_hysteresis = 1.0;
  double selection_prefer_initial_plan = 0.95;
  double selection_obst_cost_scale = 100.0;
  // teb's selection_alternative_time_cost: the bands are compared (hteb's
  // selection, teb's detour rival) on their total cost with the
  // time-optimal terms' cost (sum of w dT^2) replaced by the band's duration
  // (sum of dT, s), as teb_local_planner's computeCurrentCost does.  With
  // auto-resize every dT stays near dt_ref, so sum dT^2 grows only as
  // duration * dt_ref: a warm band that loops to 15 s for 4 m to the goal
  // then costs barely 1 more than a direct band of 8 s, and wins against
  // it on any other term.  Off, as teb's default.
  bool selection_alternative_time_cost = false;
  double h_signature_threshold = 0.1;
  // mpteb's own: with several classes, every band first gets this many
  // outer iterations, the selection_screening_keep best bands by the
  // selection (with the hysteresis above) on those costs get the remaining
  // ones, and the selection is made among those (the next screened band is
  // finished if they all collide).  0: every band is optimised in full, as
  // teb does.  The default (1 iteration, keep 2) makes the standard scene
  // 1.6x faster on 2 threads with the same band, and gave the same closed-
  // loop results as the full optimisation (600 episodes,
  // experiments/ablations/screening.yaml); keeping only 1 band picked worse
  // classes against people who do not yield.
  int selection_screening_iterations = 1;
  int selection_screening_keep = 2;

  // Recovery.
  bool oscillation_recovery = true;
  double oscillation_v_eps = 0.1;
  double oscillation_omega_eps = 0.1;
  double oscillation_recovery_min_duration = 10.0;  // s
  double oscillation_filter_duration = 10.0;        // s

  // Print Ceres' progress (teb's optimization_verbose).
  bool optimization_verbose = false;

  // Obstacle terms between band poses too (EdgeSegmentObstacle), so the band
  // cannot jump over an obstacle between two poses; mpteb's own.
  bool segment_obstacle_edges = true;

  // After the solve, stretch intervals that break the velocity or
  // acceleration limits (RetimeBand in band_checks.h); mpteb's own, not in
  // teb.  Off reproduces teb's raw band.
  bool retime_band = true;

  // Cold start around the obstacles (mpteb's own): without a global plan,
  // the teb planner starts a new band from the shortest path around the
  // obstacles inflated by the footprint's circumscribed radius plus
  // min_obstacle_dist (hteb's visibility graph, planners/initial_path.h)
  // instead of the straight line, so that it does not start in a slalom it
  // cannot leave (the standard scene: 0.26 m from the straight line, 0.51 m
  // from the path; min_obstacle_dist 0.5).  The straight line when nothing
  // is in the way or no path exists.  Off reproduces teb's initialisation.
  bool init_around_obstacles = true;

  // Stall recovery (mpteb's own): a warm-started band can freeze in a local
  // minimum (measured: after waiting for a person, a band with a loop and
  // an overshoot whose first segment commands ~0 m/s, unchanged for 40 s).
  // After stall_recovery_cycles calls in a row in which the robot's own
  // velocity (PlanRequest::start_v, start_omega) stays below stall_v_eps
  // (m/s, rad/s) without reaching the goal, the band is dropped and the
  // next call starts cold (a robot waiting for a person re-plans cold then,
  // which is harmless).
  bool stall_recovery = true;
  double stall_v_eps = 0.02;
  int stall_recovery_cycles = 10;

  // Detour recovery (mpteb's own): a warm-started band can also keep a loop
  // that it cannot undo, driving back and forth (measured: a teb band of
  // 168 s for 4.4 m to the goal, the robot reversing for 26 s of an episode
  // with nobody within 3 m).  When the warm band, before a cycle's
  // optimisation, drives backwards over more than detour_recovery_length
  // (m, summed over its segments), a band started cold competes with it in
  // that cycle and the cheaper one (total cost) is kept; in hteb the cold
  // band is the warm band's own class, which is otherwise never started
  // again.
  bool detour_recovery = true;
  double detour_recovery_length = 0.25;

  // Solver (mpteb's own; not in teb).
  std::string solver = "levenberg_marquardt";  // or "dogleg"
  // "sparse_lm" (the framework's own LM loop, see framework/sparse_lm.h) or
  // "ceres" (ceres::Solve); dogleg always runs in Ceres.
  std::string solver_backend = "sparse_lm";
  int num_threads = 1;
  // sparse_lm: no Jacobian and no J^T J update for a penalty term at rest
  // (every residual 0; OptimizerOptions::skip_zero_hinges).  The same band
  // either way; off is for checking an edge newly declared a hinge.
  bool skip_zero_hinges = true;

  // Overrides the fields named in `map` (InputError for an unknown key, with
  // the nearest known one, or a value out of range), then Validate()s.
  void ApplyYaml(const YamlMap& map);
  // Cross-field checks (dt_hysteresis < dt_ref, min_samples <= max_samples,
  // ...); throws InputError naming `source`.
  void Validate(const std::string& source) const;

  // Every key ApplyYaml knows, and the teb keys that are accepted and
  // ignored because they only make sense inside ROS.
  static std::set<std::string> KnownKeys();
  static const std::set<std::string>& IgnoredRosKeys();
  // The keys with their units, ranges and help (`mpteb params --list`),
  // this config's values as the defaults.
  static const OptionTable<TebConfig>& Options();
  std::vector<OptionDoc> Describe() const;
};

// Reads a teb `footprint_model` map: {type: point | circular | two_circles |
// polygon, radius, front_offset, front_radius, rear_offset, rear_radius,
// vertices: [[x, y], ...]}.
RobotFootprint ReadFootprint(const YamlMap& map);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_TEB_CONFIG_H_
