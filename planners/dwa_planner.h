#ifndef MPTEB_PLANNERS_DWA_PLANNER_H_
#define MPTEB_PLANNERS_DWA_PLANNER_H_

#include <vector>

#include "planners/dwa_config.h"
#include "planners/planner.h"
#include "planners/teb_config.h"

namespace mpteb {

// The Dynamic Window Approach (Fox, Burgard, Thrun 1997) as ROS
// dwa_local_planner does it, the baseline of the paper's Table 1:
//  - samples (v, omega) in the dynamic window [v0 - acc_lim_x * sim_period,
//    v0 + acc_lim_x * sim_period] x [omega0 -+ acc_lim_theta * sim_period]
//    intersected with the robot's limits (vx_samples x vth_samples, plus
//    omega = 0 when it is inside the window);
//  - rolls each out at constant (v, omega) for sim_time on exact arcs;
//  - rejects rollouts whose footprint comes within collision_margin of a
//    static obstacle or of a person (a circle moving at constant velocity,
//    checked at the rollout's time), and scores the rest (DwaConfig);
//  - commands the cheapest; kInfeasible with a zero command when every
//    rollout collides.
// Rotation in place (toward the goal's yaw within the xy tolerance, toward
// the goal's bearing when it is more than rotate_in_place_angle off the
// heading) decelerates v within the window and turns with a profile that
// stops at the target angle.
//
// The path the path term measures against is the request's global plan or,
// without one, the straight line from where the robot was when this goal was
// first requested to the goal (kept until the goal changes or Reset()), so
// that the robot comes back to its line after an evasion.
class DwaPlanner : public LocalPlanner {
 public:
  // `robot`: limits (max_vel_x, max_vel_x_backwards, max_vel_theta,
  // acc_lim_x, acc_lim_theta), footprint and goal tolerances.
  DwaPlanner(const TebConfig& robot, const DwaConfig& config);

  const char* Name() const override { return "dwa"; }
  PlanResult Plan(const PlanRequest& request) override;
  void Reset() override;

  const DwaConfig& config() const { return config_; }

 private:
  // The lowest linear velocity a command may have (reversing or not).
  double MinVelocity() const;
  // The velocities reachable within one sim_period from the request's,
  // inside the limits.
  void DynamicWindow(const PlanRequest& request, double* v_lo, double* v_hi,
                     double* w_lo, double* w_hi) const;

  struct Rollout;
  // Simulates (v, omega) from the request's start; false on collision.
  bool Simulate(const PlanRequest& request, const Obstacles& obstacles,
                double v, double omega, Rollout* rollout) const;
  double Score(const PlanRequest& request, const Rollout& rollout) const;
  // Turns toward `target_theta` while braking; the result's status is kOk or
  // kInfeasible.
  PlanResult RotateInPlace(const PlanRequest& request,
                           const Obstacles& obstacles,
                           double target_theta) const;
  double DistanceToPath(const Eigen::Vector2d& p) const;

  TebConfig robot_;
  DwaConfig config_;
  std::vector<Eigen::Vector2d> path_;
  Pose2d path_goal_;
  // This call's goal for scoring (DwaConfig::local_goal_distance).
  Eigen::Vector2d local_goal_ = Eigen::Vector2d::Zero();
  bool have_path_ = false;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_DWA_PLANNER_H_
