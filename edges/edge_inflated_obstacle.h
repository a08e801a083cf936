#ifndef MPTEB_EDGES_EDGE_INFLATED_OBSTACLE_H_
#define MPTEB_EDGES_EDGE_INFLATED_OBSTACLE_H_

#include "edges/edge_obstacle.h"
#include "edges/robot_footprint.h"
#include "framework/edge.h"
#include "framework/obstacles.h"
#include "framework/penalties.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

// Clearance from a static obstacle with a soft outer band (teb's
// EdgeInflatedObstacle):
//
//   d   = footprint.Distance(s_i, obstacle)                              [m]
//   e_0 = PenaltyBoundFromBelow(d, min_obstacle_dist, eps)               [m]
//   e_1 = PenaltyBoundFromBelow(d, inflation_dist, 0)                    [m]
//
// e_0 is EdgeObstacle's hard clearance (weighted with weight_obstacle); e_1
// pushes gently (weight_inflation, much smaller) out to inflation_dist, so
// the band keeps away from obstacles when it costs little.  teb assumes
// inflation_dist > min_obstacle_dist, and its planner uses EdgeObstacle
// otherwise; e_1 is computed regardless here.
// Vertices: VertexPose s_i (3).  Parameters: ObstacleParams.  The obstacle
// and the footprint are held by pointer: the caller keeps both alive, and
// unchanged, while the edge or any cost function made from it exists.
// Registry name "inflated_obstacle"; teb's weights {weight_obstacle,
// weight_inflation}.
// Differences from teb: as EdgeObstacle.
struct InflatedObstacleCost {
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
    residual[1] = PenaltyBoundFromBelow(d, params.inflation_dist, 0.0);
    return true;
  }
};

class EdgeInflatedObstacle final
    : public Edge<InflatedObstacleCost, 2, VertexPose> {
 public:
  static constexpr char kName[] = "inflated_obstacle";
  static constexpr char kGroup[] = "obstacle";

  EdgeInflatedObstacle(VertexPose* pose, const Obstacle* obstacle,
                       const RobotFootprint* footprint,
                       const ObstacleParams& params)
      : Edge(InflatedObstacleCost{obstacle, footprint, params}, pose) {
    internal::CheckObstacleEdgeArguments(obstacle, footprint,
                                         params.penalty_epsilon);
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_INFLATED_OBSTACLE_H_
