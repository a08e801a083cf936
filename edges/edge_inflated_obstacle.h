#ifndef MPTEB_EDGES_EDGE_INFLATED_OBSTACLE_H_
#define MPTEB_EDGES_EDGE_INFLATED_OBSTACLE_H_

#include "edges/edge_obstacle.h"
#include "edges/robot_footprint.h"
#include "framework/edge.h"
#include "framework/geometry.h"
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

  // Hand-written derivatives (framework/edge.h) where the distance is |p -
  // o| minus constants (a point or circular footprint, a point or circle
  // obstacle): SafeNormJetGradient, equal to autodiff exactly; theta does
  // not enter.  The other shapes use autodiff.
  static constexpr bool kAnalyticJacobian = true;
  bool AnalyticJacobianApplies() const {
    return (footprint->type == RobotFootprint::Type::kPoint ||
            footprint->type == RobotFootprint::Type::kCircular) &&
           (obstacle->type == Obstacle::Type::kPoint ||
            obstacle->type == Obstacle::Type::kCircle);
  }
  bool Evaluate(double const* const* parameters, double* residual,
                double** jacobians) const {
    const double* pose = parameters[0];
    if (!(*this)(pose, residual)) return false;
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    // As RobotFootprint::Distance (at time 0) and PointObstacleDistance
    // compute the offset.
    const double x =
        (pose[0] - obstacle->velocity.x() * 0.0) - obstacle->points[0].x();
    const double y =
        (pose[1] - obstacle->velocity.y() * 0.0) - obstacle->points[0].y();
    double dx;
    double dy;
    SafeNormJetGradient(x, y, &dx, &dy);
    for (int k = 0; k < 2; ++k) {
      // residual_k = bound_k - d on the penalty's active branch, where it
      // is > 0 (or NaN); else the constant 0.
      const bool active = residual[k] != 0.0;
      jacobians[0][3 * k + 0] = active ? -dx : 0.0;
      jacobians[0][3 * k + 1] = active ? -dy : 0.0;
      jacobians[0][3 * k + 2] = 0.0;
    }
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
