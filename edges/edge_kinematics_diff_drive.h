#ifndef MPTEB_EDGES_EDGE_KINEMATICS_DIFF_DRIVE_H_
#define MPTEB_EDGES_EDGE_KINEMATICS_DIFF_DRIVE_H_

#include <cmath>

#include "framework/edge.h"
#include "framework/geometry.h"
#include "framework/penalties.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

// Differential-drive kinematics between consecutive band poses s_i, s_{i+1}
// (teb's EdgeKinematicsDiffDrive).  With (dx, dy) = p_{i+1} - p_i:
//
//   e_0 = (cos th_i + cos th_{i+1}) dy - (sin th_i + sin th_{i+1}) dx   [m]
//   e_1 = PenaltyBoundFromBelow(dx cos th_i + dy sin th_i, 0, 0)        [m]
//
// e_0 is zero when both poses lie on one circular arc (or line) tangent to
// both headings, the only paths a diff-drive robot follows at constant
// wheel speeds: the nonholonomic constraint.  e_1 penalises moving against
// the first heading (reversing).
// Vertices: VertexPose s_i (3), VertexPose s_{i+1} (3).  No parameters.
// Registry name "kinematics_diff_drive"; teb's weights
// {weight_kinematics_nh, weight_kinematics_forward_drive}.
// Differences from teb: teb takes |e_0|; the signed value has the same
// square, hence the same cost, and is smooth where the constraint holds,
// which is exactly where the solver ends up (|.| has a kink at its minimum).
struct KinematicsDiffDriveCost {
  template <typename T>
  bool operator()(const T* const pose1, const T* const pose2,
                  T* residual) const {
    const T dx = pose2[0] - pose1[0];
    const T dy = pose2[1] - pose1[1];
    T s1, c1, s2, c2;
    SinCos(pose1[2], &s1, &c1);
    SinCos(pose2[2], &s2, &c2);
    residual[0] = (c1 + c2) * dy - (s1 + s2) * dx;
    residual[1] = PenaltyBoundFromBelow(dx * c1 + dy * s1, 0.0, 0.0);
    return true;
  }

  // The same with its Jacobians by hand: every entry formed as ceres::Jet
  // forms it (a derivative of f * g is f * g' + f' * g, structurally zero
  // terms left out), so equal to autodiff's bit for bit.
  static constexpr bool kAnalyticJacobian = true;
  bool AnalyticJacobianApplies() const { return true; }
  bool Evaluate(double const* const* parameters, double* residual,
                double** jacobians) const {
    const double* pose1 = parameters[0];
    const double* pose2 = parameters[1];
    const double dx = pose2[0] - pose1[0];
    const double dy = pose2[1] - pose1[1];
    double s1, c1, s2, c2;
    SinCos(pose1[2], &s1, &c1);
    SinCos(pose2[2], &s2, &c2);
    const double cos_sum = c1 + c2;
    const double sin_sum = s1 + s2;
    residual[0] = cos_sum * dy - sin_sum * dx;
    const double forward = dx * c1 + dy * s1;
    residual[1] = PenaltyBoundFromBelow(forward, 0.0, 0.0);
    const double slope = PenaltyBoundFromBelowSlope(forward, 0.0, 0.0);
    // d e_0 / d theta_k = (-s_k) dy - c_k dx; d forward / d theta_1 =
    // dx (-s_1) + dy c_1.
    if (jacobians[0] != nullptr) {
      double* j = jacobians[0];
      j[0] = sin_sum;
      j[1] = -cos_sum;
      j[2] = -s1 * dy - c1 * dx;
      j[3] = slope * -c1;
      j[4] = slope * -s1;
      j[5] = slope * (dx * -s1 + dy * c1);
    }
    if (jacobians[1] != nullptr) {
      double* j = jacobians[1];
      j[0] = -sin_sum;
      j[1] = cos_sum;
      j[2] = -s2 * dy - c2 * dx;
      j[3] = slope * c1;
      j[4] = slope * s1;
      j[5] = 0.0;
    }
    return true;
  }
};

class EdgeKinematicsDiffDrive final
    : public Edge<KinematicsDiffDriveCost, 2, VertexPose, VertexPose> {
 public:
  static constexpr char kName[] = "kinematics_diff_drive";
  static constexpr char kGroup[] = "kinematics";

  EdgeKinematicsDiffDrive(VertexPose* pose1, VertexPose* pose2)
      : Edge(KinematicsDiffDriveCost{}, pose1, pose2) {}

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_KINEMATICS_DIFF_DRIVE_H_
