#ifndef MPTEB_PLANNERS_STOP_REASON_H_
#define MPTEB_PLANNERS_STOP_REASON_H_

// Why a planner's command does not take the robot forward, read off the
// request and the plan, so that every stop, turn on the spot and reverse in
// a log says what held the robot (cycles.csv's `reason`).  A planner that
// knows better (giving way to person N, no collision-free velocity) writes
// its own reason; this fills the ones it left empty.
//
// The reason starts with what the robot does, then what is nearest in its
// way:
//   "reversing: person 4 0.62 m ahead, closing at 0.8 m/s"
//   "stopped: person 2 on the band 1.1 m ahead"
//   "turning on the spot: the band leaves 95 deg to the left"
//   "stopped: obstacle 0.21 m ahead"
//   "reversing: the band starts backwards (goal 170 deg behind)"

#include <memory>
#include <string>

#include "planners/planner.h"

namespace mpteb {

// A commanded speed at or below this is not forward motion (m/s).
inline constexpr double kForwardSpeed = 0.01;
// People and obstacles farther than this from the robot and from the
// band's first seconds are not named as the cause (m).
inline constexpr double kCauseDistance = 1.5;
// How far along the plan a person on the band is looked for (s).
inline constexpr double kCauseHorizon = 2.0;

// The reason for `result`'s command, or "" when the command moves the robot
// forward (v > kForwardSpeed) or the status is not kOk.
std::string ExplainStop(const PlanRequest& request, const PlanResult& result);

// `planner` whose kOk results with v <= kForwardSpeed and an empty reason
// get ExplainStop's.  Name() and Reset() are the planner's own.
std::unique_ptr<LocalPlanner> WithStopReasons(
    std::unique_ptr<LocalPlanner> planner);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_STOP_REASON_H_
