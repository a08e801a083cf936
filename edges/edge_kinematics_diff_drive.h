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
