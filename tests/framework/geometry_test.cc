#include "framework/geometry.h"

#include <cmath>

#include "ceres/jet.h"
#include "framework/obstacles.h"
#include "framework/penalties.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using Jet2 = ceres::Jet<double, 2>;

TEST(SafeNorm, MatchesHypotAwayFromZero) {
  EXPECT_DOUBLE_EQ(SafeNorm(3.0, 4.0), 5.0);
  EXPECT_DOUBLE_EQ(SafeNorm(-1e-3, 0.0), 1e-3);
}

TEST(SafeNorm, FiniteValueAndDerivativeAtZero) {
  const Jet2 x(0.0, 0), y(0.0, 1);
  const Jet2 n = SafeNorm(x, y);
  EXPECT_TRUE(std::isfinite(n.a));
  EXPECT_LT(n.a, 1e-8);
  EXPECT_TRUE(std::isfinite(n.v[0]));
  EXPECT_TRUE(std::isfinite(n.v[1]));
  // Plain sqrt has an infinite slope here, which is why SafeNorm exists.
  const Jet2 naive = sqrt(x * x + y * y);
  EXPECT_FALSE(std::isfinite(naive.v[0]) && std::isfinite(naive.v[1]));
}

TEST(SafeNorm, ContinuousAtThreshold) {
  const double eps = kSafeNormEpsilon;
  EXPECT_NEAR(SafeNorm(eps * (1 - 1e-9), 0.0), eps, 1e-15);
  EXPECT_NEAR(SafeNorm(eps * (1 + 1e-9), 0.0), eps, 1e-15);
  // Slope of x -> SafeNorm(x, 0) just below the threshold is ~1, as above.
  const Jet2 below = SafeNorm(Jet2(eps * 0.999, 0), Jet2(0.0));
  EXPECT_NEAR(below.v[0], 0.999, 1e-6);
}

TEST(NormalizeAngle, WrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(NormalizeAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(NormalizeAngle(0.3 + 4 * M_PI), 0.3, 1e-12);
  const Jet2 a = NormalizeAngle(Jet2(7.0, 0));
  EXPECT_DOUBLE_EQ(a.a, 7.0 - 2 * M_PI);
  EXPECT_EQ(a.v[0], 1.0);
  // The interval is half-open: -pi maps to pi, pi stays.
  EXPECT_DOUBLE_EQ(NormalizeAngle(-M_PI), M_PI);
  EXPECT_DOUBLE_EQ(NormalizeAngle(M_PI), M_PI);
  EXPECT_TRUE(std::isnan(NormalizeAngle(std::nan(""))));
  // The same values as atan2(sin, cos) away from the boundary.
  for (double x = -40.0; x < 40.0; x += 0.0137) {
    const double expected = std::atan2(std::sin(x), std::cos(x));
    if (std::abs(std::abs(expected) - M_PI) < 1e-9) continue;
    EXPECT_NEAR(NormalizeAngle(x), expected, 1e-13) << x;
    EXPECT_GT(NormalizeAngle(x), -M_PI);
    EXPECT_LE(NormalizeAngle(x), M_PI);
  }
}

TEST(PointSegmentDistance, InteriorEndsAndDegenerate) {
  EXPECT_DOUBLE_EQ(PointSegmentDistance(1.0, 2.0, 0.0, 0.0, 2.0, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(PointSegmentDistance(-3.0, 4.0, 0.0, 0.0, 2.0, 0.0), 5.0);
  EXPECT_DOUBLE_EQ(PointSegmentDistance(5.0, 4.0, 0.0, 0.0, 2.0, 0.0), 5.0);
  EXPECT_DOUBLE_EQ(PointSegmentDistance(3.0, 4.0, 0.0, 0.0, 0.0, 0.0), 5.0);
}

TEST(PointPolygonDistance, OutsideInsideAndOnEdge) {
  const std::vector<Eigen::Vector2d> square = {
      {0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(PointPolygonDistance(3.0, 1.0, square.data(), 4), 1.0);
  EXPECT_DOUBLE_EQ(PointPolygonDistance(1.0, 1.0, square.data(), 4), 0.0);
  EXPECT_NEAR(PointPolygonDistance(3.0, 3.0, square.data(), 4), std::sqrt(2.0),
              1e-12);
  // Clockwise order gives the same distances.
  const std::vector<Eigen::Vector2d> clockwise(square.rbegin(), square.rend());
  EXPECT_DOUBLE_EQ(PointPolygonDistance(3.0, 1.0, clockwise.data(), 4), 1.0);
  EXPECT_DOUBLE_EQ(PointPolygonDistance(1.0, 1.0, clockwise.data(), 4), 0.0);
}

TEST(Obstacle, DistanceAndClosestPointForEveryShape) {
  const Eigen::Vector2d p(3.0, 0.0);
  EXPECT_DOUBLE_EQ(Obstacle::Point(0, 0).Distance(p), 3.0);
  EXPECT_DOUBLE_EQ(Obstacle::Circle(0, 0, 1.0).Distance(p), 2.0);
  EXPECT_DOUBLE_EQ(Obstacle::Circle(0, 0, 5.0).Distance(p), 0.0);
  EXPECT_DOUBLE_EQ(Obstacle::Segment(0, -1, 0, 1).Distance(p), 3.0);
  const Obstacle square =
      Obstacle::Polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  EXPECT_DOUBLE_EQ(square.Distance(p), 2.0);
  EXPECT_TRUE(square.ClosestPoint(p).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(Obstacle::Circle(0, 0, 1.0)
                  .ClosestPoint(p)
                  .isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(square.Centroid().isZero());
}

TEST(Penalties, MatchTebDefinitions) {
  // |var| <= a with epsilon.
  EXPECT_NEAR(PenaltyBoundToInterval(0.3, 0.4, 0.05), 0.0, 1e-12);
  EXPECT_NEAR(PenaltyBoundToInterval(0.5, 0.4, 0.05), 0.15, 1e-12);
  EXPECT_NEAR(PenaltyBoundToInterval(-0.5, 0.4, 0.05), 0.15, 1e-12);
  // a <= var <= b with epsilon.
  EXPECT_NEAR(PenaltyBoundToInterval(0.0, -0.2, 0.4, 0.05), 0.0, 1e-12);
  EXPECT_NEAR(PenaltyBoundToInterval(-0.3, -0.2, 0.4, 0.05), 0.15, 1e-12);
  EXPECT_NEAR(PenaltyBoundToInterval(0.5, -0.2, 0.4, 0.05), 0.15, 1e-12);
  // var >= a.
  EXPECT_NEAR(PenaltyBoundFromBelow(1.0, 0.5, 0.05), 0.0, 1e-12);
  EXPECT_NEAR(PenaltyBoundFromBelow(0.5, 0.5, 0.05), 0.05, 1e-12);
  EXPECT_NEAR(PenaltyBoundFromBelow(0.2, 0.5, 0.05), 0.35, 1e-12);
  // var <= a.
  EXPECT_NEAR(PenaltyBoundFromAbove(0.2, 0.5, 0.05), 0.0, 1e-12);
  EXPECT_NEAR(PenaltyBoundFromAbove(0.6, 0.5, 0.05), 0.15, 1e-12);
  // Slope 1 outside, as a Jet.
  const Jet2 slope = PenaltyBoundFromBelow(Jet2(0.2, 0), 0.5, 0.05);
  EXPECT_DOUBLE_EQ(slope.v[0], -1.0);
}

}  // namespace
}  // namespace mpteb
