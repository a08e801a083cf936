#include "framework/obstacles.h"

#include <algorithm>
#include <limits>

#include "framework/geometry.h"
#include "glog/logging.h"

namespace mpteb {

Obstacle Obstacle::Point(double x, double y) {
  Obstacle o;
  o.type = Type::kPoint;
  o.points = {Eigen::Vector2d(x, y)};
  return o;
}

Obstacle Obstacle::Circle(double x, double y, double radius) {
  CHECK_GT(radius, 0.0);
  Obstacle o;
  o.type = Type::kCircle;
  o.points = {Eigen::Vector2d(x, y)};
  o.radius = radius;
  return o;
}

Obstacle Obstacle::Segment(double ax, double ay, double bx, double by) {
  Obstacle o;
  o.type = Type::kSegment;
  o.points = {Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by)};
  return o;
}

Obstacle Obstacle::Polygon(std::vector<Eigen::Vector2d> vertices) {
  CHECK_GE(vertices.size(), 3u);
  Obstacle o;
  o.type = Type::kPolygon;
  o.points = std::move(vertices);
  return o;
}

Eigen::Vector2d Obstacle::Centroid() const {
  CHECK(!points.empty());
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

double Obstacle::Distance(const Eigen::Vector2d& p) const {
  switch (type) {
    case Type::kPoint:
      return (p - points[0]).norm();
    case Type::kCircle:
      return std::max(0.0, (p - points[0]).norm() - radius);
    case Type::kSegment:
      return PointSegmentDistance(p.x(), p.y(), points[0].x(), points[0].y(),
                                  points[1].x(), points[1].y());
    case Type::kPolygon:
      return PointPolygonDistance(p.x(), p.y(), points.data(),
                                  static_cast<int>(points.size()));
  }
  return std::numeric_limits<double>::infinity();
}

Eigen::Vector2d Obstacle::ClosestPoint(const Eigen::Vector2d& p) const {
  switch (type) {
    case Type::kPoint:
      return points[0];
    case Type::kCircle: {
      const Eigen::Vector2d d = p - points[0];
      const double n = d.norm();
      if (n <= radius) return p;
      return points[0] + d * (radius / n);
    }
    case Type::kSegment: {
      Eigen::Vector2d c;
      ClosestPointOnSegment(p.x(), p.y(), points[0].x(), points[0].y(),
                            points[1].x(), points[1].y(), &c.x(), &c.y());
      return c;
    }
    case Type::kPolygon: {
      const int n = static_cast<int>(points.size());
      if (PointInPolygon(p.x(), p.y(), points.data(), n)) return p;
      Eigen::Vector2d best = points[0];
      double best_distance = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d& a = points[i];
        const Eigen::Vector2d& b = points[(i + 1) % n];
        Eigen::Vector2d c;
        ClosestPointOnSegment(p.x(), p.y(), a.x(), a.y(), b.x(), b.y(), &c.x(),
                              &c.y());
        const double d = (p - c).squaredNorm();
        if (d < best_distance) {
          best_distance = d;
          best = c;
        }
      }
      return best;
    }
  }
  return points[0];
}

}  // namespace mpteb
