#ifndef MPTEB_EDGES_EDGE_PRIORITY_SIDE_H_
#define MPTEB_EDGES_EDGE_PRIORITY_SIDE_H_

#include <cmath>
#include <limits>

#include "Eigen/Core"
#include "framework/edge.h"
#include "framework/geometry.h"
#include "vertices/vertex_human.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

struct PrioritySideParams {
  // Traffic side: +1 right-hand traffic (the robot keeps right, oncoming
  // people pass on its LEFT), -1 left-hand traffic.
  int side = 1;
  // Lateral offset of the person, on the side they should pass on, below
  // which the edge costs, m.  The residual is capped at 2 * margin.
  double margin = 0.8;
  // PriorityApplies only (the caller's gating): the interaction range ahead
  // of the robot, m; the half-angle of the cone of oncoming directions
  // around the robot's reversed heading, degrees; the speed below which a
  // person counts as standing, m/s.
  double range = 4.0;
  double oncoming_angle_deg = 60.0;
  double min_person_speed = 0.1;
  // PriorityApplies only: also on poses where the robot reverses (it still
  // faces the people ahead, and backing up is how a band gives way in a
  // narrow passage).  false: teb-like forward meetings only.
  bool while_reversing = false;
  // NaN (the paper's eq. 7): the lateral offset is measured across the
  // pose's heading theta_i.  Finite: across this fixed heading instead (the
  // caller gives the reverse of the person's walking direction), so the
  // residual depends on the pose's position only: a band cannot satisfy
  // the term by turning toward the wall, only by moving over.
  double frame_heading = std::numeric_limits<double>::quiet_NaN();
};

namespace priority_side_internal {

// The cap's corner is rounded over h in [cap - b, cap + b], b this fraction
// of the cap (b = margin / 2): a quadratic blend that keeps the value and
// slope of the hinge at cap - b and reaches cap with zero slope at cap + b.
inline constexpr double kCapBlendFraction = 0.25;

}  // namespace priority_side_internal

// Priority side (MP-TEB, paper eq. 7 and 8) for one band pose s_i and one
// person's position h at the pose's time t_i (the person the caller found
// ahead and oncoming, see PriorityApplies):
//
//   lateral = cos(phi) (h_y - y_i) - sin(phi) (h_x - x_i)              [m]
//   phi     = theta_i, or the fixed frame_heading when it is finite
//   u       = max(margin - side * lateral, 0)                          [m]
//   e       = SoftCap(u, cap),  cap = 2 * margin                       [m]
//
// lateral is the paper's e_pri, the person's offset in the robot frame
// (> 0: on the robot's left).  With side = +1 (right-hand traffic) the
// robot should keep oncoming people on its left by at least margin;
// side = -1 mirrors that.  SoftCap(u, cap) is min(u, cap) with its corner
// rounded (b = cap / 4 = margin / 2):
//
//   SoftCap(u) = u                              for u <= cap - b
//              = u - (u - cap + b)^2 / (4 b)    for cap - b < u < cap + b
//              = cap                            for u >= cap + b
//
// so e = margin - side * lateral exactly while side * lateral is in
// [-margin / 2, margin], and e = cap once the person is 1.5 * margin on the
// wrong side.
//
// Reading of the paper: eq. 8 subtracts e_pri from the objective, i.e.
// rewards the person's lateral offset without bound; that is not a
// least-squares residual and would push the band sideways without limit.
// The intent (keep right, let oncoming people pass on the left) is this
// hinge, bounded so that a person passed on the wrong side when nothing
// else is possible (a narrow corridor, a person who stepped across) costs
// at most w/2 cap^2 instead of dominating the obstacle and kinematic
// terms.  The lower corner (u = 0) is not rounded: there the cost u^2 is
// already C1, as for teb's hinges.  The cap's corner is, because there the
// cost's slope would drop from 2 cap to 0 at once; rounded, the cost is C1
// everywhere.  Beyond the cap the edge has no gradient on purpose: the
// solver is not told to drag the band across a person it has already
// committed to pass on the wrong side.
//
// Vertices: VertexPose s_i (3), VertexHuman h (2, fixed).  Parameters:
// side and margin of PrioritySideParams.  Registry name "priority_side",
// group "social"; the planner's weight weight_priority_side.
struct PrioritySideCost {
  double side = 1.0;
  double margin = 0.8;
  // Finite: the heading the lateral offset is measured across, instead of
  // the pose's theta (PrioritySideParams::frame_heading).
  double frame_heading = std::numeric_limits<double>::quiet_NaN();

  template <typename T>
  bool operator()(const T* const pose, const T* const human,
                  T* residual) const {
    T s, c;
    if (std::isfinite(frame_heading)) {
      s = T(std::sin(frame_heading));
      c = T(std::cos(frame_heading));
    } else {
      SinCos(pose[2], &s, &c);
    }
    const T lateral = c * (human[1] - pose[1]) - s * (human[0] - pose[0]);
    T u = T(margin) - T(side) * lateral;
    if (u < T(0.0)) u = T(0.0);
    const double cap = 2.0 * margin;
    const double b = priority_side_internal::kCapBlendFraction * cap;
    if (u <= T(cap - b)) {
      residual[0] = u;
    } else if (u < T(cap + b)) {
      const T excess = u - T(cap - b);
      residual[0] = u - excess * excess / T(4.0 * b);
    } else {
      residual[0] = T(cap);
    }
    return true;
  }
};

class EdgePrioritySide final
    : public Edge<PrioritySideCost, 1, VertexPose, VertexHuman> {
 public:
  static constexpr char kName[] = "priority_side";
  static constexpr char kGroup[] = "social";

  // CHECKs side is +1 or -1 and margin finite and > 0 (and the gating
  // parameters as PriorityApplies does).
  EdgePrioritySide(VertexPose* pose, VertexHuman* person,
                   const PrioritySideParams& params);

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

// The gating rule for EdgePrioritySide, for the caller at graph-build time:
// true when the person is
//  - ahead: their offset along the robot's heading is in (0, range] (the
//    lateral offset is not bounded: a person far to the correct side costs
//    nothing anyway);
//  - oncoming: walking faster than min_person_speed with the angle between
//    their velocity and the robot's heading above 180 - oncoming_angle_deg,
//    i.e. cos(angle) < -cos(oncoming_angle_deg), so they have a component
//    towards the robot along its heading;
// and the robot is not reversing (robot_velocity_world against its heading
// by more than min_person_speed): the edge measures sides against the
// heading, and a robot backing up is not meeting the people ahead of it.
// With params.while_reversing the last test is left out (and
// robot_velocity_world is not read).
// A standing robot (zero velocity) is gated on its heading.  robot_pose is
// (x, y, theta) in the world frame, the velocities are world-frame, m/s.
// False for non-finite inputs.  CHECKs the parameters.
bool PriorityApplies(const Eigen::Vector3d& robot_pose,
                     const Eigen::Vector2d& robot_velocity_world,
                     const Eigen::Vector2d& person,
                     const Eigen::Vector2d& person_velocity,
                     const PrioritySideParams& params);

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_PRIORITY_SIDE_H_
