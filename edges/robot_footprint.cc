#include "edges/robot_footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace mpteb {
namespace {

// Largest disc centred at the origin inside the union of two discs with
// centres c[i] on the x axis and radii r[i].  With the origin inside the
// union this is the origin's distance to the union's boundary.  That boundary
// is made of the part of each circle outside the other disc (one connected
// arc per circle) and the distance along an arc is smallest either at the
// circle's point closest to the origin or at an arc end, which is an
// intersection point of the two circles; the candidates below are those.
double TwoCirclesInscribedRadius(const double c[2], const double r[2]) {
  const bool origin_inside = std::abs(c[0]) <= r[0] || std::abs(c[1]) <= r[1];
  if (!origin_inside) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    const int j = 1 - i;
    // The point of circle i closest to the origin; for a circle centred on
    // the origin every point is equally close, so take the one farthest from
    // the other centre (on the boundary whenever any point is).
    double q;
    if (c[i] != 0.0) {
      q = c[i] - std::copysign(r[i], c[i]);
    } else {
      q = c[i] + (c[i] >= c[j] ? r[i] : -r[i]);
    }
    if (std::abs(q - c[j]) >= r[j]) best = std::min(best, std::abs(q));
  }
  const double d = std::abs(c[0] - c[1]);
  if (d > 0.0 && d <= r[0] + r[1] && d >= std::abs(r[0] - r[1])) {
    // Intersection points: at distance a from c[0] towards c[1] along the
    // axis, +-h off it.
    const double a = (r[0] * r[0] - r[1] * r[1] + d * d) / (2.0 * d);
    const double h = std::sqrt(std::max(0.0, r[0] * r[0] - a * a));
    const double x = c[0] + (c[1] > c[0] ? a : -a);
    best = std::min(best, std::hypot(x, h));
  }
  // Some candidate always exists with the origin inside; be safe anyway.
  return std::isfinite(best) ? best : 0.0;
}

}  // namespace

RobotFootprint RobotFootprint::Point() { return RobotFootprint(); }

RobotFootprint RobotFootprint::Circular(double radius) {
  CHECK(std::isfinite(radius) && radius >= 0.0) << "radius " << radius;
  RobotFootprint f;
  f.type = Type::kCircular;
  f.radius = radius;
  return f;
}

RobotFootprint RobotFootprint::TwoCircles(double front_offset,
                                          double front_radius,
                                          double rear_offset,
                                          double rear_radius) {
  CHECK(std::isfinite(front_offset) && std::isfinite(rear_offset));
  CHECK(std::isfinite(front_radius) && front_radius >= 0.0)
      << "front_radius " << front_radius;
  CHECK(std::isfinite(rear_radius) && rear_radius >= 0.0)
      << "rear_radius " << rear_radius;
  RobotFootprint f;
  f.type = Type::kTwoCircles;
  f.front_offset = front_offset;
  f.front_radius = front_radius;
  f.rear_offset = rear_offset;
  f.rear_radius = rear_radius;
  return f;
}

RobotFootprint RobotFootprint::Polygon(std::vector<Eigen::Vector2d> vertices) {
  CHECK_GE(vertices.size(), 3u) << "a polygon footprint needs 3 vertices";
  RobotFootprint f;
  f.type = Type::kPolygon;
  f.vertices = std::move(vertices);
  return f;
}

double RobotFootprint::InscribedRadius() const {
  switch (type) {
    case Type::kPoint:
      return 0.0;
    case Type::kCircular:
      return radius;
    case Type::kTwoCircles: {
      const double c[2] = {front_offset, -rear_offset};
      const double r[2] = {front_radius, rear_radius};
      return TwoCirclesInscribedRadius(c, r);
    }
    case Type::kPolygon: {
      // teb takes the distance to the nearest edge without checking that
      // the origin is inside; an origin outside has no inscribed disc.
      const int n = static_cast<int>(vertices.size());
      if (!PointInPolygon(0.0, 0.0, vertices.data(), n)) return 0.0;
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d& a = vertices[i];
        const Eigen::Vector2d& b = vertices[(i + 1) % n];
        best = std::min(
            best, PointSegmentDistance(0.0, 0.0, a.x(), a.y(), b.x(), b.y()));
      }
      return best;
    }
  }
  return 0.0;
}

double RobotFootprint::CircumscribedRadius() const {
  switch (type) {
    case Type::kPoint:
      return 0.0;
    case Type::kCircular:
      return radius;
    case Type::kTwoCircles:
      return std::max(std::abs(front_offset) + front_radius,
                      std::abs(rear_offset) + rear_radius);
    case Type::kPolygon: {
      double best = 0.0;
      for (const Eigen::Vector2d& v : vertices) best = std::max(best, v.norm());
      return best;
    }
  }
  return 0.0;
}

double RobotFootprint::Distance(double x, double y, double theta,
                                const Obstacle& obstacle, double time) const {
  const double pose[3] = {x, y, theta};
  return Distance<double>(pose, obstacle, time);
}

}  // namespace mpteb
