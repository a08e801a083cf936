#ifndef MPTEB_EDGES_EDGE_DYNAMIC_OBSTACLE_H_
#define MPTEB_EDGES_EDGE_DYNAMIC_OBSTACLE_H_

#include <cmath>

#include "edges/edge_obstacle.h"
#include "edges/robot_footprint.h"
#include "framework/edge.h"
#include "framework/obstacles.h"
#include "framework/penalties.h"
#include "glog/logging.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

// teb's dynamic obstacle parameters (teb_config.h defaults), metres.
struct DynamicObstacleParams {
  double min_obstacle_dist = 0.5;
  double dynamic_obstacle_inflation_dist = 0.6;
  double penalty_epsilon = 0.05;
};

// Predicted clearance from a moving obstacle for one band pose s_i (teb's
// EdgeDynamicObstacle):
//
//   d   = footprint.Distance(s_i, obstacle, t_i)                         [m]
//   e_0 = PenaltyBoundFromBelow(d, min_obstacle_dist, eps)               [m]
//   e_1 = PenaltyBoundFromBelow(d, dynamic_obstacle_inflation_dist, 0)   [m]
//
// d is measured against the obstacle moved along its constant velocity to
// obstacle.points + obstacle.velocity * t_i, where t_i is the pose's time on
// the band (the sum of the dT before it), accumulated by the caller when the
// graph is built and held constant during the solve, as teb does.  (The
// error does not depend on the dT vertices, so moving a pose in time does
// not move its obstacle until the graph is rebuilt.)
//
// Reading of the paper's eq. 6: printed as w_2 * ||p_r(t) - (p_obs(t) +
// v_obs t)||, minimising that term would pull the robot onto the predicted
// obstacle position.  The intent, and teb's EdgeDynamicObstacle, is a
// penalty that grows as the predicted clearance drops below a minimum; this
// edge implements that hinge.
//
// Vertices: VertexPose s_i (3).  Parameters: time t_i (s, >= 0),
// DynamicObstacleParams.  The obstacle and the footprint are held by
// pointer: the caller keeps both alive, and unchanged, while the edge or any
// cost function made from it exists.  Registry name "dynamic_obstacle";
// teb's weights {weight_dynamic_obstacle, weight_dynamic_obstacle_inflation}.
// Differences from teb: autodiff; the footprint distance is clamped at 0 on
// overlap (see RobotFootprint).
struct DynamicObstacleCost {
  // Every residual is one of teb's penalties: 0 only on its constant
  // branch, so Linearize skips the Jacobian there (framework/edge.h).
  static constexpr bool kHinge = true;

  const Obstacle* obstacle = nullptr;
  const RobotFootprint* footprint = nullptr;
  double time = 0.0;
  DynamicObstacleParams params;

  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    const T d = footprint->Distance(pose, *obstacle, time);
    residual[0] = PenaltyBoundFromBelow(d, params.min_obstacle_dist,
                                        params.penalty_epsilon);
    residual[1] =
        PenaltyBoundFromBelow(d, params.dynamic_obstacle_inflation_dist, 0.0);
    return true;
  }
};

class EdgeDynamicObstacle final
    : public Edge<DynamicObstacleCost, 2, VertexPose> {
 public:
  static constexpr char kName[] = "dynamic_obstacle";
  static constexpr char kGroup[] = "obstacle";

  EdgeDynamicObstacle(VertexPose* pose, const Obstacle* obstacle,
                      const RobotFootprint* footprint, double time,
                      const DynamicObstacleParams& params)
      : Edge(DynamicObstacleCost{obstacle, footprint, time, params}, pose) {
    internal::CheckObstacleEdgeArguments(obstacle, footprint,
                                         params.penalty_epsilon);
    CHECK(std::isfinite(time) && time >= 0.0) << "time " << time;
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_DYNAMIC_OBSTACLE_H_
