#include "edges/edge_dynamic_obstacle.h"

#include <cmath>
#include <random>
#include <vector>

#include "edges/robot_footprint.h"
#include "framework/graph.h"
#include "framework/obstacles.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

// The hinges' kinks with the defaults: 0.5 + 0.05 and 0.6.
constexpr double kHardKink = 0.55;
constexpr double kSoftKink = 0.6;

// A person starting 2 m ahead of the robot and walking towards it at
// 0.5 m/s: at (2 - 0.5 t, 0).
Obstacle Walker() {
  Obstacle o = Obstacle::Point(2.0, 0.0);
  o.velocity = Eigen::Vector2d(-0.5, 0.0);
  return o;
}

TEST(EdgeDynamicObstacle, ZeroWhileThePredictionIsFarAway) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  const Obstacle walker = Walker();
  const RobotFootprint footprint = RobotFootprint::Point();
  // At t = 0 and t = 2.8 the walker is 2 m and 0.6 m away.
  EdgeDynamicObstacle now(pose, &walker, &footprint, 0.0,
                          DynamicObstacleParams());
  EdgeDynamicObstacle later(pose, &walker, &footprint, 2.8,
                            DynamicObstacleParams());
  EXPECT_TRUE(testing::ErrorIsZero(now));
  EXPECT_TRUE(testing::ErrorNear(later, {0.0, 0.0}, 1e-12));
}

TEST(EdgeDynamicObstacle, HandComputedAtThePredictedPosition) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  const Obstacle walker = Walker();
  const RobotFootprint footprint = RobotFootprint::Point();
  // At t = 3.5 the walker is at (0.25, 0): clearance 0.25,
  // e = {0.55 - 0.25, 0.6 - 0.25}.
  EdgeDynamicObstacle edge(pose, &walker, &footprint, 3.5,
                           DynamicObstacleParams());
  EXPECT_TRUE(testing::ErrorNear(edge, {0.3, 0.35}, 1e-12));
  // The same pose against where the walker is now: no penalty.  The time
  // is what makes the difference.
  EdgeDynamicObstacle now(pose, &walker, &footprint, 0.0,
                          DynamicObstacleParams());
  EXPECT_TRUE(testing::ErrorIsZero(now));
  // At t = 4 the walker stands on the robot: clearance ~0 (SafeNorm), the
  // largest values.
  EdgeDynamicObstacle on(pose, &walker, &footprint, 4.0,
                         DynamicObstacleParams());
  EXPECT_TRUE(testing::ErrorNear(on, {kHardKink, kSoftKink}, 1e-9));
  // A circular robot r = 0.2 at t = 3 (walker at (0.5, 0)): clearance 0.3.
  const RobotFootprint circle = RobotFootprint::Circular(0.2);
  EdgeDynamicObstacle round(pose, &walker, &circle, 3.0,
                            DynamicObstacleParams());
  EXPECT_TRUE(testing::ErrorNear(round, {0.25, 0.3}, 1e-12));
}

TEST(EdgeDynamicObstacle, PushesAwayFromThePrediction) {
  // Eq. 6 of the paper read as printed would reward closing in on the
  // predicted position; the hinge must do the opposite: moving the robot
  // away from where the walker will be lowers the cost.
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  const Obstacle walker = Walker();
  const RobotFootprint footprint = RobotFootprint::Circular(0.2);
  EdgeDynamicObstacle edge(pose, &walker, &footprint, 3.0,
                           DynamicObstacleParams());
  const double close = edge.Cost();
  EXPECT_GT(close, 0.0);
  pose->Set(0.0, 0.2, 0.0);  // sideways, away from (0.5, 0)
  EXPECT_LT(edge.Cost(), close);
  pose->Set(0.2, 0.0, 0.0);  // towards it
  EXPECT_GT(edge.Cost(), close);
}

TEST(EdgeDynamicObstacle, JacobianMatchesNumericForEveryFootprintAndObstacle) {
  unsigned seed = 110;
  for (const auto& f : testing::TestFootprints()) {
    for (auto o : testing::TestObstacles()) {
      // Each test obstacle moving at (-0.5, 0.25) m/s and started so that
      // at t = 2 it is where the static tests have it.
      o.obstacle.velocity = Eigen::Vector2d(-0.5, 0.25);
      for (Eigen::Vector2d& p : o.obstacle.points) {
        p -= 2.0 * o.obstacle.velocity;
      }
      const double time = 2.0;
      Graph graph;
      VertexPose* pose = graph.AddVertex<VertexPose>();
      EdgeDynamicObstacle edge(pose, &o.obstacle, &f.footprint, time,
                               DynamicObstacleParams());
      EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
          edge,
          [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
            testing::SamplePoseNearObstacles(v[0]->data(), rng);
          },
          [&](const EdgeBase& e) {
            const double* p = e.vertex(0)->data();
            if (f.footprint.Distance(p[0], p[1], p[2], o.obstacle, time) <
                0.1) {
              return false;
            }
            return testing::StencilStaysInOneRegion(e, [&](const EdgeBase& x) {
              const double* q = x.vertex(0)->data();
              std::vector<int> regions = testing::FootprintFeatureRegions(
                  f.footprint, o.obstacle, q, time);
              const double d =
                  f.footprint.Distance(q[0], q[1], q[2], o.obstacle, time);
              regions.push_back(testing::Side(d, kHardKink));
              regions.push_back(testing::Side(d, kSoftKink));
              return regions;
            });
          },
          100, ++seed))
          << f.name << " vs " << o.name;
    }
  }
}

TEST(EdgeDynamicObstacle, FiniteAtDegenerateInputs) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  const Obstacle walker = Walker();
  Obstacle dot = Obstacle::Segment(2.0, 0.0, 2.0, 0.0);
  dot.velocity = walker.velocity;
  for (const auto& f : testing::TestFootprints()) {
    // At t = 4 both are exactly on the robot's origin.
    EdgeDynamicObstacle on_point(pose, &walker, &f.footprint, 4.0,
                                 DynamicObstacleParams());
    EdgeDynamicObstacle on_dot(pose, &dot, &f.footprint, 4.0,
                               DynamicObstacleParams());
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(on_point)) << f.name;
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(on_dot)) << f.name;
  }
}

TEST(EdgeDynamicObstacle, NegativeTimeIsAProgrammerError) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>();
  const Obstacle walker = Walker();
  const RobotFootprint footprint = RobotFootprint::Point();
  EXPECT_DEATH(EdgeDynamicObstacle(pose, &walker, &footprint, -1.0,
                                   DynamicObstacleParams()),
               "time");
}

TEST(EdgeDynamicObstacle, LinearizeSkipsOnlyAtRest) {
  unsigned seed = 190;
  for (const auto& f : testing::TestFootprints()) {
    for (auto o : testing::TestObstacles()) {
      o.obstacle.velocity = Eigen::Vector2d(-0.5, 0.25);
      for (Eigen::Vector2d& p : o.obstacle.points) {
        p -= 2.0 * o.obstacle.velocity;
      }
      Graph graph;
      VertexPose* pose = graph.AddVertex<VertexPose>();
      EdgeDynamicObstacle edge(pose, &o.obstacle, &f.footprint, 2.0,
                               DynamicObstacleParams());
      EXPECT_TRUE(testing::HingeSkipIsExact(
          edge,
          [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
            // Wider than SamplePoseNearObstacles: the dynamic inflation
            // distance (0.6) is the minimum distance's (0.5) plus 0.1, so
            // that sampler's points are mostly inside it.
            std::uniform_real_distribution<double> x(-1.0, 2.5), y(-1.5, 1.5);
            testing::SamplePose(v[0], rng);
            v[0]->data()[0] = x(*rng);
            v[0]->data()[1] = y(*rng);
          },
          100, ++seed))
          << f.name << " vs " << o.name;
    }
  }
}

}  // namespace
}  // namespace mpteb
