#include "edges/edge_shortest_path.h"

#include <cmath>

#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"

namespace mpteb {
namespace {

TEST(EdgeShortestPath, ZeroForCoincidentPositions) {
  // The heading does not count: only the translation is a path length.
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(1.0, 2.0, 0.0);
  VertexPose* b = graph.AddVertex<VertexPose>(1.0, 2.0, 2.0);
  EdgeShortestPath edge(a, b);
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

TEST(EdgeShortestPath, HandComputedLength) {
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(1.0, 1.0, 0.3);
  VertexPose* b = graph.AddVertex<VertexPose>(4.0, 5.0, -0.3);
  EdgeShortestPath edge(a, b);
  EXPECT_TRUE(testing::ErrorNear(edge, {3.0, 4.0}, 0.0));
  // The cost is teb's: w/2 * distance^2 = 0.5 * 0.5 * 5^2.
  edge.SetWeight(0.5);
  EXPECT_DOUBLE_EQ(edge.Cost(), 0.5 * 0.5 * 25.0);
}

TEST(EdgeShortestPath, JacobianMatchesNumeric) {
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>();
  VertexPose* b = graph.AddVertex<VertexPose>();
  EdgeShortestPath edge(a, b);
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SampleAll(v, rng);
      },
      // Linear: smooth everywhere.
      nullptr, 100, 11));
}

TEST(EdgeShortestPath, FiniteForCoincidentPoses) {
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  VertexPose* b = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  EdgeShortestPath edge(a, b);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

}  // namespace
}  // namespace mpteb
