#include "planners/meeting_point.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mpteb {

MeetingPoint FindMeetingPoint(const PredictedPerson& person,
                              const std::vector<Eigen::Vector2d>& route,
                              double v0, double v_max, double acc,
                              double horizon, double dt) {
  CHECK(!route.empty());
  CHECK_GE(horizon, 0.0);
  CHECK_GT(dt, 0.0);
  CHECK_GE(v_max, 0.0);
  CHECK_GE(acc, 0.0);
  const double v_start = std::clamp(v0, 0.0, v_max);

  // Arc length at each route point.
  std::vector<double> cumulative(route.size(), 0.0);
  for (size_t i = 1; i < route.size(); ++i) {
    cumulative[i] = cumulative[i - 1] + (route[i] - route[i - 1]).norm();
  }
  // Without acceleration the robot keeps its start speed.
  const double t_acc = acc > 0.0 ? (v_max - v_start) / acc
                                 : std::numeric_limits<double>::infinity();

  MeetingPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  size_t segment = 0;  // the robot is on route[segment] -> route[segment + 1]
  const int steps = static_cast<int>(std::floor(horizon / dt + 1e-9));
  for (int i = 0; i <= steps; ++i) {
    const double t = i * dt;
    // Arc length covered by time t: accelerate to v_max, then cruise.
    const double s = t <= t_acc ? v_start * t + 0.5 * acc * t * t
                                : v_start * t_acc + 0.5 * acc * t_acc * t_acc +
                                      v_max * (t - t_acc);
    while (segment + 1 < route.size() && cumulative[segment + 1] <= s) {
      ++segment;
    }
    Eigen::Vector2d robot = route.back();
    if (segment + 1 < route.size()) {
      const double length = cumulative[segment + 1] - cumulative[segment];
      robot = route[segment] + (route[segment + 1] - route[segment]) *
                                   ((s - cumulative[segment]) / length);
    }
    const Eigen::Vector2d p = person.MeanPositionAt(t, person.NumSamples());
    const double distance = (p - robot).norm();
    if (distance < best.distance) {
      best.t = t;
      best.person = p;
      best.robot = robot;
      best.distance = distance;
    }
  }
  return best;
}

}  // namespace mpteb
