#include "edges/edge_predicted_human.h"

#include <cmath>

#include "glog/logging.h"

namespace mpteb {
namespace {

PredictedHumanCost MakeCost(const RobotFootprint* footprint,
                            const PredictedHumanParams& params) {
  CHECK(footprint != nullptr);
  CHECK(std::isfinite(params.min_human_dist)) << params.min_human_dist;
  CHECK(std::isfinite(params.human_inflation_dist))
      << params.human_inflation_dist;
  CHECK(std::isfinite(params.penalty_epsilon) && params.penalty_epsilon >= 0.0)
      << "penalty_epsilon " << params.penalty_epsilon;
  CHECK(std::isfinite(params.person_radius) && params.person_radius >= 0.0)
      << "person_radius " << params.person_radius;
  CHECK(std::isfinite(params.sample_weight) && params.sample_weight >= 0.0)
      << "sample_weight " << params.sample_weight;
  // Obstacle::Circle wants a positive radius; a zero-radius person is a
  // point.
  return PredictedHumanCost{
      footprint,
      params.person_radius > 0.0
          ? Obstacle::Circle(0.0, 0.0, params.person_radius)
          : Obstacle::Point(0.0, 0.0),
      params};
}

}  // namespace

EdgePredictedHuman::EdgePredictedHuman(VertexPose* pose, VertexHuman* human,
                                       const RobotFootprint* footprint,
                                       const PredictedHumanParams& params)
    : Edge(MakeCost(footprint, params), pose, human) {}

}  // namespace mpteb
