#ifndef MPTEB_PLANNERS_DWA_CONFIG_H_
#define MPTEB_PLANNERS_DWA_CONFIG_H_

#include <set>
#include <string>

#include "framework/options.h"
#include "framework/yaml_util.h"

namespace mpteb {

// Parameters of the Dynamic Window Approach baseline (DwaPlanner), read from
// the `dwa:` section of a planner parameter file.  Names follow ROS
// dwa_local_planner / base_local_planner where they exist; the others are
// mpteb's own.  The robot (velocity and acceleration limits, footprint, goal
// tolerances) is not here: it comes from the TebConfig, so that every
// planner drives the same robot.
//
// Units differ from ROS on purpose: ROS scores distances in costmap cells
// and obstacles by costmap cost (0..254); here distances are metres and the
// obstacle cost is the inverse clearance, so the biases have other defaults
// (tuned on tests/planners/dwa_planner_test.cc: a larger path bias
// keeps the robot on its line into an obstacle it then stops in front of).
struct DwaConfig {
  // Forward simulation.
  double sim_time = 1.7;                 // s, horizon of each sample
  double sim_granularity = 0.025;        // m between trajectory points
  double angular_sim_granularity = 0.1;  // rad between trajectory points
  // Control period the dynamic window is computed for (ROS: 1 /
  // controller_frequency): the window is v +- acc_lim_x * sim_period.
  double sim_period = 0.1;  // s
  int vx_samples = 10;
  int vth_samples = 20;

  // Scoring: cost = path_distance_bias * (distance of the forward point to
  // the path) + goal_distance_bias * (distance of the end point to the
  // goal) + occdist_scale * obstacle cost + lookahead_bias * look-ahead cost
  // + forward_velocity_bias * (1 - v / max_vel_x).  The forward point is
  // forward_point_distance ahead of the rollout's end pose (ROS' alignment
  // cost), the end point itself within forward_point_distance of the goal.
  double path_distance_bias = 0.3;        // 1/m
  double goal_distance_bias = 0.8;        // 1/m
  double occdist_scale = 0.1;             // per 1/m
  double forward_point_distance = 0.325;  // m
  double forward_velocity_bias = 0.2;     // mpteb's own

  // Obstacle cost along a trajectory: max over its points of
  // 1 / clearance - 1 / obstacle_cost_range while clearance is below
  // obstacle_cost_range, 0 beyond (mpteb's own).
  double obstacle_cost_range = 1.0;  // m
  // Look-ahead term: lookahead_bias * max(0, obstacle_cost_range - c),
  // c the smallest clearance along the rollout's arc continued at the same
  // curvature up to lookahead_distance of arc length (signed for circles:
  // negative through a person).  Like Fox et al.'s dist(v, omega) it looks
  // past sim_time; being continuous, it makes the robot bend early around
  // a person or post on its line instead of braking to a stop in front of
  // it, where the short rollouts see no reason to turn (mpteb's own; ROS
  // leaves that to the global plan).
  double lookahead_bias = 1.0;
  double lookahead_distance = 3.0;  // m; <= the rollout's length: off
  // The goal the goal-distance term and the turn-in-place rule aim at: the
  // point of the global plan this far (along the plan) from the robot, as
  // ROS' DWA scores against the end of the plan cut at the local costmap.
  // Without a global plan, the goal itself.
  double local_goal_distance = 2.0;  // m
  // Clearances below this are collisions (the trajectory is rejected).
  double collision_margin = 0.02;  // m

  // Rotate in place toward the goal when the bearing to it is more than
  // this from the heading (mpteb's own; ROS has only the at-goal rotation).
  double rotate_in_place_angle = 1.5707963267948966;  // rad
  // Sample backward velocities down to -max_vel_x_backwards (mpteb's own;
  // ROS: a negative min_vel_x).
  bool allow_backwards = false;

  // Overrides the keys present in `map` (InputError for an unknown key,
  // naming the nearest known one, or a value out of range).
  void ApplyYaml(const YamlMap& map);
  static std::set<std::string> KnownKeys();
  // The keys with their units, ranges and help (`mpteb params --list`).
  static const OptionTable<DwaConfig>& Options();
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_DWA_CONFIG_H_
