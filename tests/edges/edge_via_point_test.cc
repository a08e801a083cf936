#include "edges/edge_via_point.h"

#include <random>
#include <vector>

#include "Eigen/Core"
#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"

namespace mpteb {
namespace {

TEST(EdgeViaPoint, ZeroOnTheViaPointWhateverTheHeading) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(2.0, -1.0, 2.5);
  EdgeViaPoint edge(pose, Eigen::Vector2d(2.0, -1.0));
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

TEST(EdgeViaPoint, HandComputedDisplacementAndTebCost) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(4.0, 5.0, 0.0);
  EdgeViaPoint edge(pose, Eigen::Vector2d(1.0, 1.0));
  EXPECT_TRUE(testing::ErrorNear(edge, {3.0, 4.0}, 0.0));
  // teb's error is the distance 5; the cost w/2 * 5^2 is the same.
  edge.SetWeight(2.0);
  EXPECT_DOUBLE_EQ(edge.Cost(), 0.5 * 2.0 * 25.0);
}

TEST(EdgeViaPoint, JacobianMatchesNumeric) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>();
  EdgeViaPoint edge(pose, Eigen::Vector2d(0.5, -0.5));
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SampleAll(v, rng);
      },
      nullptr,  // linear in the pose: smooth everywhere
      100, 61));
}

TEST(EdgeViaPoint, FiniteOnTheViaPoint) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.5, -0.5, 0.0);
  EdgeViaPoint edge(pose, Eigen::Vector2d(0.5, -0.5));
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

}  // namespace
}  // namespace mpteb
