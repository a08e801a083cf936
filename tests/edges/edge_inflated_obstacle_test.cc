#include "edges/edge_inflated_obstacle.h"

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

struct Scene {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  Obstacle obstacle = Obstacle::Point(1.0, 0.0);
  RobotFootprint footprint = RobotFootprint::Point();
};

TEST(EdgeInflatedObstacle, ZeroBeyondTheInflationDistance) {
  Scene scene;
  EdgeInflatedObstacle edge(scene.pose, &scene.obstacle, &scene.footprint,
                            ObstacleParams());
  // 1 m and 0.61 m away: both terms vanish.
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  scene.pose->Set(0.39, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

TEST(EdgeInflatedObstacle, HandComputedBothTerms) {
  Scene scene;
  EdgeInflatedObstacle edge(scene.pose, &scene.obstacle, &scene.footprint,
                            ObstacleParams());
  // 0.58 m away: beyond 0.55, inside 0.6: e = {0, 0.6 - 0.58}.
  scene.pose->Set(0.42, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 0.02}, 1e-12));
  // 0.3 m away: e = {0.55 - 0.3, 0.6 - 0.3}.
  scene.pose->Set(0.7, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.25, 0.3}, 1e-12));
  // teb's weights {weight_obstacle, weight_inflation} = {50, 0.1}.
  edge.SetWeights({50.0, 0.1});
  EXPECT_NEAR(edge.Cost(), 0.5 * (50.0 * 0.0625 + 0.1 * 0.09), 1e-12);
  // A rectangle footprint turned by pi / 2 at (0.3, 0): its front is at
  // x = 0.5, 0.5 from the obstacle: e = {0.05, 0.1}.
  scene.footprint = testing::TestFootprints()[3].footprint;
  scene.pose->Set(0.3, 0.0, M_PI / 2);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.05, 0.1}, 1e-12));
}

TEST(EdgeInflatedObstacle, JacobianMatchesNumericForEveryFootprintAndObstacle) {
  unsigned seed = 90;
  for (const auto& f : testing::TestFootprints()) {
    for (const auto& o : testing::TestObstacles()) {
      Graph graph;
      VertexPose* pose = graph.AddVertex<VertexPose>();
      EdgeInflatedObstacle edge(pose, &o.obstacle, &f.footprint,
                                ObstacleParams());
      EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
          edge,
          [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
            testing::SamplePoseNearObstacles(v[0]->data(), rng);
          },
          [&](const EdgeBase& e) {
            const double* p = e.vertex(0)->data();
            if (f.footprint.Distance(p[0], p[1], p[2], o.obstacle) < 0.1) {
              return false;
            }
            return testing::StencilStaysInOneRegion(e, [&](const EdgeBase& x) {
              const double* q = x.vertex(0)->data();
              std::vector<int> regions = testing::FootprintFeatureRegions(
                  f.footprint, o.obstacle, q, 0.0);
              const double d =
                  f.footprint.Distance(q[0], q[1], q[2], o.obstacle);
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

TEST(EdgeInflatedObstacle, HandWrittenJacobiansEqualAutodiff) {
  // Point and circular footprints against point and circle obstacles take
  // the hand-written path (also a moving obstacle: the edge reads it at
  // time 0); the other pairs autodiff.  Random poses around the obstacle,
  // and on it (SafeNorm's quadratic branch).
  unsigned seed = 130;
  std::vector<testing::NamedObstacle> obstacles = testing::TestObstacles();
  Obstacle moving = Obstacle::Circle(1.0, 0.0, 0.3);
  moving.velocity = {-0.7, 0.4};
  obstacles.push_back({"moving circle", moving});
  for (const auto& f : testing::TestFootprints()) {
    for (const auto& o : obstacles) {
      Graph graph;
      VertexPose* pose = graph.AddVertex<VertexPose>();
      EdgeInflatedObstacle edge(pose, &o.obstacle, &f.footprint,
                                ObstacleParams());
      edge.SetWeights({50.0, 0.1});
      const bool analytic =
          (f.footprint.type == RobotFootprint::Type::kPoint ||
           f.footprint.type == RobotFootprint::Type::kCircular) &&
          (o.obstacle.type == Obstacle::Type::kPoint ||
           o.obstacle.type == Obstacle::Type::kCircle);
      EXPECT_EQ(edge.functor().AnalyticJacobianApplies(), analytic)
          << f.name << " vs " << o.name;
      if (!analytic) continue;
      EXPECT_TRUE(testing::AnalyticJacobianEqualsAutodiffAtRandomPoints(
          edge,
          [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
            testing::SamplePoseNearObstacles(v[0]->data(), rng);
          },
          200, ++seed))
          << f.name << " vs " << o.name;
      for (double offset : {0.0, 1e-12, -3e-10}) {
        pose->Set(1.0 + offset, offset, -0.4);
        EXPECT_TRUE(testing::AnalyticJacobianEqualsAutodiff(edge))
            << f.name << " vs " << o.name << " offset " << offset;
      }
    }
  }
}

TEST(EdgeInflatedObstacle, FiniteAtDegenerateInputs) {
  Scene scene;
  const Obstacle dot = Obstacle::Segment(1.0, 0.0, 1.0, 0.0);
  for (const auto& f : testing::TestFootprints()) {
    scene.footprint = f.footprint;
    EdgeInflatedObstacle on_point(scene.pose, &scene.obstacle, &scene.footprint,
                                  ObstacleParams());
    EdgeInflatedObstacle on_dot(scene.pose, &dot, &scene.footprint,
                                ObstacleParams());
    scene.pose->Set(1.0, 0.0, 0.0);
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(on_point)) << f.name;
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(on_dot)) << f.name;
    // Overlap: the clearance is 0 (polygon) or minus the penetration
    // (circles: -0.2 for r = 0.2, -0.15 for the two circles' front one),
    // and both hinges are above their bound by that much.
    const double d = f.footprint.Distance(1.0, 0.0, 0.0, scene.obstacle);
    EXPECT_LE(d, 1e-9) << f.name;
    EXPECT_TRUE(testing::ErrorNear(on_point, {kHardKink - d, kSoftKink - d},
                                   1e-9))
        << f.name;
  }
}

TEST(EdgeInflatedObstacle, LinearizeSkipsOnlyAtRest) {
  unsigned seed = 180;
  for (const auto& f : testing::TestFootprints()) {
    for (const auto& o : testing::TestObstacles()) {
      Graph graph;
      VertexPose* pose = graph.AddVertex<VertexPose>();
      EdgeInflatedObstacle edge(pose, &o.obstacle, &f.footprint,
                                ObstacleParams());
      EXPECT_TRUE(testing::HingeSkipIsExact(
          edge,
          [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
            testing::SamplePoseNearObstacles(v[0]->data(), rng);
          },
          100, ++seed))
          << f.name << " vs " << o.name;
    }
  }
}

}  // namespace
}  // namespace mpteb
