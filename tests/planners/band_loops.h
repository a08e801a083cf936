#ifndef MPTEB_TESTS_PLANNERS_BAND_LOOPS_H_
#define MPTEB_TESTS_PLANNERS_BAND_LOOPS_H_

// A band with a loop it cannot undo, for the detour recovery's tests.

#include <algorithm>
#include <cmath>
#include <vector>

#include "glog/logging.h"
#include "planners/planner.h"
#include "planners/timed_elastic_band.h"

namespace mpteb {

// Moves the band's poses (keeping their number, their times and the fixed
// first and last pose) onto a path along its first pose's heading that goes
// forward to `ahead` of the way, back to `back` of it and forward again to
// the end, every pose facing the end: the middle stretch is driven
// backwards, (ahead - back) times the band's length.
inline void TieLoop(TimedElasticBand* band, double ahead = 0.5,
                    double back = 0.1) {
  CHECK(band != nullptr);
  const int n = band->NumPoses();
  CHECK_GE(n, 6);
  const VertexPose* first = band->pose(0);
  const VertexPose* last = band->pose(n - 1);
  const double x0 = first->x();
  const double y0 = first->y();
  const double dx = last->x() - x0;
  const double dy = last->y() - y0;
  const double theta = std::atan2(dy, dx);
  // Arc length along the loop, in units of the band's length.
  const double total = ahead + (ahead - back) + (1.0 - back);
  for (int i = 1; i + 1 < n; ++i) {
    const double s = total * i / (n - 1);
    double along;
    if (s <= ahead) {
      along = s;
    } else if (s <= ahead + (ahead - back)) {
      along = ahead - (s - ahead);
    } else {
      along = back + (s - ahead - (ahead - back));
    }
    band->pose(i)->Set(x0 + along * dx, y0 + along * dy, theta);
  }
}

// An empty world, the goal 5 m ahead of a robot moving at 0.3 m/s: the
// band planned for it is straight, and TieLoop gives it a loop of 2 m.
inline PlanRequest LoopRequest() {
  PlanRequest request;
  request.goal = {5.0, 0.0, 0.0};
  request.start_v = 0.3;
  return request;
}

}  // namespace mpteb

#endif  // MPTEB_TESTS_PLANNERS_BAND_LOOPS_H_
