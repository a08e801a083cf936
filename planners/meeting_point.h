#ifndef MPTEB_PLANNERS_MEETING_POINT_H_
#define MPTEB_PLANNERS_MEETING_POINT_H_

#include <Eigen/Core>
#include <vector>

#include "planners/planner.h"

namespace mpteb {

// Where a robot driving along `route` would come closest to a predicted
// person, and when.
struct MeetingPoint {
  double t = 0.0;                                    // s from now
  Eigen::Vector2d person = Eigen::Vector2d::Zero();  // person then, m
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();   // robot then, m
  double distance = 0.0;                             // centre to centre, m
};

// A nominal robot that starts at route[0] with speed v0 (clamped to
// [0, v_max]), accelerates at `acc` up to v_max and follows the polyline
// `route` (it stops at its end), against the person's mean predicted
// position over all samples (PredictedPerson::MeanPositionAt).  The first
// closest time on the grid 0, dt, 2 dt, ... <= horizon.  A route of one point
// is a robot standing there.  CHECKs: route not empty, horizon >= 0, dt > 0,
// v_max >= 0, acc >= 0.
MeetingPoint FindMeetingPoint(const PredictedPerson& person,
                              const std::vector<Eigen::Vector2d>& route,
                              double v0, double v_max, double acc,
                              double horizon, double dt = 0.1);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_MEETING_POINT_H_
