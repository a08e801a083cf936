#ifndef MPTEB_PLANNERS_INITIAL_PATH_H_
#define MPTEB_PLANNERS_INITIAL_PATH_H_

#include <vector>

#include "Eigen/Core"
#include "planners/planner.h"

namespace mpteb {

// Poses along a polyline for TimedElasticBand::InitFromPath: each heading
// along its next segment, the first and last replaced by start and goal.
std::vector<Pose2d> PathPoses(const std::vector<Eigen::Vector2d>& points,
                              const Pose2d& start, const Pose2d& goal);

// Distance between the segment [a, b] and an obstacle (at its current
// position); 0 when they touch or the segment enters it.
double SegmentObstacleDistance(const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b,
                               const Obstacle& obstacle);

// The shortest start-to-goal path around `obstacles` inflated by
// `inflation` (the reduced visibility graph and class search of hteb,
// visibility_graph.h and h_signature.h), as poses; just start and goal
// when the straight line keeps `inflation` from every obstacle (then no
// graph is built); empty when no path exists (e.g. a walled-in goal,
// or a start that has to back out of a pocket, see FindClassPaths).
std::vector<Pose2d> ShortestPathAround(const Obstacles& obstacles,
                                       const Pose2d& start, const Pose2d& goal,
                                       double inflation);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_INITIAL_PATH_H_
