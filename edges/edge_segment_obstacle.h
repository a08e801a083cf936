#ifndef MPTEB_EDGES_EDGE_SEGMENT_OBSTACLE_H_
#define MPTEB_EDGES_EDGE_SEGMENT_OBSTACLE_H_

#include "edges/edge_obstacle.h"
#include "edges/robot_footprint.h"
#include "framework/edge.h"
#include "framework/geometry.h"
#include "framework/obstacles.h"
#include "glog/logging.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

// Clearance between two band poses (beyond teb_local_planner).  teb checks
// obstacles at the poses only; an obstacle close to the band then pushes the
// poses beside it apart along the band, they bunch up on either side and the
// segment between them jumps over the obstacle, a local minimum the solver
// does not leave.  This edge places the footprint at the pose interpolated
// between s_i and s_{i+1} at the fraction `s` closest to the obstacle (chosen
// when the graph is built, constant during the solve):
//
//   q(s) = ((1 - s) x_i + s x_{i+1},  (1 - s) y_i + s y_{i+1},
//           theta_i + s * NormalizeAngle(theta_{i+1} - theta_i))
//   d    = footprint distance between q(s) and the obstacle
//   e    = ( PenaltyBoundFromBelow(d, min_obstacle_dist, epsilon),
//            PenaltyBoundFromBelow(d, inflation_dist, 0) )            [m]
//
// so the push is shared by both poses, sideways for an obstacle beside the
// middle of the segment.
// Vertices: VertexPose s_i (3), VertexPose s_{i+1} (3).  Parameters: the
// obstacle and footprint (held by pointer: the caller keeps them alive
// while the graph exists), s in [0, 1], ObstacleParams (metres).  The
// planner sets the weights {weight_obstacle, weight_inflation}.
// Registry name "segment_obstacle".
struct SegmentObstacleCost {
  // Every residual is one of teb's penalties: 0 only on its constant
  // branch, so Linearize skips the Jacobian there (framework/edge.h).
  static constexpr bool kHinge = true;

  const Obstacle* obstacle = nullptr;
  const RobotFootprint* footprint = nullptr;
  double s = 0.5;
  ObstacleParams params;

  template <typename T>
  bool operator()(const T* const pose1, const T* const pose2,
                  T* residual) const {
    const T s_t(s);
    const T q[3] = {
        (T(1.0) - s_t) * pose1[0] + s_t * pose2[0],
        (T(1.0) - s_t) * pose1[1] + s_t * pose2[1],
        pose1[2] + s_t * NormalizeAngle(pose2[2] - pose1[2])};
    const T d = footprint->Distance(q, *obstacle);
    residual[0] = PenaltyBoundFromBelow(d, params.min_obstacle_dist,
                                        params.penalty_epsilon);
    residual[1] = PenaltyBoundFromBelow(d, params.inflation_dist, 0.0);
    return true;
  }
};

class EdgeSegmentObstacle final
    : public Edge<SegmentObstacleCost, 2, VertexPose, VertexPose> {
 public:
  static constexpr char kName[] = "segment_obstacle";
  static constexpr char kGroup[] = "obstacle";

  EdgeSegmentObstacle(VertexPose* pose1, VertexPose* pose2,
                      const Obstacle* obstacle,
                      const RobotFootprint* footprint, double s,
                      const ObstacleParams& params)
      : Edge(SegmentObstacleCost{obstacle, footprint, s, params}, pose1,
             pose2) {
    CHECK(obstacle != nullptr);
    CHECK(footprint != nullptr);
    CHECK(s >= 0.0 && s <= 1.0) << s;
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_SEGMENT_OBSTACLE_H_
