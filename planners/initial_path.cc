#include "planners/initial_path.h"

#include <algorithm>
#include <cmath>

#include "edges/robot_footprint.h"
#include "planners/h_signature.h"
#include "planners/visibility_graph.h"

namespace mpteb {

double SegmentObstacleDistance(const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b,
                               const Obstacle& obstacle) {
  // The segment is a two-point shape for the footprint's shape distance
  // (exact for points, segments and filled polygons); a circle is its
  // centre less the radius.
  const std::vector<footprint_internal::Point2<double>> segment = {
      {a.x(), a.y()}, {b.x(), b.y()}};
  const double radius =
      obstacle.type == Obstacle::Type::kCircle ? obstacle.radius : 0.0;
  return std::max(
      0.0, footprint_internal::ShapeDistance(
               segment, footprint_internal::ObstacleShape<double>(obstacle)) -
               radius);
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
