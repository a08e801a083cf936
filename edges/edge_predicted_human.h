#ifndef MPTEB_EDGES_EDGE_PREDICTED_HUMAN_H_
#define MPTEB_EDGES_EDGE_PREDICTED_HUMAN_H_

#include <cmath>

#include "edges/robot_footprint.h"
#include "framework/edge.h"
#include "framework/geometry.h"
#include "framework/obstacles.h"
#include "framework/penalties.h"
#include "vertices/vertex_human.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

struct PredictedHumanParams {
  // Robot-surface to person-surface clearance wanted (e_0's bound), m.
  double min_human_dist = 0.5;
  // Clearance beyond which e_1 vanishes, m.
  double human_inflation_dist = 1.0;
  // Margin kept beyond min_human_dist, m.
  double penalty_epsilon = 0.05;
  // The person as a disc of this radius around the predicted position, m
  // (0: a point).
  double person_radius = 0.3;
  // Weight w_k of the predictor's sample k (the edge's residuals are scaled
  // by sqrt(w_k)); with weights summing to 1 over the samples the edges of
  // one pose and person add up to the expected cost over the samples.
  double sample_weight = 1.0;
};

// Clearance of band pose s_i at its time t_i from ONE person's predicted
// position h = p_h(t_i) in ONE predictor sample k:
//
//   d   = footprint.Distance(s_i, disc(h, person_radius))              [m]
//   e_0 = sqrt(w_k) * PenaltyBoundFromBelow(d, min_human_dist, eps)    [m]
//   e_1 = sqrt(w_k) * PenaltyBoundFromBelow(d, human_inflation_dist, 0)[m]
//
// the hinges of EdgeDynamicObstacle, with the person's position taken from
// a (multi-sample) trajectory predictor instead of a constant-velocity
// extrapolation.  The planner adds one edge per pose, person and sample, so
// with sum_k w_k = 1 the cost is the expectation over the samples.  d is
// signed on overlap as RobotFootprint::Distance is for circles (about
// -person_radius with the robot's centre on the person's), so a band that
// runs through a person still has a gradient out.
//
// This is the time-indexed prediction teb_local_planner's users have asked
// for for years: teb's dynamic obstacles are extrapolated with a constant
// velocity only (teb PR #54, 2017) and requests to feed it a predicted
// trajectory (x, y, t) per obstacle (e.g.
// https://github.com/rst-tud/teb_local_planner/issues/376, "How to setup
// trajectory for obstacles") remain open.  Here the caller evaluates any
// predictor at the pose's time t_i (the sum of the dT before pose i) when
// the graph is built and holds it during the solve, as EdgeDynamicObstacle
// does; the edge does not depend on the dT vertices.
//
// The person's position is a vertex of the edge, so the graph shows whose
// prediction the edge holds (person_id, time, sample).  It enters the
// distance by moving the robot instead of the person: the footprint placed
// at (x_i - h_x, y_i - h_y, theta_i) against the disc at the origin, which
// is exact and keeps every RobotFootprint type usable with h of the
// functor's scalar type.
//
// Vertices: VertexPose s_i (3), VertexHuman h (2, fixed).  Parameters:
// PredictedHumanParams.  The footprint is held by pointer: the caller keeps
// it alive, and unchanged, while the edge or any cost function made from it
// exists.  Registry name "predicted_human", group "social"; the planner's
// weights {weight_predicted_human, weight_predicted_human_inflation}.
struct PredictedHumanCost {
  // Every residual is one of teb's penalties times a constant: 0 only on
  // the penalty's constant branch, so Linearize skips the Jacobian there
  // (framework/edge.h).
  static constexpr bool kHinge = true;

  const RobotFootprint* footprint = nullptr;
  // The person's disc centred at the origin (a point for radius 0).
  Obstacle person;
  PredictedHumanParams params;

  template <typename T>
  bool operator()(const T* const pose, const T* const human,
                  T* residual) const {
    const T shifted[3] = {pose[0] - human[0], pose[1] - human[1], pose[2]};
    const T d = footprint->Distance(shifted, person);
    const T scale(std::sqrt(params.sample_weight));
    residual[0] = scale * PenaltyBoundFromBelow(d, params.min_human_dist,
                                                params.penalty_epsilon);
    residual[1] =
        scale * PenaltyBoundFromBelow(d, params.human_inflation_dist, 0.0);
    return true;
  }

  // Hand-written derivatives (framework/edge.h) for the point and circular
  // footprints, whose distance is |p - h| minus constants: operator()'s
  // Jet arithmetic step for step, so the Jacobians equal autodiff's
  // exactly.  With a person at distance r = |p - h| (SafeNorm), dr/dp =
  // (2 (p - h)) / (2 r) (Jet's sqrt of the squared norm; below
  // kSafeNormEpsilon SafeNorm's quadratic), dr/dh = -dr/dp, and theta does
  // not enter.  The other footprints use autodiff.
  static constexpr bool kAnalyticJacobian = true;
  bool AnalyticJacobianApplies() const {
    return footprint->type == RobotFootprint::Type::kPoint ||
           footprint->type == RobotFootprint::Type::kCircular;
  }
  bool Evaluate(double const* const* parameters, double* residual,
                double** jacobians) const {
    const double* pose = parameters[0];
    const double* human = parameters[1];
    if (!(*this)(pose, human, residual)) return false;
    if (jacobians == nullptr) return true;
    double dx;
    double dy;
    SafeNormJetGradient(pose[0] - human[0], pose[1] - human[1], &dx, &dy);
    const double scale = std::sqrt(params.sample_weight);
    for (int k = 0; k < 2; ++k) {
      // residual_k = scale * (bound_k - d) on the penalty's active branch,
      // where bound_k - d > 0 (or NaN); else the constant 0.
      const bool active = residual[k] != 0.0;
      const double slope_x = active ? scale * -dx : 0.0;
      const double slope_y = active ? scale * -dy : 0.0;
      if (jacobians[0] != nullptr) {
        jacobians[0][3 * k + 0] = slope_x;
        jacobians[0][3 * k + 1] = slope_y;
        jacobians[0][3 * k + 2] = 0.0;
      }
      if (jacobians[1] != nullptr) {
        jacobians[1][2 * k + 0] = -slope_x;
        jacobians[1][2 * k + 1] = -slope_y;
      }
    }
    return true;
  }
};

class EdgePredictedHuman final
    : public Edge<PredictedHumanCost, 2, VertexPose, VertexHuman> {
 public:
  static constexpr char kName[] = "predicted_human";
  static constexpr char kGroup[] = "social";

  // CHECKs footprint != nullptr and the parameters finite with
  // person_radius, penalty_epsilon and sample_weight >= 0.
  EdgePredictedHuman(VertexPose* pose, VertexHuman* human,
                     const RobotFootprint* footprint,
                     const PredictedHumanParams& params);

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_PREDICTED_HUMAN_H_
