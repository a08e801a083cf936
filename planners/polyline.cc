#include "planners/polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glog/logging.h"

namespace mpteb {

PolylineProjection ProjectOntoPolyline(const std::vector<Eigen::Vector2d>& path,
                                       const Eigen::Vector2d& p) {
  CHECK(!path.empty());
  PolylineProjection best;
  best.point = path.front();
  best.distance = (path.front() - p).norm();
  best.at_end = path.size() == 1;
  double best_squared = std::numeric_limits<double>::infinity();
  double walked = 0.0;
  for (size_t j = 0; j + 1 < path.size(); ++j) {
    const Eigen::Vector2d a = path[j];
    const Eigen::Vector2d ab = path[j + 1] - a;
    const double length2 = ab.squaredNorm();
    const double u =
        length2 > 1e-12 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = a + u * ab;
    const double d2 = (q - p).squaredNorm();
    const double length = std::sqrt(length2);
    if (d2 < best_squared) {
      best_squared = d2;
      best.point = q;
      best.s = walked + u * length;
      best.distance = std::sqrt(d2);
      best.at_end = j + 2 == path.size() && u >= 1.0;
    }
    walked += length;
  }
  return best;
}

PathPoint PointAlong(const std::vector<Eigen::Vector2d>& path, double s,
                     const Eigen::Vector2d& fallback) {
  CHECK(!path.empty());
  PathPoint point{path.front(), fallback};
  double walked = 0.0;
  for (size_t j = 0; j + 1 < path.size(); ++j) {
    const Eigen::Vector2d ab = path[j + 1] - path[j];
    const double length = ab.norm();
    if (length <= 1e-9) continue;
    point.direction = ab / length;
    const double u = std::clamp((s - walked) / length, 0.0, 1.0);
    point.position = path[j] + u * ab;
    if (s <= walked + length) return point;
    walked += length;
  }
  return point;
}

}  // namespace mpteb
