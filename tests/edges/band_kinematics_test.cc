#include "edges/band_kinematics.h"

#include <cmath>

#include "ceres/jet.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

TEST(FastSigmoid, IsASmoothSign) {
  EXPECT_EQ(FastSigmoid(0.0), 0.0);
  EXPECT_DOUBLE_EQ(FastSigmoid(1.0), 0.5);
  EXPECT_DOUBLE_EQ(FastSigmoid(-3.0), -0.75);
  EXPECT_DOUBLE_EQ(FastSigmoid(100.0), 100.0 / 101.0);
  // Slope 1 / (1 + |x|)^2: 1 at 0, from both sides.
  using Jet = ceres::Jet<double, 1>;
  EXPECT_DOUBLE_EQ(FastSigmoid(Jet(0.0, 0)).v[0], 1.0);
  EXPECT_DOUBLE_EQ(FastSigmoid(Jet(1.0, 0)).v[0], 0.25);
  EXPECT_DOUBLE_EQ(FastSigmoid(Jet(-1.0, 0)).v[0], 0.25);
}

TEST(ArcOverChord, MatchesTheArcGeometry) {
  // A quarter circle: arc pi / 2, chord sqrt(2) (radius 1).
  EXPECT_NEAR(ArcOverChord(M_PI / 2), (M_PI / 2) / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(ArcOverChord(-M_PI / 2), (M_PI / 2) / std::sqrt(2.0), 1e-15);
  // A half circle: arc pi, chord 2.
  EXPECT_NEAR(ArcOverChord(M_PI), M_PI / 2, 1e-15);
  EXPECT_EQ(ArcOverChord(0.0), 1.0);
}

TEST(ArcOverChord, SeriesAndExactFormAgreeAtTheSwitch) {
  // Value and slope continuous across |a| = 1e-4 (series below, exact
  // above), and the slope finite at 0.
  using Jet = ceres::Jet<double, 1>;
  const Jet below = ArcOverChord(Jet(1e-4 * (1 - 1e-9), 0));
  const Jet above = ArcOverChord(Jet(1e-4 * (1 + 1e-9), 0));
  EXPECT_NEAR(below.a, above.a, 1e-15);
  EXPECT_NEAR(below.v[0], above.v[0], 1e-10);
  EXPECT_NEAR(below.v[0], 1e-4 / 12.0, 1e-12);  // d/da (1 + a^2 / 24)
  const Jet zero = ArcOverChord(Jet(0.0, 0));
  EXPECT_EQ(zero.a, 1.0);
  EXPECT_EQ(zero.v[0], 0.0);
}

TEST(BandLinearVelocity, SignFollowsTheFirstHeading) {
  const double start[3] = {0.0, 0.0, 0.0};
  const double ahead[3] = {0.5, 0.0, 0.0};
  const double behind[3] = {-0.5, 0.0, 0.0};
  // 0.5 m in 0.5 s: 1 m/s times fast_sigmoid(50) = 50 / 51.
  EXPECT_DOUBLE_EQ(BandLinearVelocity(start, ahead, 0.5, false), 50.0 / 51.0);
  EXPECT_DOUBLE_EQ(BandLinearVelocity(start, behind, 0.5, false), -50.0 / 51.0);
  // Facing backwards, the same step is a reverse.
  const double turned[3] = {0.0, 0.0, M_PI};
  EXPECT_NEAR(BandLinearVelocity(turned, ahead, 0.5, false), -50.0 / 51.0,
              1e-12);
  // Coincident: 0.
  EXPECT_EQ(BandLinearVelocity(start, start, 0.5, true), 0.0);
}

TEST(BandAngularVelocity, ShortestWayRound) {
  const double a[3] = {0.0, 0.0, 3.0};
  const double b[3] = {0.0, 0.0, -3.0};
  EXPECT_NEAR(BandAngularVelocity(a, b, 2.0), (2.0 * M_PI - 6.0) / 2.0, 1e-12);
  EXPECT_NEAR(BandAngularVelocity(b, a, 2.0), -(2.0 * M_PI - 6.0) / 2.0, 1e-12);
}

}  // namespace
}  // namespace mpteb
