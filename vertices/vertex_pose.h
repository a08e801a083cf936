#ifndef MPTEB_VERTICES_VERTEX_POSE_H_
#define MPTEB_VERTICES_VERTEX_POSE_H_

#include "Eigen/Core"
#include "ceres/manifold.h"
#include "framework/geometry.h"
#include "framework/vertex.h"

namespace mpteb {

// Plus and Minus of poses in (x, y, theta) coordinates: translation is
// Euclidean, the heading wraps to (-pi, pi].  Minus takes the shortest
// angular difference, so Minus(Plus(x, d), x) == d for |d_theta| < pi.  Both
// Jacobians are the identity, written out by hand: Ceres calls PlusJacobian
// for every pose in every iteration, and autodiff through atan2/sin/cos
// there cost about a tenth of a TEB solve.
class PoseManifold final : public IdentityPlusJacobianManifold {
 public:
  int AmbientSize() const override { return 3; }
  int TangentSize() const override { return 3; }
  bool Plus(const double* x, const double* delta,
            double* x_plus_delta) const override;
  bool Minus(const double* y, const double* x,
             double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

// A robot pose (x, y, theta) in metres and radians: teb's VertexPose.
class VertexPose : public Vertex<3> {
 public:
  static constexpr char kTypeName[] = "pose";

  VertexPose() = default;
  VertexPose(double x, double y, double theta) { Set(x, y, theta); }

  const char* TypeName() const override { return kTypeName; }
  ceres::Manifold* manifold() const override;

  double x() const { return estimate_[0]; }
  double y() const { return estimate_[1]; }
  double theta() const { return estimate_[2]; }
  Eigen::Vector2d position() const { return {estimate_[0], estimate_[1]}; }
  // Stores theta wrapped to (-pi, pi].
  void Set(double x, double y, double theta);
};

}  // namespace mpteb

#endif  // MPTEB_VERTICES_VERTEX_POSE_H_
