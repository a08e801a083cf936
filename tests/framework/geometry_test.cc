#include "framework/geometry.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <thread>
#include <vector>

#include "ceres/jet.h"
#include "framework/obstacles.h"
#include "framework/penalties.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using Jet2 = ceres::Jet<double, 2>;

bool SameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(a)) == 0;
}

TEST(SinCos, GivesStdSinAndCosBitForBit) {
  // Many more angles than the memo has slots, each twice (a hit after a
  // miss, or a miss after its slot was taken), and the special values.
  std::vector<double> angles = {0.0,
                                -0.0,
                                M_PI,
                                -M_PI,
                                1e-300,
                                1e300,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  for (int i = 0; i < 3000; ++i) angles.push_back(std::sin(i * 12.9898) * 40.0);
  for (int pass = 0; pass < 2; ++pass) {
    for (double angle : angles) {
      double s = 1.0;
      double c = 1.0;
      SinCos(angle, &s, &c);
      if (std::isnan(std::sin(angle))) {
        EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << angle;
        continue;
      }
      EXPECT_TRUE(SameBits(s, std::sin(angle))) << angle;
      EXPECT_TRUE(SameBits(c, std::cos(angle))) << angle;
    }
  }
}

TEST(SinCos, GivesCeresSinAndCosOfAJetBitForBit) {
  for (double a : {0.0, 0.3, -2.9, 1e-8, 40.0}) {
    Jet2 angle(a);
    angle.v << 0.7, -1.3;
    Jet2 s;
    Jet2 c;
    SinCos(angle, &s, &c);
    const Jet2 sin_ceres = sin(angle);
    const Jet2 cos_ceres = cos(angle);
    EXPECT_TRUE(SameBits(s.a, sin_ceres.a)) << a;
    EXPECT_TRUE(SameBits(c.a, cos_ceres.a)) << a;
    for (int k = 0; k < 2; ++k) {
      EXPECT_TRUE(SameBits(s.v[k], sin_ceres.v[k])) << a << " " << k;
      EXPECT_TRUE(SameBits(c.v[k], cos_ceres.v[k])) << a << " " << k;
    }
  }
}

TEST(SinCos, EachThreadHasItsOwnMemo) {
  // Two threads on overlapping angles: each sees exact values (a shared
  // table would race).
  auto run = [](double offset, int* wrong) {
    for (int i = 0; i < 20000; ++i) {
      const double angle = offset + (i % 500) * 0.01;
      double s;
      double c;
      SinCos(angle, &s, &c);
      if (!SameBits(s, std::sin(angle)) || !SameBits(c, std::cos(angle))) {
        ++*wrong;
      }
    }
  };
  int wrong_a = 0;
  int wrong_b = 0;
  std::thread a(run, 0.0, &wrong_a);
  std::thread b(run, 0.005, &wrong_b);
  a.join();
  b.join();
  EXPECT_EQ(wrong_a, 0);
  EXPECT_EQ(wrong_b, 0);
}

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
