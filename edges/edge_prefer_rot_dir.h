#ifndef MPTEB_EDGES_EDGE_PREFER_ROT_DIR_H_
#define MPTEB_EDGES_EDGE_PREFER_ROT_DIR_H_

#include "framework/edge.h"
#include "framework/geometry.h"
#include "framework/penalties.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

// Preference for one rotation direction between consecutive band poses
// s_i, s_{i+1} (teb's EdgePreferRotDir), with dth = NormalizeAngle(th_{i+1}
// - th_i) and sign = +1 to prefer left (counter-clockwise), -1 for right:
//
//   e = PenaltyBoundFromBelow(sign * dth, 0, 0) = max(0, -sign * dth)  [rad]
//
// so turns in the other direction cost, turns in the preferred one are
// free.  teb uses it during oscillation recovery, to commit the robot to one
// way round when it keeps switching between turning left and right.
// Vertices: VertexPose s_i (3), VertexPose s_{i+1} (3).  Parameters:
// prefer_left.  Registry name "prefer_rotdir"; teb's weight_prefer_rotdir.
// Same error as teb (the hinge is already smooth away from dth = 0; the
// wrap at dth = +-pi jumps from one side to the other, as in teb).
struct PreferRotDirCost {
  // Every residual is one of teb's penalties: 0 only on its constant
  // branch, so Linearize skips the Jacobian there (framework/edge.h).
  static constexpr bool kHinge = true;

  // +1 prefers left (counter-clockwise), -1 right.
  double sign = 1.0;

  template <typename T>
  bool operator()(const T* const pose1, const T* const pose2,
                  T* residual) const {
    residual[0] = PenaltyBoundFromBelow(
        T(sign) * NormalizeAngle(pose2[2] - pose1[2]), 0.0, 0.0);
    return true;
  }
};

class EdgePreferRotDir final
    : public Edge<PreferRotDirCost, 1, VertexPose, VertexPose> {
 public:
  static constexpr char kName[] = "prefer_rotdir";
  static constexpr char kGroup[] = "kinematics";

  EdgePreferRotDir(VertexPose* pose1, VertexPose* pose2, bool prefer_left)
      : Edge(PreferRotDirCost{prefer_left ? 1.0 : -1.0}, pose1, pose2) {}

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_PREFER_ROT_DIR_H_
