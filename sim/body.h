#ifndef MPTEB_SIM_BODY_H_
#define MPTEB_SIM_BODY_H_

#include <cmath>

#include "Eigen/Core"

namespace mpteb {
namespace sim {

// What the sensors see of a person: a vertical cylinder.
struct Body {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double radius = 0.3;
  double height = 1.75;
  int id = 0;  // the person's id, for ground-truth association
};

// A planar pose (x, y, yaw) composed as world_from_a * a_from_b.
inline Eigen::Vector3d ComposePose(const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b) {
  const double c = std::cos(a.z());
  const double s = std::sin(a.z());
  return Eigen::Vector3d(a.x() + c * b.x() - s * b.y(),
                         a.y() + s * b.x() + c * b.y(), a.z() + b.z());
}

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_BODY_H_
