#include "framework/polyline.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"

namespace mpteb {
namespace {

TEST(ProjectOntoPolyline, ClosestPointArcLengthAndEnd) {
  const std::vector<Eigen::Vector2d> path = {
      {0.0, 0.0}, {2.0, 0.0}, {2.0, 3.0}};
  // Beside the second segment: (2, 1), 2 + 1 m along, 0.5 m away.
  const PolylineProjection beside = ProjectOntoPolyline(path, {2.5, 1.0});
  EXPECT_NEAR(beside.point.x(), 2.0, 1e-12);
  EXPECT_NEAR(beside.point.y(), 1.0, 1e-12);
  EXPECT_NEAR(ArcLength(path, beside), 3.0, 1e-12);
  EXPECT_NEAR(beside.distance, 0.5, 1e-12);
  EXPECT_FALSE(beside.at_end);
  // Beyond the last point: the end.
  const PolylineProjection beyond = ProjectOntoPolyline(path, {2.0, 4.0});
  EXPECT_TRUE(beyond.at_end);
  EXPECT_NEAR(ArcLength(path, beyond), 5.0, 1e-12);
  EXPECT_NEAR(beyond.distance, 1.0, 1e-12);
  // Before the start: the first point, not the end.
  const PolylineProjection before = ProjectOntoPolyline(path, {-1.0, 0.0});
  EXPECT_NEAR(ArcLength(path, before), 0.0, 1e-12);
  EXPECT_FALSE(before.at_end);
  // Outside both segments beyond the corner: the corner, 2 m along.
  const PolylineProjection tie = ProjectOntoPolyline(path, {3.0, -1.0});
  EXPECT_NEAR(ArcLength(path, tie), 2.0, 1e-12);
  EXPECT_FALSE(tie.at_end);
}

TEST(ProjectOntoPolyline, DegeneratePaths) {
  const PolylineProjection one = ProjectOntoPolyline({{1.0, 1.0}}, {1.0, 2.0});
  EXPECT_TRUE(one.at_end);
  EXPECT_NEAR(one.distance, 1.0, 1e-12);
  EXPECT_EQ(ArcLength({{1.0, 1.0}}, one), 0.0);
  // A zero-length segment counts as its first point.
  const PolylineProjection repeated =
      ProjectOntoPolyline({{0.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}}, {0.5, 1.0});
  EXPECT_NEAR(repeated.point.x(), 0.5, 1e-12);
  EXPECT_NEAR(ArcLength({{0.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}}, repeated), 0.5,
              1e-12);
  // A non-finite query point gives a non-finite distance.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(std::isfinite(
      ProjectOntoPolyline({{0.0, 0.0}, {1.0, 0.0}}, {nan, 0.0}).distance));
}

TEST(PointAlong, WalksAPolylineAndClampsToItsEnds) {
  const std::vector<Eigen::Vector2d> path = {
      {0.0, 0.0}, {2.0, 0.0}, {2.0, 3.0}};
  const PathPoint in_second = PointAlong(path, 3.0, {1.0, 0.0});
  EXPECT_NEAR(in_second.position.x(), 2.0, 1e-12);
  EXPECT_NEAR(in_second.position.y(), 1.0, 1e-12);
  EXPECT_NEAR(in_second.direction.y(), 1.0, 1e-12);
  const PathPoint beyond = PointAlong(path, 10.0, {1.0, 0.0});
  EXPECT_NEAR(beyond.position.y(), 3.0, 1e-12);
  const PathPoint before = PointAlong(path, -1.0, {1.0, 0.0});
  EXPECT_NEAR(before.position.norm(), 0.0, 1e-12);
  EXPECT_NEAR(before.direction.x(), 1.0, 1e-12);
  // One point (or zero-length segments): the fallback direction.
  const PathPoint single =
      PointAlong({{1.0, 1.0}, {1.0, 1.0}}, 0.5, {0.0, -1.0});
  EXPECT_NEAR(single.position.x(), 1.0, 1e-12);
  EXPECT_NEAR(single.direction.y(), -1.0, 1e-12);
}

}  // namespace
}  // namespace mpteb
