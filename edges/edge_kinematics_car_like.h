#ifndef MPTEB_EDGES_EDGE_KINEMATICS_CAR_LIKE_H_
#define MPTEB_EDGES_EDGE_KINEMATICS_CAR_LIKE_H_

#include <cmath>

#include "framework/edge.h"
#include "framework/geometry.h"
#include "framework/penalties.h"
#include "glog/logging.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

// Car-like kinematics between consecutive band poses s_i, s_{i+1} (teb's
// EdgeKinematicsCarLike).  With (dx, dy) = p_{i+1} - p_i, dist = |(dx, dy)|
// and dth = NormalizeAngle(th_{i+1} - th_i):
//
//   e_0 = (cos th_i + cos th_{i+1}) dy - (sin th_i + sin th_{i+1}) dx   [m]
//   r   = dist / (2 |sin(dth / 2)|)                                     [m]
//   e_1 = PenaltyBoundFromBelow(r, min_turning_radius, 0)               [m]
//
// e_0 is the nonholonomic constraint of EdgeKinematicsDiffDrive (signed,
// same square as teb's |e_0|).  r is the radius of the circle through both
// positions tangent to both headings (exact when e_0 = 0); e_1 is zero for
// straight moves (dth = 0: r is infinite) and penalises arcs tighter than
// the minimum turning radius.  Reversing is allowed (a car-like robot
// backs up), so there is no forward-drive term.
// Vertices: VertexPose s_i (3), VertexPose s_{i+1} (3).  Parameters:
// min_turning_radius, m, >= 0.  Registry name "kinematics_carlike"; teb's
// weights {weight_kinematics_nh, weight_kinematics_turning_radius}.
// Differences from teb: teb's default (exact_arc_length false) uses
// r = dist / |dth|, the arc-length approximation, which underestimates the
// radius (by a factor 2 / pi at |dth| = pi); here the chord form (teb's
// exact_arc_length branch) is used always, since it is the actual radius.
// The two agree within 0.4 % for |dth| < 0.3 rad, the usual band step.
// The division is only done when r < min_turning_radius, i.e. when
// 2 |sin(dth / 2)| > dist / min_turning_radius > 0 (SafeNorm keeps dist > 0),
// so dth = 0 never divides.
struct KinematicsCarLikeCost {
  double min_turning_radius = 0.0;

  template <typename T>
  bool operator()(const T* const pose1, const T* const pose2,
                  T* residual) const {
    using std::abs;
    using std::sin;
    const T dx = pose2[0] - pose1[0];
    const T dy = pose2[1] - pose1[1];
    T s1, c1, s2, c2;
    SinCos(pose1[2], &s1, &c1);
    SinCos(pose2[2], &s2, &c2);
    residual[0] = (c1 + c2) * dy - (s1 + s2) * dx;
    const T dist = SafeNorm(dx, dy);
    const T chord_factor =
        T(2.0) * abs(sin(NormalizeAngle(pose2[2] - pose1[2]) / T(2.0)));
    if (chord_factor * T(min_turning_radius) <= dist) {
      residual[1] = T(0.0);  // r >= min_turning_radius, straight moves too
    } else {
      residual[1] =
          PenaltyBoundFromBelow(dist / chord_factor, min_turning_radius, 0.0);
    }
    return true;
  }
};

class EdgeKinematicsCarLike final
    : public Edge<KinematicsCarLikeCost, 2, VertexPose, VertexPose> {
 public:
  static constexpr char kName[] = "kinematics_carlike";
  static constexpr char kGroup[] = "kinematics";

  EdgeKinematicsCarLike(VertexPose* pose1, VertexPose* pose2,
                        double min_turning_radius)
      : Edge(KinematicsCarLikeCost{min_turning_radius}, pose1, pose2) {
    CHECK(std::isfinite(min_turning_radius) && min_turning_radius >= 0.0)
        << "min_turning_radius " << min_turning_radius;
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_KINEMATICS_CAR_LIKE_H_
