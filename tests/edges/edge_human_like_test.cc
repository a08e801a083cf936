#include "edges/edge_human_like.h"

#include <cmath>
#include <random>
#include <vector>

#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

// The robot agent's id in the prediction; any id will do for the edge.
constexpr int kRobotAgent = 7;

TEST(EdgeHumanLike, ZeroInsideTheTolerance) {
  Graph graph;
  VertexHuman* prediction =
      graph.AddVertex<VertexHuman>(1.0, 2.0, kRobotAgent, 1.5);
  VertexPose* pose = graph.AddVertex<VertexPose>(1.0, 2.0, 0.7);
  EdgeHumanLike edge(pose, prediction, HumanLikeParams());
  // On the prediction, 0.22 m and 0.3 m (the circle itself) away.
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  pose->Set(1.1, 2.2, -3.0);
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  // (2.0 - 1.7 rounds to 0.3 + 4e-17, hence the tolerance.)
  pose->Set(1.0, 1.7, 0.0);
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-15));
  // Just outside: no longer zero.
  pose->Set(1.0, 1.69, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, -0.01}, 1e-12));
}

TEST(EdgeHumanLike, HandComputedOutsideTheTolerance) {
  Graph graph;
  VertexHuman* prediction = graph.AddVertex<VertexHuman>(0.0, 0.0, 0, 2.0);
  // d = (0.6, 0.8), |d| = 1: e = (1 - 0.3 / 1) d = 0.7 d = (0.42, 0.56),
  // |e| = 0.7 = |d| - tol.  The heading does not matter.
  VertexPose* pose = graph.AddVertex<VertexPose>(0.6, 0.8, 2.0);
  EdgeHumanLike edge(pose, prediction, HumanLikeParams());
  EXPECT_TRUE(testing::ErrorNear(edge, {0.42, 0.56}, 1e-12));
  // Cost w/2 |e|^2 with w = 2: 0.49.
  edge.SetWeight(2.0);
  EXPECT_NEAR(edge.Cost(), 0.49, 1e-12);
  // The prediction moved instead of the pose: d = (-2, 0), |d| = 2,
  // e = 0.85 d = (-1.7, 0).
  prediction->set_estimate({2.6, 0.8});
  EXPECT_TRUE(testing::ErrorNear(edge, {-1.7, 0.0}, 1e-12));
}

TEST(EdgeHumanLike, ZeroToleranceIsThePlainAttraction) {
  Graph graph;
  VertexHuman* prediction = graph.AddVertex<VertexHuman>(1.0, -1.0, 0, 0.5);
  VertexPose* pose = graph.AddVertex<VertexPose>(1.5, 1.0, 0.0);
  HumanLikeParams params;
  params.tolerance = 0.0;
  EdgeHumanLike edge(pose, prediction, params);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.5, 2.0}, 0.0));
  pose->Set(1.0, -1.0, 0.0);
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

TEST(EdgeHumanLike, JacobianMatchesNumeric) {
  for (double tolerance : {0.0, 0.3, 1.0}) {
    Graph graph;
    VertexHuman* prediction = graph.AddVertex<VertexHuman>();
    VertexPose* pose = graph.AddVertex<VertexPose>();
    HumanLikeParams params;
    params.tolerance = tolerance;
    EdgeHumanLike edge(pose, prediction, params);
    EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
        edge,
        [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
          testing::SamplePose(v[0], rng, 1.5);
          testing::SampleHuman(v[1], rng, 0.5);
        },
        [tolerance](const EdgeBase& e) {
          return testing::StencilStaysInOneRegion(e, [&](const EdgeBase& x) {
            const double* p = x.vertex(0)->data();
            const double* h = x.vertex(1)->data();
            return std::vector<int>{
                testing::Side(std::hypot(p[0] - h[0], p[1] - h[1]), tolerance)};
          });
        },
        100, 301 + static_cast<unsigned>(10 * tolerance)))
        << "tolerance " << tolerance;
  }
}

TEST(EdgeHumanLike, FiniteAtDegenerateInputs) {
  Graph graph;
  VertexHuman* prediction = graph.AddVertex<VertexHuman>(0.5, 0.5, 0, 1.0);
  VertexPose* pose = graph.AddVertex<VertexPose>(0.5, 0.5, M_PI);
  EdgeHumanLike edge(pose, prediction, HumanLikeParams());
  // On the prediction, heading at +pi and -pi.
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  pose->set_estimate({0.5, 0.5, -M_PI});
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  // Exactly on the tolerance circle.
  pose->set_estimate({0.8, 0.5, M_PI});
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-15));
  // The heading is free: +pi and -pi give the same error.
  pose->set_estimate({2.0, 0.5, M_PI});
  const std::vector<double> at_plus_pi = edge.ComputeError();
  pose->set_estimate({2.0, 0.5, -M_PI});
  EXPECT_EQ(edge.ComputeError(), at_plus_pi);
}

TEST(EdgeHumanLike, NegativeToleranceIsAProgrammerError) {
  Graph graph;
  VertexHuman* prediction = graph.AddVertex<VertexHuman>();
  VertexPose* pose = graph.AddVertex<VertexPose>();
  HumanLikeParams params;
  params.tolerance = -0.1;
  EXPECT_DEATH(EdgeHumanLike(pose, prediction, params), "tolerance");
}

}  // namespace
}  // namespace mpteb
