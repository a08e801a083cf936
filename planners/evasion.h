#ifndef MPTEB_PLANNERS_EVASION_H_
#define MPTEB_PLANNERS_EVASION_H_

// A command that steps out of the way when standing would not do: a
// planner that finds no collision-free band stands, and a person who does
// not react (a recorded one, a hurried one) walks into it.  Among the
// commands the robot can reach, the one whose rollout (held for `horizon`,
// people at constant velocity) keeps the most clearance from every person,
// stays clear of the static obstacles and never moves the robot into a
// person, is taken when it keeps more than standing does.
//
// It knows nothing of the simulator: the robot's limits are parameters, the
// people and obstacles the request's.

#include <vector>

#include "planners/planner.h"
#include "planners/teb_config.h"

namespace mpteb {

struct EvasionParams {
  double horizon = 1.5;  // s the rollout looks ahead
  // Standing is kept unless a person comes closer than contact + this
  // within the horizon (m, surface to surface).
  double margin = 0.1;
  // Evading must gain at least this much clearance over standing (m).
  double min_gain = 0.05;
  int speed_steps = 6;  // speeds from -max_vel_x_backwards to max_vel_x
  int turn_steps = 10;  // turn rates from -max_vel_theta to max_vel_theta
};

struct Evasion {
  bool evade = false;  // false: stand (the command is zero)
  double v = 0.0;
  double omega = 0.0;
  int person_id = -1;  // the person whom standing would not keep clear of
  double standing_clearance = 0.0;  // m, surface to surface
  double clearance = 0.0;           // of the chosen rollout
  std::vector<TrajectoryPoint> rollout;
};

// The least surface distance to any person (constant velocity) over the
// rollout of (v, omega) from the request's start state under `robot`'s
// limits, or a negative number when the rollout meets a static obstacle.
// `approaches` (optional) is set when, closer than `margin` to a person,
// the robot moves toward them at least as fast as they move toward it: an
// evasion that would make the robot the one moving into someone.
double RolloutClearance(const PlanRequest& request, const TebConfig& robot,
                        double v, double omega, double horizon,
                        int* nearest_person = nullptr,
                        std::vector<TrajectoryPoint>* rollout = nullptr,
                        double margin = 0.0, bool* approaches = nullptr);

Evasion Evade(const PlanRequest& request, const TebConfig& robot,
              const EvasionParams& params);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_EVASION_H_
