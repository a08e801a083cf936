#include "edges/edge_segment_obstacle.h"

#include <cmath>
#include <random>

#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"

namespace mpteb {
namespace {

TEST(EdgeSegmentObstacle, ZeroWhenTheInterpolatedPoseIsClear) {
  // Poses at (0, 1) and (2, 1); the middle (1, 1) is 1 m from (1, 0).
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(0.0, 1.0, 0.0);
  VertexPose* b = graph.AddVertex<VertexPose>(2.0, 1.0, 0.0);
  const Obstacle obstacle = Obstacle::Point(1.0, 0.0);
  const RobotFootprint footprint = RobotFootprint::Point();
  EdgeSegmentObstacle edge(a, b, &obstacle, &footprint, 0.5,
                           ObstacleParams());
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

TEST(EdgeSegmentObstacle, SeesAnObstacleBetweenClearPoses) {
  // Both poses are 1.02 m from the obstacle (clear for a pose edge), but the
  // segment passes it at 0.2 m: e = (0.55 - 0.2, 0.6 - 0.2).
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(0.0, 0.2, 0.0);
  VertexPose* b = graph.AddVertex<VertexPose>(2.0, 0.2, 0.0);
  const Obstacle obstacle = Obstacle::Point(1.0, 0.0);
  const RobotFootprint footprint = RobotFootprint::Point();
  EdgeSegmentObstacle edge(a, b, &obstacle, &footprint, 0.5,
                           ObstacleParams());
  EXPECT_TRUE(testing::ErrorNear(edge, {0.35, 0.4}, 1e-12));
  // A circular footprint of 0.1 m at s = 0.25, i.e. at (0.5, 0.2):
  // clearance sqrt(0.25 + 0.04) - 0.1.
  const RobotFootprint circle = RobotFootprint::Circular(0.1);
  EdgeSegmentObstacle quarter(a, b, &obstacle, &circle, 0.25,
                              ObstacleParams());
  const double d = std::sqrt(0.29) - 0.1;
  EXPECT_TRUE(testing::ErrorNear(quarter, {0.55 - d, 0.6 - d}, 1e-12));
}

TEST(EdgeSegmentObstacle, PushesBothPosesSideways) {
  // Obstacle below the middle of the segment: the gradient of the cost
  // moves both poses up (away), equally, and not along the segment.
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(0.0, 0.2, 0.0);
  VertexPose* b = graph.AddVertex<VertexPose>(2.0, 0.2, 0.0);
  const Obstacle obstacle = Obstacle::Point(1.0, 0.0);
  const RobotFootprint footprint = RobotFootprint::Point();
  EdgeSegmentObstacle edge(a, b, &obstacle, &footprint, 0.5,
                           ObstacleParams());
  const std::unique_ptr<ceres::CostFunction> cost = edge.MakeErrorFunction();
  double residuals[2];
  double ja[6], jb[6];
  double* jacobians[2] = {ja, jb};
  const double* parameters[2] = {a->data(), b->data()};
  ASSERT_TRUE(cost->Evaluate(parameters, residuals, jacobians));
  // d(e_0)/dy (row 0, column 1) is negative: moving up lowers the penalty.
  EXPECT_LT(ja[1], 0.0);
  EXPECT_NEAR(ja[1], jb[1], 1e-12);
  EXPECT_NEAR(ja[0], -jb[0], 1e-12);  // no net push along the segment
}

TEST(EdgeSegmentObstacle, JacobianMatchesNumeric) {
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>();
  VertexPose* b = graph.AddVertex<VertexPose>();
  const Obstacle obstacle = Obstacle::Circle(0.0, 0.0, 0.3);
  const RobotFootprint footprint = RobotFootprint::Circular(0.2);
  EdgeSegmentObstacle edge(a, b, &obstacle, &footprint, 0.4,
                           ObstacleParams());
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        std::uniform_real_distribution<double> xy(-1.5, 1.5), th(-2.5, 2.5);
        for (VertexBase* p : v) {
          p->data()[0] = xy(*rng);
          p->data()[1] = xy(*rng);
          p->data()[2] = th(*rng);
        }
      },
      [&](const EdgeBase& e) {
        // Away from the two hinge kinks (clearance 0.55 and 0.6), from the
        // overlap clamp at 0 and from the heading wrap between the poses.
        const double* p = e.vertex(0)->data();
        const double* q = e.vertex(1)->data();
        const double x = 0.6 * p[0] + 0.4 * q[0];
        const double y = 0.6 * p[1] + 0.4 * q[1];
        const double d = std::hypot(x, y) - 0.5;
        const double turn = std::remainder(q[2] - p[2], 2 * M_PI);
        return std::abs(d - 0.55) > 0.1 && std::abs(d - 0.6) > 0.1 &&
               d > 0.1 && std::abs(std::abs(turn) - M_PI) > 0.2;
      },
      100, 5));
}

TEST(EdgeSegmentObstacle, FiniteAtDegenerateInputs) {
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(1.0, 0.0, 0.0);
  VertexPose* b = graph.AddVertex<VertexPose>(1.0, 0.0, 0.0);
  const Obstacle point = Obstacle::Point(1.0, 0.0);
  const RobotFootprint footprint = RobotFootprint::Point();
  // Coincident poses exactly on the obstacle.
  EdgeSegmentObstacle edge(a, b, &point, &footprint, 0.5, ObstacleParams());
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorNear(edge, {0.55, 0.6}, 1e-6));
}

TEST(EdgeSegmentObstacle, LinearizeSkipsOnlyAtRest) {
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>();
  VertexPose* b = graph.AddVertex<VertexPose>();
  const Obstacle obstacle = Obstacle::Circle(0.0, 0.0, 0.3);
  const RobotFootprint footprint = RobotFootprint::Circular(0.2);
  EdgeSegmentObstacle edge(a, b, &obstacle, &footprint, 0.4, ObstacleParams());
  EXPECT_TRUE(testing::HingeSkipIsExact(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        std::uniform_real_distribution<double> xy(-1.5, 1.5), th(-2.5, 2.5);
        for (VertexBase* p : v) {
          p->data()[0] = xy(*rng);
          p->data()[1] = xy(*rng);
          p->data()[2] = th(*rng);
        }
      },
      200, 65));
}

}  // namespace
}  // namespace mpteb
