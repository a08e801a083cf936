#ifndef MPTEB_FRAMEWORK_OBSTACLES_H_
#define MPTEB_FRAMEWORK_OBSTACLES_H_

// Obstacle shapes shared by the planners' edges and by whatever produces
// obstacles (a map, a simulator, a costmap converter on a robot).  Plain data:
// no knowledge of who made them.

#include <vector>

#include "Eigen/Core"
#include "Eigen/StdVector"

namespace mpteb {

struct Obstacle {
  enum class Type { kPoint, kCircle, kSegment, kPolygon };

  Type type = Type::kPoint;
  // kPoint, kCircle: one point (the centre).  kSegment: two end points.
  // kPolygon: three or more vertices of a simple closed polygon, either
  // orientation, the closing edge implied.
  std::vector<Eigen::Vector2d> points;
  // kCircle only, metres, > 0.
  double radius = 0.0;
  // Constant velocity in m/s for dynamic obstacles; zero for static ones.
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  // Caller's identifier (e.g. a track id); not interpreted.
  int id = -1;

  static Obstacle Point(double x, double y);
  static Obstacle Circle(double x, double y, double radius);
  static Obstacle Segment(double ax, double ay, double bx, double by);
  static Obstacle Polygon(std::vector<Eigen::Vector2d> vertices);

  bool IsDynamic() const { return !velocity.isZero(); }
  // Centre of the shape: the point, the circle's centre, the segment's middle
  // or the polygon's vertex mean.
  Eigen::Vector2d Centroid() const;
  // Distance from p to the shape's boundary (0 inside a polygon or circle),
  // at the obstacle's current position.
  double Distance(const Eigen::Vector2d& p) const;
  // Point of the shape closest to p.
  Eigen::Vector2d ClosestPoint(const Eigen::Vector2d& p) const;
};

using Obstacles = std::vector<Obstacle>;

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_OBSTACLES_H_
