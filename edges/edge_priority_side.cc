#include "edges/edge_priority_side.h"

#include <cmath>

#include "glog/logging.h"

namespace mpteb {
namespace {

void CheckParams(const PrioritySideParams& params) {
  CHECK(params.side == 1 || params.side == -1) << "side " << params.side;
  CHECK(std::isfinite(params.margin) && params.margin > 0.0)
      << "margin " << params.margin;
  CHECK(std::isfinite(params.range) && params.range > 0.0)
      << "range " << params.range;
  CHECK(params.oncoming_angle_deg >= 0.0 && params.oncoming_angle_deg <= 180.0)
      << "oncoming_angle_deg " << params.oncoming_angle_deg;
  CHECK(std::isfinite(params.min_person_speed) &&
        params.min_person_speed >= 0.0)
      << "min_person_speed " << params.min_person_speed;
  CHECK(!std::isinf(params.frame_heading))
      << "frame_heading " << params.frame_heading;
}

}  // namespace

EdgePrioritySide::EdgePrioritySide(VertexPose* pose, VertexHuman* person,
                                   const PrioritySideParams& params)
    : Edge(PrioritySideCost{static_cast<double>(params.side), params.margin,
                            params.frame_heading},
           pose, person) {
  CheckParams(params);
}

bool PriorityApplies(const Eigen::Vector3d& robot_pose,
                     const Eigen::Vector2d& robot_velocity_world,
                     const Eigen::Vector2d& person,
                     const Eigen::Vector2d& person_velocity,
                     const PrioritySideParams& params) {
  CheckParams(params);
  const Eigen::Vector2d heading(std::cos(robot_pose.z()),
                                std::sin(robot_pose.z()));
  // Each test is written so that a NaN fails it.
  if (!params.while_reversing &&
      !(robot_velocity_world.dot(heading) >= -params.min_person_speed)) {
    return false;
  }
  const double longitudinal = (person - robot_pose.head<2>()).dot(heading);
  if (!(longitudinal > 0.0 && longitudinal <= params.range)) return false;
  const double speed = person_velocity.norm();
  if (!(speed > params.min_person_speed)) return false;
  const double cos_angle = person_velocity.dot(heading) / speed;
  const double threshold = std::cos(params.oncoming_angle_deg * M_PI / 180.0);
  return cos_angle < -threshold;
}

}  // namespace mpteb
