#ifndef MPTEB_EDGES_EDGE_HUMAN_LIKE_H_
#define MPTEB_EDGES_EDGE_HUMAN_LIKE_H_

#include "framework/edge.h"
#include "framework/geometry.h"
#include "vertices/vertex_human.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

struct HumanLikeParams {
  // Radius of the dead band around the prediction, m: a band pose closer
  // than this to the robot's predicted position costs nothing.
  double tolerance = 0.3;
};

// Attraction of a band pose s_i at its time t_i to the robot's OWN predicted
// position p_s(t_i) (MP-TEB's human-like term, paper eq. 5), with a dead band
// of radius tol:
//
//   d = p_i - p_s                                                      [m]
//   n = |d|
//   e = (1 - tol / max(n, tol)) * d                                    [m]
//
// so |e| = max(n - tol, 0), e points from the prediction to the pose, and
// the cost w/2 |e|^2 = w/2 max(n - tol, 0)^2.
//
// Reading of the paper's eq. 5: printed as w_1 * ||p_r(t) - p_s(t)||, with
// p_s "the predicted human path"; the text says the robot is fed to the
// predictor (Social GAN) as one more agent, so p_s is the path predicted for
// the robot itself, and the term draws the band towards what a person in
// the robot's place would do.  The printed norm is replaced by the
// displacement vector (same squared cost, as edges/edge_via_point.h does,
// and defined where the pose sits on the prediction) and a dead band is
// added: the prediction is a sample of a generative model with a spread of
// tens of centimetres, and pulling the band onto it exactly would fight the
// obstacle and kinematic terms for no social gain.
//
// Smoothness: e is continuous, zero inside the circle n <= tol, and its
// Jacobian jumps from 0 to the unit radial direction at n = tol, so the
// cost is C1 there (curvature 0 inside, 1 radially outside): the same order
// as teb's squared hinge penalties.  A residual smoothed at the circle was
// considered and not taken: its Jacobian vanishes as it meets the circle,
// so Gauss-Newton would approach the tolerance only linearly, while this
// form is exact in the radial direction.  max(n, tol) >= tol > 0 keeps the
// division safe when the pose is on the prediction (there e = 0 and its
// Jacobian is 0).  tol = 0 gives the plain attraction e = d.
//
// The caller computes p_s at the pose's time t_i (the sum of the dT before
// pose i) when the graph is built and holds it during the solve, as
// EdgeDynamicObstacle does; the edge does not depend on the dT vertices.
// Vertices: VertexPose s_i (3), VertexHuman p_s (2, fixed; person_id names
// the robot agent in the prediction).  Parameters: HumanLikeParams.
// Registry name "human_like", group "social"; the planner's weight
// weight_human_like.  The heading is free.
struct HumanLikeCost {
  HumanLikeParams params;

  template <typename T>
  bool operator()(const T* const pose, const T* const prediction,
                  T* residual) const {
    const T dx = pose[0] - prediction[0];
    const T dy = pose[1] - prediction[1];
    if (params.tolerance <= 0.0) {
      residual[0] = dx;
      residual[1] = dy;
      return true;
    }
    const T tolerance(params.tolerance);
    T n = SafeNorm(dx, dy);
    if (n < tolerance) n = tolerance;
    const T scale = T(1.0) - tolerance / n;
    residual[0] = scale * dx;
    residual[1] = scale * dy;
    return true;
  }
};

class EdgeHumanLike final
    : public Edge<HumanLikeCost, 2, VertexPose, VertexHuman> {
 public:
  static constexpr char kName[] = "human_like";
  static constexpr char kGroup[] = "social";

  // CHECKs tolerance finite and >= 0.
  EdgeHumanLike(VertexPose* pose, VertexHuman* prediction,
                const HumanLikeParams& params);

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_HUMAN_LIKE_H_
