#include "edges/edge_personal_space.h"

#include <cmath>

#include "glog/logging.h"

namespace mpteb {

EdgePersonalSpace::EdgePersonalSpace(VertexPose* pose, VertexHuman* person,
                                     const PersonalSpaceParams& params)
    : Edge(PersonalSpaceCost{params}, pose, person) {
  for (double sigma :
       {params.sigma_front, params.sigma_rear, params.sigma_side}) {
    CHECK(std::isfinite(sigma) && sigma > 0.0) << "sigma " << sigma;
  }
  CHECK(std::isfinite(params.heading)) << "heading " << params.heading;
}

double PersonalSpaceHeading(const Eigen::Vector2d& person,
                            const Eigen::Vector2d& person_velocity,
                            const Eigen::Vector2d& robot, double min_speed) {
  if (person_velocity.norm() > min_speed) {
    return std::atan2(person_velocity.y(), person_velocity.x());
  }
  const Eigen::Vector2d to_robot = robot - person;
  // Robot on the person: atan2(0, 0) = 0, any heading would do.
  return std::atan2(to_robot.y(), to_robot.x());
}

}  // namespace mpteb
