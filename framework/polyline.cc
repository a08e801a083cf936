#include "framework/polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glog/logging.h"

namespace mpteb {

double ArcLength(const std::vector<Eigen::Vector2d>& path,
                 const PolylineProjection& projection) {
  CHECK_LT(projection.segment, path.size());
  double s = 0.0;
  for (size_t j = 0; j < projection.segment; ++j) {
    s += (path[j + 1] - path[j]).norm();
  }
  if (projection.segment + 1 < path.size()) {
    s += projection.u *
         (path[projection.segment + 1] - path[projection.segment]).norm();
  }
  return s;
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
