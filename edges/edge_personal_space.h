#ifndef MPTEB_EDGES_EDGE_PERSONAL_SPACE_H_
#define MPTEB_EDGES_EDGE_PERSONAL_SPACE_H_

#include <cmath>

#include "Eigen/Core"
#include "framework/edge.h"
#include "vertices/vertex_human.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

struct PersonalSpaceParams {
  // Standard deviations of the cost Gaussian, m: ahead of the person, behind
  // them and to their sides (Kirby 2009: people want more room in front).
  double sigma_front = 1.2;
  double sigma_rear = 0.6;
  double sigma_side = 0.6;
  // The person's heading phi in the world frame, rad (PersonalSpaceHeading).
  double heading = 0.0;
};

// Asymmetric Gaussian personal space (Kirby, "Social Robot Navigation", CMU
// 2010 / Kirby et al. 2009) around one person's position h at the band
// pose's time; not in the MP-TEB paper.  In the person's frame (heading
// phi), with the robot's centre p_i:
//
//   dx = cos(phi) (x_i - h_x) + sin(phi) (y_i - h_y)   (along the heading)
//   dy = -sin(phi) (x_i - h_x) + cos(phi) (y_i - h_y)  (to the person's left)
//   s_x = sigma_front if dx >= 0, sigma_rear otherwise
//   q  = dx^2 / (2 s_x^2) + dy^2 / (2 sigma_side^2)
//   e  = exp(-q / 2)                                               [1]
//
// so the cost w/2 e^2 = w/2 exp(-q) is the Gaussian itself, 1 at the
// person's centre (e itself is the Gaussian with sigmas times sqrt(2)).
// The switch of s_x at dx = 0 is C1: the derivative of dx^2 / (2 s_x^2)
// vanishes there from both sides; only the curvature jumps.  The residual
// is bounded (0, 1] and smooth at the person's centre (robot on the person:
// e = 1, Jacobian 0), so the term shapes the path around people without
// the hinges' hard wall; the clearance itself is EdgePredictedHuman's job.
// The Gaussian is never exactly 0 (the cost e^2 falls to 1e-6 at about
// 5.3 sigmas, q = 13.8), so the caller adds the edge only for people within
// a few sigma_front of the pose.  Measured between the robot's centre and the
// person's centre (the footprint is not used): the sigmas include both
// bodies.  The heading is a parameter fixed at graph-build time; the
// robot's heading does not enter.
//
// For a walking person phi is the direction of their velocity.  For a
// standing one (no direction of motion) either pass the direction from the
// person to the robot, so the robot always sees the person's front
// (sigma_front, the cautious choice: they are likely to face an approaching
// robot), or set sigma_front = sigma_rear = sigma_side for a round space;
// PersonalSpaceHeading does the former.
//
// Vertices: VertexPose s_i (3), VertexHuman h (2, fixed).  Parameters:
// PersonalSpaceParams.  Registry name "personal_space", group "social";
// the planner's weight weight_personal_space.
struct PersonalSpaceCost {
  PersonalSpaceParams params;

  template <typename T>
  bool operator()(const T* const pose, const T* const human,
                  T* residual) const {
    using std::exp;
    const double c = std::cos(params.heading);
    const double s = std::sin(params.heading);
    const T rx = pose[0] - human[0];
    const T ry = pose[1] - human[1];
    const T dx = T(c) * rx + T(s) * ry;
    const T dy = T(-s) * rx + T(c) * ry;
    const double sx = dx >= T(0.0) ? params.sigma_front : params.sigma_rear;
    const T q = dx * dx / T(2.0 * sx * sx) +
                dy * dy / T(2.0 * params.sigma_side * params.sigma_side);
    residual[0] = exp(T(-0.5) * q);
    return true;
  }
};

class EdgePersonalSpace final
    : public Edge<PersonalSpaceCost, 1, VertexPose, VertexHuman> {
 public:
  static constexpr char kName[] = "personal_space";
  static constexpr char kGroup[] = "social";

  // CHECKs the sigmas finite and > 0 and the heading finite.
  EdgePersonalSpace(VertexPose* pose, VertexHuman* person,
                    const PersonalSpaceParams& params);

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

// The heading to give PersonalSpaceParams for a person at `person` moving
// at `person_velocity` (world frame, m/s): the direction of the velocity
// when faster than min_speed, otherwise the direction from the person to
// `robot` (a standing person faces the robot), and 0 when the robot is on
// the person too.  Radians in [-pi, pi].
double PersonalSpaceHeading(const Eigen::Vector2d& person,
                            const Eigen::Vector2d& person_velocity,
                            const Eigen::Vector2d& robot,
                            double min_speed = 0.1);

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_PERSONAL_SPACE_H_
