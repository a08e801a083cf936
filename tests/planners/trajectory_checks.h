#ifndef MPTEB_TESTS_PLANNERS_TRAJECTORY_CHECKS_H_
#define MPTEB_TESTS_PLANNERS_TRAJECTORY_CHECKS_H_

// Checks of a planned trajectory computed from its samples only,
// independently of the planners' own checks.

#include <algorithm>
#include <vector>

#include "edges/robot_footprint.h"
#include "framework/geometry.h"
#include "framework/obstacles.h"
#include "planners/planner.h"

namespace mpteb {

// Clearance of the footprint between consecutive samples (20 steps each,
// finer than the planners' check) from the obstacles, moving ones at the
// samples' times.
inline double Clearance(const std::vector<TrajectoryPoint>& t,
                        const RobotFootprint& footprint,
                        const Obstacles& obstacles) {
  double best = 1e9;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    for (int k = 0; k < 20; ++k) {
      const double s = k / 20.0;
      const double x = t[i].x + s * (t[i + 1].x - t[i].x);
      const double y = t[i].y + s * (t[i + 1].y - t[i].y);
      const double th =
          t[i].theta + s * NormalizeAngle(t[i + 1].theta - t[i].theta);
      const double time = t[i].t + s * (t[i + 1].t - t[i].t);
      for (const Obstacle& o : obstacles) {
        best = std::min(best, footprint.Distance(x, y, th, o,
                                                 o.IsDynamic() ? time : 0.0));
      }
    }
  }
  return best;
}

}  // namespace mpteb

#endif  // MPTEB_TESTS_PLANNERS_TRAJECTORY_CHECKS_H_
