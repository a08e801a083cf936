#include "edges/edge_human_like.h"

#include <cmath>

#include "glog/logging.h"

namespace mpteb {

EdgeHumanLike::EdgeHumanLike(VertexPose* pose, VertexHuman* prediction,
                             const HumanLikeParams& params)
    : Edge(HumanLikeCost{params}, pose, prediction) {
  CHECK(std::isfinite(params.tolerance) && params.tolerance >= 0.0)
      << "tolerance " << params.tolerance;
}

}  // namespace mpteb
