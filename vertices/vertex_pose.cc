#include "vertices/vertex_pose.h"

namespace mpteb {

bool PoseManifold::Plus(const double* x, const double* delta,
                        double* x_plus_delta) const {
  x_plus_delta[0] = x[0] + delta[0];
  x_plus_delta[1] = x[1] + delta[1];
  x_plus_delta[2] = NormalizeAngle(x[2] + delta[2]);
  return true;
}

bool PoseManifold::Minus(const double* y, const double* x,
                         double* y_minus_x) const {
  y_minus_x[0] = y[0] - x[0];
  y_minus_x[1] = y[1] - x[1];
  y_minus_x[2] = NormalizeAngle(y[2] - x[2]);
  return true;
}

bool PoseManifold::MinusJacobian(const double* /*x*/,
                                 double* jacobian) const {
  for (int i = 0; i < 9; ++i) jacobian[i] = i % 4 == 0 ? 1.0 : 0.0;
  return true;
}

ceres::Manifold* VertexPose::manifold() const {
  // Never destroyed: Ceres problems built in any thread may still point at it
  // during static destruction.
  static PoseManifold* const manifold = new PoseManifold();
  return manifold;
}

void VertexPose::Set(double x, double y, double theta) {
  estimate_ = {x, y, NormalizeAngle(theta)};
}

}  // namespace mpteb
