#include "planners/initial_path.h"

#include <algorithm>
#include <cmath>

#include "framework/geometry.h"
#include "planners/h_signature.h"
#include "planners/visibility_graph.h"

namespace mpteb {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool SegmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double PointToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                      const Eigen::Vector2d& b) {
  return PointSegmentDistance(p.x(), p.y(), a.x(), a.y(), b.x(), b.y());
}

}  // namespace

double SegmentObstacleDistance(const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b,
                               const Obstacle& obstacle) {
  const std::vector<Eigen::Vector2d>& q = obstacle.points;
  switch (obstacle.type) {
    case Obstacle::Type::kPoint:
      return PointToSegment(q[0], a, b);
    case Obstacle::Type::kCircle:
      return std::max(0.0, PointToSegment(q[0], a, b) - obstacle.radius);
    case Obstacle::Type::kSegment:
    case Obstacle::Type::kPolygon:
      break;
  }
  // Inside a polygon, or crossing one of its edges: 0.  Else the closest
  // pair lies at an end point of one of two segments.
  double best = std::min(obstacle.Distance(a), obstacle.Distance(b));
  const size_t n = q.size();
  const size_t edges = obstacle.type == Obstacle::Type::kSegment ? 1 : n;
  for (size_t i = 0; i < edges && best > 0.0; ++i) {
    const Eigen::Vector2d& c = q[i];
    const Eigen::Vector2d& d = q[(i + 1) % n];
    if (SegmentsCross(a, b, c, d)) return 0.0;
    best = std::min({best, PointToSegment(c, a, b), PointToSegment(d, a, b)});
  }
  return best;
}

std::vector<Pose2d> PathPoses(const std::vector<Eigen::Vector2d>& points,
                              const Pose2d& start, const Pose2d& goal) {
  std::vector<Pose2d> poses;
  poses.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    Pose2d p{points[i].x(), points[i].y(), 0.0};
    if (i + 1 < points.size()) {
      const Eigen::Vector2d d = points[i + 1] - points[i];
      if (d.norm() > 1e-9) p.theta = std::atan2(d.y(), d.x());
    }
    poses.push_back(p);
  }
  if (!poses.empty()) {
    poses.front() = start;
    poses.back() = goal;
  }
  return poses;
}

std::vector<Pose2d> ShortestPathAround(const Obstacles& obstacles,
                                       const Pose2d& start, const Pose2d& goal,
                                       double inflation) {
  bool clear = true;
  for (const Obstacle& o : obstacles) {
    if (SegmentObstacleDistance(start.position(), goal.position(), o) <=
        inflation) {
      clear = false;
      break;
    }
  }
  if (clear) return {start, goal};
  VisibilityGraphOptions options;
  options.inflation = inflation;
  const VisibilityGraph graph(obstacles, start.position(), goal.position(),
                              options);
  const std::vector<ClassPath> paths = FindClassPaths(graph, 1);
  if (paths.empty() || paths.front().points.size() < 2) return {};
  return PathPoses(paths.front().points, start, goal);
}

}  // namespace mpteb
