#ifndef MPTEB_PLANNERS_POLYLINE_H_
#define MPTEB_PLANNERS_POLYLINE_H_

#include <vector>

#include "Eigen/Core"

namespace mpteb {

// The point of a polyline closest to a query point.
struct PolylineProjection {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double s = 0.0;         // arc length from the polyline's start to `point`
  double distance = 0.0;  // from the query point to `point`
  bool at_end = false;    // `point` is the polyline's last point
};

// The first closest point of `path` to p (segments shorter than 1e-6 m count
// as their first point).  A one-point path projects onto that point, which
// is its end.  CHECKs that the path is not empty.
PolylineProjection ProjectOntoPolyline(const std::vector<Eigen::Vector2d>& path,
                                       const Eigen::Vector2d& p);

// A point of a polyline at arc length s from its start (clamped to the
// ends), with the unit direction of its segment there.  CHECKs that the
// polyline has at least one point; the direction of a one-point polyline
// or of zero-length segments is `fallback`.
struct PathPoint {
  Eigen::Vector2d position;
  Eigen::Vector2d direction;
};
PathPoint PointAlong(const std::vector<Eigen::Vector2d>& path, double s,
                     const Eigen::Vector2d& fallback);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_POLYLINE_H_
