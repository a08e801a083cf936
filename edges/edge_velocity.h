#ifndef MPTEB_EDGES_EDGE_VELOCITY_H_
#define MPTEB_EDGES_EDGE_VELOCITY_H_

#include "edges/band_kinematics.h"
#include "framework/edge.h"
#include "framework/geometry.h"
#include "framework/penalties.h"
#include "glog/logging.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {

// teb's robot velocity limits (teb_config.h defaults).
struct VelocityLimits {
  // Forward and backward linear speed limits, m/s.
  double max_vel_x = 0.4;
  double max_vel_x_backwards = 0.2;
  // Angular speed limit, rad/s.
  double max_vel_theta = 0.3;
  // Margin kept from each limit, in the limit's unit.
  double penalty_epsilon = 0.05;
  // Measure the distance along the circular arc through both poses instead
  // of the chord.
  bool exact_arc_length = false;
};

// Velocity limits between consecutive band poses s_i, s_{i+1} (teb's
// EdgeVelocity):
//
//   v     = dist / dT * fast_sigmoid(100 * (dx cos th_i + dy sin th_i))  [m/s]
//   omega = NormalizeAngle(th_{i+1} - th_i) / dT                        [rad/s]
//   e_0   = PenaltyBoundToInterval(v, -max_vel_x_backwards, max_vel_x, eps)
//   e_1   = PenaltyBoundToInterval(omega, max_vel_theta, eps)
//
// (BandLinearVelocity in edges/band_kinematics.h: dist is the chord, or the
// arc with exact_arc_length.)  Both errors are zero inside the limits shrunk
// by eps and grow with slope 1 outside.
// Vertices: VertexPose s_i (3), VertexPose s_{i+1} (3), VertexTimeDiff dT_i
// (1).  Parameters: VelocityLimits.  Registry name "velocity"; teb's weights
// {weight_max_vel_x, weight_max_vel_theta}.
// Differences from teb: the chord length is a SafeNorm and the arc factor is
// smooth at zero rotation, so coincident poses give finite Jacobians (teb's
// numeric Jacobians never met the sqrt at 0); otherwise the same error.
struct VelocityCost {
  // Every residual is one of teb's penalties: 0 only on its constant
  // branch, so Linearize skips the Jacobian there (framework/edge.h).
  static constexpr bool kHinge = true;

  VelocityLimits limits;

  template <typename T>
  bool operator()(const T* const pose1, const T* const pose2, const T* const dt,
                  T* residual) const {
    const T v =
        BandLinearVelocity(pose1, pose2, dt[0], limits.exact_arc_length);
    const T omega = BandAngularVelocity(pose1, pose2, dt[0]);
    residual[0] =
        PenaltyBoundToInterval(v, -limits.max_vel_x_backwards, limits.max_vel_x,
                               limits.penalty_epsilon);
    residual[1] = PenaltyBoundToInterval(omega, limits.max_vel_theta,
                                         limits.penalty_epsilon);
    return true;
  }

  // The same with its Jacobians by hand, equal to autodiff's bit for bit
  // (BandVelocitiesWithDerivatives); autodiff itself with exact_arc_length.
  static constexpr bool kAnalyticJacobian = true;
  bool AnalyticJacobianApplies() const { return !limits.exact_arc_length; }
  bool Evaluate(double const* const* parameters, double* residual,
                double** jacobians) const {
    using D = BandVelocityDerivatives;
    D d;
    BandVelocitiesWithDerivatives(parameters[0], parameters[1],
                                  parameters[2][0], &d);
    const double low = -limits.max_vel_x_backwards;
    residual[0] = PenaltyBoundToInterval(d.v, low, limits.max_vel_x,
                                         limits.penalty_epsilon);
    residual[1] = PenaltyBoundToInterval(d.omega, limits.max_vel_theta,
                                         limits.penalty_epsilon);
    const double slope_v = PenaltyBoundToIntervalSlope(
        d.v, low, limits.max_vel_x, limits.penalty_epsilon);
    const double slope_omega = PenaltyBoundToIntervalSlope(
        d.omega, limits.max_vel_theta, limits.penalty_epsilon);
    internal::WritePenaltyJacobians<3, 3, 1>(slope_v, d.dv, slope_omega,
                                             d.domega, jacobians);
    return true;
  }
};

class EdgeVelocity final
    : public Edge<VelocityCost, 2, VertexPose, VertexPose, VertexTimeDiff> {
 public:
  static constexpr char kName[] = "velocity";
  static constexpr char kGroup[] = "kinematics";

  EdgeVelocity(VertexPose* pose1, VertexPose* pose2, VertexTimeDiff* dt,
               const VelocityLimits& limits)
      : Edge(VelocityCost{limits}, pose1, pose2, dt) {
    CHECK_GE(limits.max_vel_x, 0.0);
    CHECK_GE(limits.max_vel_x_backwards, 0.0);
    CHECK_GE(limits.max_vel_theta, 0.0);
    CHECK_GE(limits.penalty_epsilon, 0.0);
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_VELOCITY_H_
