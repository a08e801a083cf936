#include "vertices/vertex_pose.h"

namespace mpteb {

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
