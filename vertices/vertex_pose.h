#ifndef MPTEB_VERTICES_VERTEX_POSE_H_
#define MPTEB_VERTICES_VERTEX_POSE_H_

#include "Eigen/Core"
#include "ceres/autodiff_manifold.h"
#include "framework/geometry.h"
#include "framework/vertex.h"

namespace mpteb {

// Plus and Minus of SE(2) poses in (x, y, theta) coordinates: translation is
// Euclidean, the heading wraps to (-pi, pi].  Minus takes the shortest
// angular difference, so Minus(Plus(x, d), x) == d for |d_theta| < pi.
struct PoseManifoldFunctor {
  template <typename T>
  bool Plus(const T* x, const T* delta, T* x_plus_delta) const {
    x_plus_delta[0] = x[0] + delta[0];
    x_plus_delta[1] = x[1] + delta[1];
    x_plus_delta[2] = NormalizeAngle(x[2] + delta[2]);
    return true;
  }
  template <typename T>
  bool Minus(const T* y, const T* x, T* y_minus_x) const {
    y_minus_x[0] = y[0] - x[0];
    y_minus_x[1] = y[1] - x[1];
    y_minus_x[2] = NormalizeAngle(y[2] - x[2]);
    return true;
  }
};

using PoseManifold = ceres::AutoDiffManifold<PoseManifoldFunctor, 3, 3>;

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
