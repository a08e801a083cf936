#include "edges/edge_time_optimal.h"

#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"

namespace mpteb {
namespace {

TEST(EdgeTimeOptimal, ErrorIsTheInterval) {
  Graph graph;
  VertexTimeDiff* dt = graph.AddVertex<VertexTimeDiff>(0.3);
  EdgeTimeOptimal edge(dt);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.3}, 0.0));
  // Weighted cost: 1/2 * w * dT^2.
  edge.SetWeight(2.0);
  EXPECT_DOUBLE_EQ(edge.Cost(), 0.5 * 2.0 * 0.09);
}

TEST(EdgeTimeOptimal, NeverZeroForAPositiveInterval) {
  // The constraint "dT as small as possible" is never satisfied exactly: the
  // smallest error is the lower bound itself.
  Graph graph;
  VertexTimeDiff* dt = graph.AddVertex<VertexTimeDiff>(0.02, 0.02);
  EdgeTimeOptimal edge(dt);
  EXPECT_TRUE(testing::ErrorNear(edge, {dt->min_dt()}, 0.0));
  EXPECT_FALSE(testing::ErrorIsZero(edge));
}

TEST(EdgeTimeOptimal, JacobianMatchesNumeric) {
  Graph graph;
  VertexTimeDiff* dt = graph.AddVertex<VertexTimeDiff>(0.3);
  EdgeTimeOptimal edge(dt);
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SampleTimeDiff(v[0], rng);
      },
      nullptr, 100, 7));
}

TEST(EdgeTimeOptimal, FiniteAtTheBound) {
  Graph graph;
  VertexTimeDiff* dt = graph.AddVertex<VertexTimeDiff>(0.01, 0.01);
  EdgeTimeOptimal edge(dt);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

}  // namespace
}  // namespace mpteb
