#ifndef MPTEB_EDGES_EDGE_ACCELERATION_H_
#define MPTEB_EDGES_EDGE_ACCELERATION_H_

// The three acceleration edges of teb's edge_acceleration.h (inner, start,
// goal) in one file as there: they share AccelerationLimits and the way they
// read velocities off the band (edges/band_kinematics.h, as EdgeVelocity).

#include "edges/band_kinematics.h"
#include "framework/edge.h"
#include "framework/penalties.h"
#include "glog/logging.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {

// teb's acceleration limits (teb_config.h defaults).
struct AccelerationLimits {
  // Linear acceleration limit, m/s^2.
  double acc_lim_x = 0.5;
  // Angular acceleration limit, rad/s^2.
  double acc_lim_theta = 0.5;
  // Margin kept from each limit, in the limit's unit.
  double penalty_epsilon = 0.05;
  // Velocities from the arc length instead of the chord, as
  // VelocityLimits::exact_arc_length (teb reads the same config flag in its
  // acceleration edges).  Set both alike.
  bool exact_arc_length = false;
};

namespace internal {

inline void CheckAccelerationLimits(const AccelerationLimits& limits) {
  CHECK_GE(limits.acc_lim_x, 0.0);
  CHECK_GE(limits.acc_lim_theta, 0.0);
  CHECK_GE(limits.penalty_epsilon, 0.0);
}

// The hand-written evaluation of the start and goal terms (their functors'
// Evaluate): a = (v - v_ref) / dT and alpha = (omega - omega_ref) / dT at
// the start, (v_ref - v) / dT and (omega_ref - omega) / dT at the goal, with
// the derivatives the Jets form (v - v_ref: dv; v_ref - v: 0 - dv).
inline void EvaluateBoundaryAcceleration(const AccelerationLimits& limits,
                                         bool at_goal, double v_ref,
                                         double omega_ref,
                                         double const* const* parameters,
                                         double* residual, double** jacobians) {
  using D = BandVelocityDerivatives;
  D d;
  const double dt = parameters[2][0];
  BandVelocitiesWithDerivatives(parameters[0], parameters[1], dt, &d);
  const double dt_d[D::kCount] = {0, 0, 0, 0, 0, 0, 1};
  double v_d[D::kCount], omega_d[D::kCount];
  for (int i = 0; i < D::kCount; ++i) {
    v_d[i] = at_goal ? 0.0 - d.dv[i] : d.dv[i];
    omega_d[i] = at_goal ? 0.0 - d.domega[i] : d.domega[i];
  }
  double a_d[D::kCount], alpha_d[D::kCount];
  const double a = JetQuotient<D::kCount>(at_goal ? v_ref - d.v : d.v - v_ref,
                                          v_d, dt, dt_d, a_d);
  const double alpha = JetQuotient<D::kCount>(
      at_goal ? omega_ref - d.omega : d.omega - omega_ref, omega_d, dt, dt_d,
      alpha_d);
  const double eps = limits.penalty_epsilon;
  residual[0] = PenaltyBoundToInterval(a, limits.acc_lim_x, eps);
  residual[1] = PenaltyBoundToInterval(alpha, limits.acc_lim_theta, eps);
  WritePenaltyJacobians<3, 3, 1>(
      PenaltyBoundToIntervalSlope(a, limits.acc_lim_x, eps), a_d,
      PenaltyBoundToIntervalSlope(alpha, limits.acc_lim_theta, eps), alpha_d,
      jacobians);
}

}  // namespace internal

// Acceleration limits over three consecutive band poses (teb's
// EdgeAcceleration):
//
//   v_k, omega_k as in EdgeVelocity for the interval (s_k, s_{k+1}, dT_k)
//   a     = 2 (v_2 - v_1) / (dT_1 + dT_2)                          [m/s^2]
//   alpha = 2 (omega_2 - omega_1) / (dT_1 + dT_2)                [rad/s^2]
//   e_0   = PenaltyBoundToInterval(a, acc_lim_x, eps)
//   e_1   = PenaltyBoundToInterval(alpha, acc_lim_theta, eps)
//
// The velocities are signed (the fast_sigmoid of the forward projection), so
// switching from forwards to backwards counts as a deceleration through zero.
// Vertices: VertexPose s_1, s_2, s_3 (3 each), VertexTimeDiff dT_1, dT_2 (1
// each).  Parameters: AccelerationLimits.  Registry name "acceleration";
// teb's weights {weight_acc_lim_x, weight_acc_lim_theta}.
// Differences from teb: only the SafeNorm chord and the smooth arc factor of
// EdgeVelocity (finite Jacobians at coincident poses).
struct AccelerationCost {
  // Every residual is one of teb's penalties: 0 only on its constant
  // branch, so Linearize skips the Jacobian there (framework/edge.h).
  static constexpr bool kHinge = true;

  AccelerationLimits limits;

  template <typename T>
  bool operator()(const T* const pose1, const T* const pose2,
                  const T* const pose3, const T* const dt1, const T* const dt2,
                  T* residual) const {
    const T v1 =
        BandLinearVelocity(pose1, pose2, dt1[0], limits.exact_arc_length);
    const T v2 =
        BandLinearVelocity(pose2, pose3, dt2[0], limits.exact_arc_length);
    const T omega1 = BandAngularVelocity(pose1, pose2, dt1[0]);
    const T omega2 = BandAngularVelocity(pose2, pose3, dt2[0]);
    // dT_1 + dT_2 > 0: both stay above their positive minimum.
    const T half_span = (dt1[0] + dt2[0]) / T(2.0);
    residual[0] = PenaltyBoundToInterval(
        (v2 - v1) / half_span, limits.acc_lim_x, limits.penalty_epsilon);
    residual[1] =
        PenaltyBoundToInterval((omega2 - omega1) / half_span,
                               limits.acc_lim_theta, limits.penalty_epsilon);
    return true;
  }

  // The same with its Jacobians by hand, equal to autodiff's bit for bit
  // (BandVelocitiesWithDerivatives, internal::JetQuotient: the Jet's
  // operations on its 11 derivatives); autodiff itself with
  // exact_arc_length.
  static constexpr bool kAnalyticJacobian = true;
  bool AnalyticJacobianApplies() const { return !limits.exact_arc_length; }
  bool Evaluate(double const* const* parameters, double* residual,
                double** jacobians) const {
    using D = BandVelocityDerivatives;
    D d1;
    D d2;
    BandVelocitiesWithDerivatives(parameters[0], parameters[1],
                                  parameters[3][0], &d1);
    BandVelocitiesWithDerivatives(parameters[1], parameters[2],
                                  parameters[4][0], &d2);
    // Derivatives over (s_1, s_2, s_3, dT_1, dT_2): 11 of them.
    constexpr int kN = 11;
    double v1[kN] = {}, v2[kN] = {}, w1[kN] = {}, w2[kN] = {};
    for (int c = 0; c < 3; ++c) {
      v1[c] = d1.dv[c];
      v1[3 + c] = d1.dv[3 + c];
      w1[c] = d1.domega[c];
      w1[3 + c] = d1.domega[3 + c];
      v2[3 + c] = d2.dv[c];
      v2[6 + c] = d2.dv[3 + c];
      w2[3 + c] = d2.domega[c];
      w2[6 + c] = d2.domega[3 + c];
    }
    v1[9] = d1.dv[D::kDt];
    w1[9] = d1.domega[D::kDt];
    v2[10] = d2.dv[D::kDt];
    w2[10] = d2.domega[D::kDt];
    double dv[kN], dw[kN];
    for (int i = 0; i < kN; ++i) {
      dv[i] = v2[i] - v1[i];
      dw[i] = w2[i] - w1[i];
    }
    // half_span = (dT_1 + dT_2) / 2, derivatives 0.5 in both dT.
    const double half_span = (parameters[3][0] + parameters[4][0]) * 0.5;
    double half_d[kN] = {};
    half_d[9] = 0.5;
    half_d[10] = 0.5;
    double a_d[kN], alpha_d[kN];
    const double a =
        internal::JetQuotient<kN>(d2.v - d1.v, dv, half_span, half_d, a_d);
    const double alpha = internal::JetQuotient<kN>(d2.omega - d1.omega, dw,
                                                   half_span, half_d, alpha_d);
    const double eps = limits.penalty_epsilon;
    residual[0] = PenaltyBoundToInterval(a, limits.acc_lim_x, eps);
    residual[1] = PenaltyBoundToInterval(alpha, limits.acc_lim_theta, eps);
    internal::WritePenaltyJacobians<3, 3, 3, 1, 1>(
        PenaltyBoundToIntervalSlope(a, limits.acc_lim_x, eps), a_d,
        PenaltyBoundToIntervalSlope(alpha, limits.acc_lim_theta, eps), alpha_d,
        jacobians);
    return true;
  }
};

class EdgeAcceleration final
    : public Edge<AccelerationCost, 2, VertexPose, VertexPose, VertexPose,
                  VertexTimeDiff, VertexTimeDiff> {
 public:
  static constexpr char kName[] = "acceleration";
  static constexpr char kGroup[] = "kinematics";

  EdgeAcceleration(VertexPose* pose1, VertexPose* pose2, VertexPose* pose3,
                   VertexTimeDiff* dt1, VertexTimeDiff* dt2,
                   const AccelerationLimits& limits)
      : Edge(AccelerationCost{limits}, pose1, pose2, pose3, dt1, dt2) {
    internal::CheckAccelerationLimits(limits);
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

// Acceleration from the robot's measured velocity into the first band
// interval (teb's EdgeAccelerationStart):
//
//   a     = (v - start_v) / dT                                     [m/s^2]
//   alpha = (omega - start_omega) / dT                           [rad/s^2]
//   e_0   = PenaltyBoundToInterval(a, acc_lim_x, eps)
//   e_1   = PenaltyBoundToInterval(alpha, acc_lim_theta, eps)
//
// with v, omega as in EdgeVelocity for (s_0, s_1, dT_0).
// Vertices: VertexPose s_0, s_1 (3 each), VertexTimeDiff dT_0 (1).
// Parameters: AccelerationLimits; start_v (m/s, signed: negative is
// reversing) and start_omega (rad/s), the robot's current velocity.
// Registry name "acceleration_start".  Differences from teb: as
// EdgeAcceleration.
struct AccelerationStartCost {
  // Every residual is one of teb's penalties: 0 only on its constant
  // branch, so Linearize skips the Jacobian there (framework/edge.h).
  static constexpr bool kHinge = true;

  AccelerationLimits limits;
  double start_v = 0.0;
  double start_omega = 0.0;

  template <typename T>
  bool operator()(const T* const pose1, const T* const pose2, const T* const dt,
                  T* residual) const {
    const T v =
        BandLinearVelocity(pose1, pose2, dt[0], limits.exact_arc_length);
    const T omega = BandAngularVelocity(pose1, pose2, dt[0]);
    residual[0] = PenaltyBoundToInterval(
        (v - T(start_v)) / dt[0], limits.acc_lim_x, limits.penalty_epsilon);
    residual[1] =
        PenaltyBoundToInterval((omega - T(start_omega)) / dt[0],
                               limits.acc_lim_theta, limits.penalty_epsilon);
    return true;
  }

  // As AccelerationCost::Evaluate.
  static constexpr bool kAnalyticJacobian = true;
  bool AnalyticJacobianApplies() const { return !limits.exact_arc_length; }
  bool Evaluate(double const* const* parameters, double* residual,
                double** jacobians) const {
    internal::EvaluateBoundaryAcceleration(limits, /*at_goal=*/false, start_v,
                                           start_omega, parameters, residual,
                                           jacobians);
    return true;
  }
};

class EdgeAccelerationStart final
    : public Edge<AccelerationStartCost, 2, VertexPose, VertexPose,
                  VertexTimeDiff> {
 public:
  static constexpr char kName[] = "acceleration_start";
  static constexpr char kGroup[] = "kinematics";

  EdgeAccelerationStart(VertexPose* pose1, VertexPose* pose2,
                        VertexTimeDiff* dt, const AccelerationLimits& limits,
                        double start_v, double start_omega)
      : Edge(AccelerationStartCost{limits, start_v, start_omega}, pose1, pose2,
             dt) {
    internal::CheckAccelerationLimits(limits);
  }

  // For reusing the graph across control cycles: the robot's new velocity.
  // ComputeError() sees it at once; a cost function made before keeps its
  // copy of the old value.
  void SetStartVelocity(double start_v, double start_omega) {
    mutable_functor()->start_v = start_v;
    mutable_functor()->start_omega = start_omega;
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

// Acceleration from the last band interval into the desired goal velocity
// (teb's EdgeAccelerationGoal):
//
//   a     = (goal_v - v) / dT                                      [m/s^2]
//   alpha = (goal_omega - omega) / dT                            [rad/s^2]
//   e_0   = PenaltyBoundToInterval(a, acc_lim_x, eps)
//   e_1   = PenaltyBoundToInterval(alpha, acc_lim_theta, eps)
//
// with v, omega as in EdgeVelocity for (s_{n-1}, s_n, dT_{n-1}).
// Vertices: VertexPose s_{n-1}, s_n (3 each), VertexTimeDiff dT_{n-1} (1).
// Parameters: AccelerationLimits; goal_v (m/s, signed) and goal_omega
// (rad/s), usually 0 to stop at the goal.  Registry name
// "acceleration_goal".  Differences from teb: as EdgeAcceleration.
struct AccelerationGoalCost {
  // Every residual is one of teb's penalties: 0 only on its constant
  // branch, so Linearize skips the Jacobian there (framework/edge.h).
  static constexpr bool kHinge = true;

  AccelerationLimits limits;
  double goal_v = 0.0;
  double goal_omega = 0.0;

  template <typename T>
  bool operator()(const T* const pose_pre_goal, const T* const pose_goal,
                  const T* const dt, T* residual) const {
    const T v = BandLinearVelocity(pose_pre_goal, pose_goal, dt[0],
                                   limits.exact_arc_length);
    const T omega = BandAngularVelocity(pose_pre_goal, pose_goal, dt[0]);
    residual[0] = PenaltyBoundToInterval(
        (T(goal_v) - v) / dt[0], limits.acc_lim_x, limits.penalty_epsilon);
    residual[1] =
        PenaltyBoundToInterval((T(goal_omega) - omega) / dt[0],
                               limits.acc_lim_theta, limits.penalty_epsilon);
    return true;
  }

  // As AccelerationCost::Evaluate.
  static constexpr bool kAnalyticJacobian = true;
  bool AnalyticJacobianApplies() const { return !limits.exact_arc_length; }
  bool Evaluate(double const* const* parameters, double* residual,
                double** jacobians) const {
    internal::EvaluateBoundaryAcceleration(limits, /*at_goal=*/true, goal_v,
                                           goal_omega, parameters, residual,
                                           jacobians);
    return true;
  }
};

class EdgeAccelerationGoal final
    : public Edge<AccelerationGoalCost, 2, VertexPose, VertexPose,
                  VertexTimeDiff> {
 public:
  static constexpr char kName[] = "acceleration_goal";
  static constexpr char kGroup[] = "kinematics";

  EdgeAccelerationGoal(VertexPose* pose_pre_goal, VertexPose* pose_goal,
                       VertexTimeDiff* dt, const AccelerationLimits& limits,
                       double goal_v, double goal_omega)
      : Edge(AccelerationGoalCost{limits, goal_v, goal_omega}, pose_pre_goal,
             pose_goal, dt) {
    internal::CheckAccelerationLimits(limits);
  }

  // As SetStartVelocity.
  void SetGoalVelocity(double goal_v, double goal_omega) {
    mutable_functor()->goal_v = goal_v;
    mutable_functor()->goal_omega = goal_omega;
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_ACCELERATION_H_
