#ifndef MPTEB_FRAMEWORK_POLYLINE_H_
#define MPTEB_FRAMEWORK_POLYLINE_H_

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "Eigen/Core"
#include "glog/logging.h"

namespace mpteb {

// The point of a polyline closest to a query point.
struct PolylineProjection {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  size_t segment = 0;     // on path[segment] -> path[segment + 1] ...
  double u = 0.0;         // ... at this fraction of it
  double distance = 0.0;  // from the query point to `point`
  bool at_end = false;    // `point` is the polyline's last point
};

// The first closest point of `path` to p (segments shorter than 1e-6 m count
// as their first point).  A one-point path projects onto that point, which
// is its end.  No square roots but the distance's one, and inline: MP-TEB's
// human-like term projects every band pose.  CHECKs that the path is not
// empty.
inline PolylineProjection ProjectOntoPolyline(
    const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  CHECK(!path.empty());
  PolylineProjection best;
  best.point = path.front();
  best.at_end = path.size() == 1;
  double best_squared = path.size() == 1
                            ? (path.front() - p).squaredNorm()
                            : std::numeric_limits<double>::infinity();
  for (size_t j = 0; j + 1 < path.size(); ++j) {
    const Eigen::Vector2d a = path[j];
    const Eigen::Vector2d ab = path[j + 1] - a;
    const double length2 = ab.squaredNorm();
    const double u =
        length2 > 1e-12 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = a + u * ab;
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_squared) {
      best_squared = d2;
      best.point = q;
      best.segment = j;
      best.u = u;
      best.at_end = j + 2 == path.size() && u >= 1.0;
    }
  }
  best.distance = std::sqrt(best_squared);
  return best;
}

// Arc length from the start of `path` to a projection onto it.
double ArcLength(const std::vector<Eigen::Vector2d>& path,
                 const PolylineProjection& projection);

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

#endif  // MPTEB_FRAMEWORK_POLYLINE_H_
