#ifndef MPTEB_PLANNERS_BRAKING_CHECK_H_
#define MPTEB_PLANNERS_BRAKING_CHECK_H_

// A check of the first command against the robot's braking distance.  A
// planner that finds no collision-free band commands zero, but a robot at
// 0.9 m/s with acc_lim_x 0.5 m/s^2 needs 1.8 s and 0.8 m to stand: the
// band was safe, the stop is not.  The check asks of a command: if the
// robot follows it for one control period and then brakes as hard as it
// can on the same arc, while every person walks on at most at their
// current velocity and may stop at any moment, does the robot ever move
// toward a person closer than contact + `margin`?  The command is scaled down
// (same curvature) until the answer is no; when even braking now is not enough,
// the command is zero.
//
// It knows nothing of the simulator: the robot's limits and period are
// parameters, the people are the request's (position and velocity now).

#include <vector>

#include "framework/predicted_person.h"
#include "planners/planner.h"

namespace mpteb {

struct BrakingCheckParams {
  double robot_radius = 0.2;  // m, the footprint's circumscribed radius
  double acc_lim_x = 0.5;     // m/s^2, the braking deceleration
  double period = 0.1;        // s the command is held before braking
  double margin = 0.1;        // m kept beyond contact, surface to surface
  // Steps of the scaling: the command times 1, 1 - 1/steps, ..., 0.
  int steps = 10;
};

struct BrakingLimit {
  // The command that passes (the given one when it passes; 0, 0 when none).
  double v = 0.0;
  double omega = 0.0;
  // The person the given command would have come too close to (-1: none),
  // the centre distance now (m), and where they are relative to the robot's
  // heading ("ahead", "behind", "to the left", "to the right").
  int person_id = -1;
  double distance = 0.0;
  const char* bearing = "";
};

// Whether following (v, omega) for `period` from `start` at speed
// `start_v`, then braking at acc_lim_x on the same arc, keeps the robot
// from moving toward any of `people` (anywhere between where they are and
// where their current velocity takes them) while closer than
// contact + margin.  `first_person` (optional) gets the id of the first one
// it does not (-1 when it does).
bool CommandCanBrake(const Pose2d& start, double start_v, double v,
                     double omega, const std::vector<PredictedPerson>& people,
                     const BrakingCheckParams& params,
                     int* first_person = nullptr);

// The largest scaling of (v, omega) that CommandCanBrake passes.
BrakingLimit LimitForBraking(const Pose2d& start, double start_v, double v,
                             double omega,
                             const std::vector<PredictedPerson>& people,
                             const BrakingCheckParams& params);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_BRAKING_CHECK_H_
