#ifndef MPTEB_EDGES_ROBOT_FOOTPRINT_H_
#define MPTEB_EDGES_ROBOT_FOOTPRINT_H_

// The robot's shape for the obstacle edges: teb_local_planner's
// robot_footprint_model.h (point, circular, two circles, polygon) as one
// value type whose distance to an obstacle is templated on the scalar, so
// the obstacle edges are differentiated by Ceres' autodiff instead of teb's
// numeric differences.

#include <vector>

#include "Eigen/Core"
#include "framework/geometry.h"
#include "framework/obstacles.h"
#include "glog/logging.h"

namespace mpteb {

namespace footprint_internal {

template <typename T>
struct Point2 {
  T x;
  T y;
};

// (a - o) x (b - o): positive when o -> a -> b turns left.
template <typename T>
T Cross(const Point2<T>& o, const Point2<T>& a, const Point2<T>& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// True when segments [a, b] and [c, d] cross at a single interior point.
// Touching and collinear overlaps are left out on purpose: there some
// vertex lies on the other segment, so the vertex-edge distances are 0
// already.
template <typename T>
bool SegmentsCross(const Point2<T>& a, const Point2<T>& b, const Point2<T>& c,
                   const Point2<T>& d) {
  const T zero(0.0);
  const T d1 = Cross(c, d, a);
  const T d2 = Cross(c, d, b);
  const T d3 = Cross(a, b, c);
  const T d4 = Cross(a, b, d);
  return ((d1 > zero && d2 < zero) || (d1 < zero && d2 > zero)) &&
         ((d3 > zero && d4 < zero) || (d3 < zero && d4 > zero));
}

// Even-odd rule, as PointInPolygon in framework/geometry.h but with vertices
// of scalar type T (a footprint placed at a pose being optimised).
template <typename T>
bool Contains(const std::vector<Point2<T>>& polygon, const Point2<T>& p) {
  bool inside = false;
  const int n = static_cast<int>(polygon.size());
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const Point2<T>& vi = polygon[i];
    const Point2<T>& vj = polygon[j];
    if ((vi.y > p.y) != (vj.y > p.y)) {
      // vi.y != vj.y here, so the division is safe.
      const T x_cross = (vj.x - vi.x) * (p.y - vi.y) / (vj.y - vi.y) + vi.x;
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

// Number of edges of a shape given by n vertices: a point (n = 1) is one
// zero-length edge, a segment (n = 2) one edge, a polygon (n >= 3) is closed.
inline int NumShapeEdges(int n) { return n <= 2 ? 1 : n; }
inline int ShapeEdgeEnd(int i, int n) { return n == 1 ? 0 : (i + 1) % n; }

// Distance between two shapes of 1 (point), 2 (segment) or >= 3 (closed
// polygon, filled) vertices; 0 when they overlap.  Outside each other the
// closest pair of points always has a vertex of one shape on an edge of the
// other, so the minimum over vertex-edge pairs both ways is exact.  The min is
// not differentiable where the closest pair switches; the solver tolerates
// that as teb's numeric differences do.
template <typename T>
T ShapeDistance(const std::vector<Point2<T>>& a,
                const std::vector<Point2<T>>& b) {
  const int na = static_cast<int>(a.size());
  const int nb = static_cast<int>(b.size());
  CHECK_GE(na, 1);
  CHECK_GE(nb, 1);
  const int edges_a = NumShapeEdges(na);
  const int edges_b = NumShapeEdges(nb);
  if (na >= 2 && nb >= 2) {
    for (int i = 0; i < edges_a; ++i) {
      for (int j = 0; j < edges_b; ++j) {
        if (SegmentsCross(a[i], a[ShapeEdgeEnd(i, na)], b[j],
                          b[ShapeEdgeEnd(j, nb)])) {
          return T(0.0);
        }
      }
    }
  }
  // No edges cross: either one polygon holds the other whole, or they are
  // apart.
  if (na >= 3 && Contains(a, b[0])) return T(0.0);
  if (nb >= 3 && Contains(b, a[0])) return T(0.0);
  T best(0.0);
  bool first = true;
  auto consider = [&best, &first](const T& d) {
    if (first || d < best) best = d;
    first = false;
  };
  for (const Point2<T>& p : a) {
    for (int j = 0; j < edges_b; ++j) {
      const Point2<T>& s = b[j];
      const Point2<T>& e = b[ShapeEdgeEnd(j, nb)];
      consider(PointSegmentDistance(p.x, p.y, s.x, s.y, e.x, e.y));
    }
  }
  for (const Point2<T>& p : b) {
    for (int i = 0; i < edges_a; ++i) {
      const Point2<T>& s = a[i];
      const Point2<T>& e = a[ShapeEdgeEnd(i, na)];
      consider(PointSegmentDistance(p.x, p.y, s.x, s.y, e.x, e.y));
    }
  }
  return best;
}

// Distance from point (px, py) to the obstacle's boundary at its position at
// time 0 (the caller shifts the point instead of the obstacle).  Signed for
// circles (negative inside), 0 inside polygons.
template <typename T>
T PointObstacleDistance(const T& px, const T& py, const Obstacle& obstacle) {
  const std::vector<Eigen::Vector2d>& v = obstacle.points;
  switch (obstacle.type) {
    case Obstacle::Type::kPoint:
      return SafeNorm(px - T(v[0].x()), py - T(v[0].y()));
    case Obstacle::Type::kCircle:
      return SafeNorm(px - T(v[0].x()), py - T(v[0].y())) - T(obstacle.radius);
    case Obstacle::Type::kSegment:
      return PointSegmentDistance(px, py, T(v[0].x()), T(v[0].y()), T(v[1].x()),
                                  T(v[1].y()));
    case Obstacle::Type::kPolygon:
      return PointPolygonDistance(px, py, v.data(), static_cast<int>(v.size()));
  }
  LOG(FATAL) << "unknown obstacle type";
  return T(0.0);
}

// How many of obstacle.points make its shape for ShapeDistance: a circle is
// its centre point (the radius is subtracted afterwards).
inline size_t NumShapePoints(const Obstacle& obstacle) {
  size_t n = 1;
  if (obstacle.type == Obstacle::Type::kSegment) n = 2;
  if (obstacle.type == Obstacle::Type::kPolygon) n = obstacle.points.size();
  CHECK_GE(obstacle.points.size(), n);
  return n;
}

// The obstacle's shape for ShapeDistance, at its current position.
template <typename T>
std::vector<Point2<T>> ObstacleShape(const Obstacle& obstacle) {
  const size_t n = NumShapePoints(obstacle);
  std::vector<Point2<T>> shape;
  shape.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    shape.push_back({T(obstacle.points[i].x()), T(obstacle.points[i].y())});
  }
  return shape;
}

}  // namespace footprint_internal

// The robot's shape in its own frame (x forward, y left), in metres.
//
// Distance() is the clearance between the footprint placed at a pose and an
// obstacle, signed where that is cheap: a circle of the footprint (or the
// point) overlapping a point or circle obstacle, or a circle obstacle
// overlapping a polygon footprint whose inside does not hold its centre,
// gives minus the penetration depth, as teb's circular distances do.  That
// keeps a gradient while a freshly initialised band runs through an
// obstacle (with a clamp at 0 the solver had no direction to push such a
// pose and the band stayed inside: seen on experiments/scenes/shapes.yaml).
// Where a point lies inside a polygon (of the footprint or the obstacle) the
// distance is 0: neither teb nor this computes polygon penetration depth.
struct RobotFootprint {
  enum class Type { kPoint, kCircular, kTwoCircles, kPolygon };

  Type type = Type::kPoint;
  // kCircular: radius, m.
  double radius = 0.0;
  // kTwoCircles: circle centres on the robot's x axis at +front_offset and
  // -rear_offset (rear_offset is positive backwards, as in teb), m.
  double front_offset = 0.0;
  double front_radius = 0.0;
  double rear_offset = 0.0;
  double rear_radius = 0.0;
  // kPolygon: >= 3 vertices of a simple polygon in the robot frame, either
  // orientation, the closing edge implied.
  std::vector<Eigen::Vector2d> vertices;

  static RobotFootprint Point();
  // CHECKs radius >= 0.
  static RobotFootprint Circular(double radius);
  // CHECKs radii >= 0.
  static RobotFootprint TwoCircles(double front_offset, double front_radius,
                                   double rear_offset, double rear_radius);
  // CHECKs >= 3 vertices.
  static RobotFootprint Polygon(std::vector<Eigen::Vector2d> vertices);

  // Radius of the largest disc centred on the robot's origin that fits inside
  // the footprint (0 when the origin is outside it).
  double InscribedRadius() const;
  // Radius of the smallest disc centred on the robot's origin that holds the
  // footprint.
  double CircumscribedRadius() const;

  // Clearance between the footprint placed at pose = (x, y, theta) and the
  // obstacle's boundary, the obstacle moved to obstacle.points +
  // obstacle.velocity * time (time in s; 0 for its current position).
  // Negative or 0 on overlap (see above).  Templated for ceres::Jet; smooth
  // except where the closest pair of features switches and at contact with
  // polygons.
  template <typename T>
  T Distance(const T* pose, const Obstacle& obstacle, double time = 0.0) const;
  double Distance(double x, double y, double theta, const Obstacle& obstacle,
                  double time = 0.0) const;
};

template <typename T>
T RobotFootprint::Distance(const T* pose, const Obstacle& obstacle,
                           double time) const {
  using footprint_internal::Point2;
  using footprint_internal::PointObstacleDistance;
  // Moving the obstacle by +v t is moving the robot by -v t, so the
  // obstacle's shape is used as stored (and, for the circle footprints,
  // never copied).
  const T x = pose[0] - T(obstacle.velocity.x() * time);
  const T y = pose[1] - T(obstacle.velocity.y() * time);
  switch (type) {
    case Type::kPoint:
      return PointObstacleDistance(x, y, obstacle);
    case Type::kCircular:
      return PointObstacleDistance(x, y, obstacle) - T(radius);
    case Type::kTwoCircles: {
      T s;
      T c;
      SinCos(pose[2], &s, &c);
      const T front = PointObstacleDistance(x + T(front_offset) * c,
                                            y + T(front_offset) * s, obstacle) -
                      T(front_radius);
      const T rear = PointObstacleDistance(x - T(rear_offset) * c,
                                           y - T(rear_offset) * s, obstacle) -
                     T(rear_radius);
      return front < rear ? front : rear;
    }
    case Type::kPolygon: {
      T s;
      T c;
      SinCos(pose[2], &s, &c);
      std::vector<Point2<T>> robot;
      robot.reserve(vertices.size());
      for (const Eigen::Vector2d& v : vertices) {
        robot.push_back(
            {x + c * T(v.x()) - s * T(v.y()), y + s * T(v.x()) + c * T(v.y())});
      }
      const double inflate =
          obstacle.type == Obstacle::Type::kCircle ? obstacle.radius : 0.0;
      return footprint_internal::ShapeDistance(
                 robot, footprint_internal::ObstacleShape<T>(obstacle)) -
             T(inflate);
    }
  }
  LOG(FATAL) << "unknown footprint type";
  return T(0.0);
}

}  // namespace mpteb

#endif  // MPTEB_EDGES_ROBOT_FOOTPRINT_H_
