#ifndef MPTEB_EDGES_EDGE_OBSTACLE_H_
#define MPTEB_EDGES_EDGE_OBSTACLE_H_

#include "edges/robot_footprint.h"
#include "framework/edge.h"
#include "framework/obstacles.h"
#include "framework/penalties.h"
#include "glog/logging.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

// teb's static obstacle parameters (teb_config.h defaults), metres.
struct ObstacleParams {
  // Clearance the robot must keep (e_0's bound).
  double min_obstacle_dist = 0.5;
  // Clearance beyond which EdgeInflatedObstacle's soft term vanishes.
  double inflation_dist = 0.6;
  // Margin kept beyond min_obstacle_dist.
  double penalty_epsilon = 0.05;
};

namespace internal {

inline void CheckObstacleEdgeArguments(const Obstacle* obstacle,
                                       const RobotFootprint* footprint,
                                       double penalty_epsilon) {
  CHECK(obstacle != nullptr);
  CHECK(footprint != nullptr);
  CHECK(!obstacle->points.empty());
  CHECK_GE(penalty_epsilon, 0.0);
}

}  // namespace internal

// Clearance from a static obstacle for one band pose s_i (teb's
// EdgeObstacle):
//
//   d   = footprint.Distance(s_i, obstacle)                              [m]
//   e_0 = PenaltyBoundFromBelow(d, min_obstacle_dist, eps)               [m]
//
// d is the distance between the robot's footprint placed at s_i and the
// obstacle's boundary (edges/robot_footprint.h), 0 on overlap.
// Vertices: VertexPose s_i (3).  Parameters: ObstacleParams (only
// min_obstacle_dist and penalty_epsilon are used).  The obstacle and the
// footprint are held by pointer, not copied: the caller keeps both alive,
// and unchanged, while the edge or any cost function made from it exists.
// Registry name "obstacle"; teb's weight_obstacle.
// Differences from teb: autodiff instead of numeric Jacobians; the
// footprint distance is clamped at 0 on overlap (see RobotFootprint), where
// teb's circle footprints go negative; no obstacle_cost_exponent.
struct ObstacleCost {
  // Every residual is one of teb's penalties: 0 only on its constant
  // branch, so Linearize skips the Jacobian there (framework/edge.h).
  static constexpr bool kHinge = true;

  const Obstacle* obstacle = nullptr;
  const RobotFootprint* footprint = nullptr;
  ObstacleParams params;

  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    const T d = footprint->Distance(pose, *obstacle);
    residual[0] = PenaltyBoundFromBelow(d, params.min_obstacle_dist,
                                        params.penalty_epsilon);
    return true;
  }
};

class EdgeObstacle final : public Edge<ObstacleCost, 1, VertexPose> {
 public:
  static constexpr char kName[] = "obstacle";
  static constexpr char kGroup[] = "obstacle";

  EdgeObstacle(VertexPose* pose, const Obstacle* obstacle,
               const RobotFootprint* footprint, const ObstacleParams& params)
      : Edge(ObstacleCost{obstacle, footprint, params}, pose) {
    internal::CheckObstacleEdgeArguments(obstacle, footprint,
                                         params.penalty_epsilon);
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_OBSTACLE_H_
