#include "planners/initial_path.h"

#include <cmath>

#include "gtest/gtest.h"

namespace mpteb {
namespace {

const Eigen::Vector2d kA(0.0, 0.0);
const Eigen::Vector2d kB(4.0, 0.0);

TEST(SegmentObstacleDistance, PointsAndCircles) {
  EXPECT_DOUBLE_EQ(SegmentObstacleDistance(kA, kB, Obstacle::Point(2.0, 0.7)),
                   0.7);
  // Beyond the end: distance to the end point.
  EXPECT_DOUBLE_EQ(SegmentObstacleDistance(kA, kB, Obstacle::Point(7.0, 4.0)),
                   5.0);
  EXPECT_DOUBLE_EQ(
      SegmentObstacleDistance(kA, kB, Obstacle::Circle(2.0, 1.0, 0.25)), 0.75);
  EXPECT_DOUBLE_EQ(
      SegmentObstacleDistance(kA, kB, Obstacle::Circle(2.0, 0.1, 0.25)), 0.0);
}

TEST(SegmentObstacleDistance, SegmentsAndPolygons) {
  // Crossing: 0; parallel beside: the offset; skew apart: end-point distance.
  EXPECT_EQ(
      SegmentObstacleDistance(kA, kB, Obstacle::Segment(2.0, -1.0, 2.0, 1.0)),
      0.0);
  EXPECT_DOUBLE_EQ(
      SegmentObstacleDistance(kA, kB, Obstacle::Segment(1.0, 0.5, 3.0, 0.5)),
      0.5);
  EXPECT_DOUBLE_EQ(
      SegmentObstacleDistance(kA, kB, Obstacle::Segment(5.0, 0.0, 6.0, 3.0)),
      1.0);
  const Obstacle square =
      Obstacle::Polygon({{1.0, 0.5}, {2.0, 0.5}, {2.0, 1.5}, {1.0, 1.5}});
  EXPECT_DOUBLE_EQ(SegmentObstacleDistance(kA, kB, square), 0.5);
  // Through the square, and wholly inside a large one.
  EXPECT_EQ(SegmentObstacleDistance({1.5, -1.0}, {1.5, 3.0}, square), 0.0);
  const Obstacle large =
      Obstacle::Polygon({{-1.0, -1.0}, {5.0, -1.0}, {5.0, 1.0}, {-1.0, 1.0}});
  EXPECT_EQ(SegmentObstacleDistance(kA, kB, large), 0.0);
}

TEST(ShortestPathAround, StraightLineWhenNothingIsInTheWay) {
  const Obstacles obstacles = {Obstacle::Point(2.0, 1.0)};
  const std::vector<Pose2d> path =
      ShortestPathAround(obstacles, {0, 0, 0.3}, {4, 0, -0.2}, 0.5);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[0].theta, 0.3);
  EXPECT_EQ(path[1].theta, -0.2);
}

TEST(ShortestPathAround, GoesAroundTheInflatedObstacle) {
  const Obstacles obstacles = {Obstacle::Circle(2.0, 0.1, 0.3)};
  const double inflation = 0.5;
  const std::vector<Pose2d> path =
      ShortestPathAround(obstacles, {0, 0, 0}, {4, 0, 0}, inflation);
  ASSERT_GT(path.size(), 2u);
  EXPECT_EQ(path.front().x, 0.0);
  EXPECT_EQ(path.back().x, 4.0);
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_GE(SegmentObstacleDistance(path[i].position(),
                                      path[i + 1].position(), obstacles[0]),
              inflation - 1e-6)
        << i;
    // Inner headings along the path.
    if (i > 0) {
      const Eigen::Vector2d d = path[i + 1].position() - path[i].position();
      EXPECT_NEAR(path[i].theta, std::atan2(d.y(), d.x()), 1e-12);
    }
  }
  // The shorter side: below the obstacle (its centre is above the line).
  double min_y = 0.0;
  for (const Pose2d& p : path) min_y = std::min(min_y, p.y);
  EXPECT_LT(min_y, -0.3);
}

TEST(ShortestPathAround, EmptyWhenWalledIn) {
  const Obstacles box = {Obstacle::Segment(3.0, -1.0, 5.0, -1.0),
                         Obstacle::Segment(5.0, -1.0, 5.0, 1.0),
                         Obstacle::Segment(5.0, 1.0, 3.0, 1.0),
                         Obstacle::Segment(3.0, 1.0, 3.0, -1.0)};
  EXPECT_TRUE(ShortestPathAround(box, {0, 0, 0}, {4, 0, 0}, 0.3).empty());
}

}  // namespace
}  // namespace mpteb
