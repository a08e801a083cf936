#include "edges/edge_obstacle.h"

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

// The hinge's kink with the defaults: min_obstacle_dist + eps.
constexpr double kKink = 0.55;

TEST(EdgeObstacle, ZeroBeyondTheMinimumDistance) {
  // A point robot 1 m from a point obstacle: 1 >= 0.5 + 0.05.
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  const Obstacle obstacle = Obstacle::Point(1.0, 0.0);
  const RobotFootprint footprint = RobotFootprint::Point();
  EdgeObstacle edge(pose, &obstacle, &footprint, ObstacleParams());
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  // Just outside the margin: 0.56.
  pose->Set(0.44, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

TEST(EdgeObstacle, HandComputedPenalty) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.7, 0.0, 0.0);
  const Obstacle obstacle = Obstacle::Point(1.0, 0.0);
  const RobotFootprint point = RobotFootprint::Point();
  // Point robot 0.3 m away: e = 0.55 - 0.3.
  EdgeObstacle edge(pose, &obstacle, &point, ObstacleParams());
  EXPECT_TRUE(testing::ErrorNear(edge, {0.25}, 1e-12));
  // Circular robot r = 0.2 at 0.6 m: clearance 0.4, e = 0.55 - 0.4.
  const RobotFootprint circle = RobotFootprint::Circular(0.2);
  EdgeObstacle circular(pose, &obstacle, &circle, ObstacleParams());
  pose->Set(0.4, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(circular, {0.15}, 1e-12));
  // Overlapping 0.1 m deep: clearance -0.1, e = 0.55 + 0.1.
  pose->Set(0.9, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(circular, {0.65}, 1e-12));
  // Other parameters: min 0.2, eps 0.1: 0.3 - 0.1 (clearance 0.1).
  ObstacleParams params;
  params.min_obstacle_dist = 0.2;
  params.penalty_epsilon = 0.1;
  EdgeObstacle tight(pose, &obstacle, &point, params);
  EXPECT_TRUE(testing::ErrorNear(tight, {0.2}, 1e-12));
}

TEST(EdgeObstacle, HoldsTheObstacleByPointer) {
  // The edge reads the caller's obstacle: moving it moves the penalty.
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  Obstacle obstacle = Obstacle::Point(1.0, 0.0);
  const RobotFootprint footprint = RobotFootprint::Point();
  EdgeObstacle edge(pose, &obstacle, &footprint, ObstacleParams());
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  obstacle.points[0] = Eigen::Vector2d(0.3, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.25}, 1e-12));
}

// Away from the hinge's kink and from contact (the clamp at 0, and the
// distance's cones), with the closest pair of features unchanged across the
// numeric differences' reach.
bool ObstacleIsSmooth(const EdgeBase& edge, const RobotFootprint& footprint,
                      const Obstacle& obstacle,
                      const std::vector<double>& kinks, double time = 0.0) {
  const double* pose = edge.vertex(0)->data();
  if (footprint.Distance(pose[0], pose[1], pose[2], obstacle, time) < 0.1) {
    return false;
  }
  return testing::StencilStaysInOneRegion(edge, [&](const EdgeBase& e) {
    const double* p = e.vertex(0)->data();
    std::vector<int> regions =
        testing::FootprintFeatureRegions(footprint, obstacle, p, time);
    const double d = footprint.Distance(p[0], p[1], p[2], obstacle, time);
    for (double k : kinks) regions.push_back(testing::Side(d, k));
    return regions;
  });
}

TEST(EdgeObstacle, JacobianMatchesNumericForEveryFootprintAndObstacle) {
  unsigned seed = 70;
  for (const auto& f : testing::TestFootprints()) {
    for (const auto& o : testing::TestObstacles()) {
      Graph graph;
      VertexPose* pose = graph.AddVertex<VertexPose>();
      EdgeObstacle edge(pose, &o.obstacle, &f.footprint, ObstacleParams());
      EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
          edge,
          [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
            testing::SamplePoseNearObstacles(v[0]->data(), rng);
          },
          [&](const EdgeBase& e) {
            return ObstacleIsSmooth(e, f.footprint, o.obstacle, {kKink});
          },
          100, ++seed))
          << f.name << " vs " << o.name;
    }
  }
}

TEST(EdgeObstacle, FiniteAtDegenerateInputs) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(1.0, 0.0, 0.0);
  const Obstacle point = Obstacle::Point(1.0, 0.0);
  const Obstacle dot = Obstacle::Segment(1.0, 0.0, 1.0, 0.0);
  for (const auto& f : testing::TestFootprints()) {
    // Exactly on a point obstacle and on a zero-length segment.
    EdgeObstacle on_point(pose, &point, &f.footprint, ObstacleParams());
    EdgeObstacle on_dot(pose, &dot, &f.footprint, ObstacleParams());
    pose->Set(1.0, 0.0, 0.0);
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(on_point)) << f.name;
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(on_dot)) << f.name;
    // Overlap: clearance 0 (point, polygon) or minus the penetration.
    const double d = f.footprint.Distance(1.0, 0.0, 0.0, point);
    EXPECT_LE(d, 1e-9) << f.name;
    EXPECT_TRUE(testing::ErrorNear(on_point, {kKink - d}, 1e-9)) << f.name;
    // A footprint vertex or circle edge exactly on the point.
    pose->Set(0.7, -0.2, 0.0);
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(on_point)) << f.name;
    pose->Set(0.8, 0.0, 0.0);
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(on_dot)) << f.name;
  }
}

TEST(EdgeObstacle, NullArgumentsAreProgrammerErrors) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>();
  const Obstacle obstacle = Obstacle::Point(1.0, 0.0);
  const RobotFootprint footprint = RobotFootprint::Point();
  EXPECT_DEATH(EdgeObstacle(pose, nullptr, &footprint, ObstacleParams()),
               "obstacle");
  EXPECT_DEATH(EdgeObstacle(pose, &obstacle, nullptr, ObstacleParams()),
               "footprint");
}

TEST(EdgeObstacle, LinearizeSkipsOnlyAtRest) {
  unsigned seed = 170;
  for (const auto& f : testing::TestFootprints()) {
    for (const auto& o : testing::TestObstacles()) {
      Graph graph;
      VertexPose* pose = graph.AddVertex<VertexPose>();
      EdgeObstacle edge(pose, &o.obstacle, &f.footprint, ObstacleParams());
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
