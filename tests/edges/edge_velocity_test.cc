#include "edges/edge_velocity.h"

#include <cmath>
#include <random>
#include <vector>

#include "edges/band_kinematics.h"
#include "framework/geometry.h"
#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

// fast_sigmoid(100 * 1) for a 1 m forward move: the velocity edges read
// 1 m in 1 s as 100 / 101 m/s.
constexpr double kSigmoid100 = 100.0 / 101.0;

struct Band {
  Graph graph;
  VertexPose* p1;
  VertexPose* p2;
  VertexTimeDiff* dt;
  Band(double x1, double y1, double th1, double x2, double y2, double th2,
       double dt_value, double min_dt = VertexTimeDiff::kDefaultMinDt) {
    p1 = graph.AddVertex<VertexPose>(x1, y1, th1);
    p2 = graph.AddVertex<VertexPose>(x2, y2, th2);
    dt = graph.AddVertex<VertexTimeDiff>(dt_value, min_dt);
  }
};

TEST(EdgeVelocity, ZeroInsideTheLimits) {
  // 0.1 m forward in 0.5 s: v = 0.2 * fast_sigmoid(10) = 0.18 < 0.4 - 0.05;
  // a 0.1 rad turn in 0.5 s: 0.2 rad/s < 0.3 - 0.05.
  Band band(0.0, 0.0, 0.0, 0.1, 0.0, 0.1, 0.5);
  EdgeVelocity edge(band.p1, band.p2, band.dt, VelocityLimits());
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  // Reversing slowly is inside [-0.2 + 0.05, ...] too.
  band.p2->Set(-0.05, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

TEST(EdgeVelocity, HandComputedForwardBackwardAndTurning) {
  Band band(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0);
  EdgeVelocity edge(band.p1, band.p2, band.dt, VelocityLimits());
  // 1 m forward in 1 s: v = 100/101 = 0.990099; e_0 = v - (0.4 - 0.05).
  EXPECT_TRUE(testing::ErrorNear(edge, {kSigmoid100 - 0.35, 0.0}));
  // 1 m backwards: v = -0.990099 below -0.2 + 0.05: e_0 = -v - 0.15.
  band.p2->Set(-1.0, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {kSigmoid100 - 0.15, 0.0}));
  // Turning 1 rad on the spot in 1 s: omega = 1, e_1 = 1 - (0.3 - 0.05);
  // no translation, v = 0.
  band.p2->Set(0.0, 0.0, 1.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 0.75}));
  // Clockwise the same.
  band.p2->Set(0.0, 0.0, -1.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 0.75}));
  // The heading difference wraps: from 3 to -3 rad is +0.283185 rad, in
  // 0.5 s 0.566371 rad/s, e_1 = 0.566371 - 0.25.
  band.p1->Set(0.0, 0.0, 3.0);
  band.p2->Set(0.0, 0.0, -3.0);
  band.dt->set_dt(0.5);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, (2.0 * M_PI - 6.0) / 0.5 - 0.25}));
}

TEST(EdgeVelocity, CostIsWeightedPerResidual) {
  Band band(0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0);
  EdgeVelocity edge(band.p1, band.p2, band.dt, VelocityLimits());
  edge.SetWeights({2.0, 1.0});  // teb's weight_max_vel_x, weight_max_vel_theta
  const double e0 = kSigmoid100 - 0.35;
  const double e1 = 0.75;
  EXPECT_NEAR(edge.Cost(), 0.5 * (2.0 * e0 * e0 + e1 * e1), 1e-12);
}

TEST(EdgeVelocity, ExactArcLength) {
  // A quarter circle of radius 1 in 1 s: chord sqrt(2), arc pi / 2.
  Band band(0.0, 0.0, 0.0, 1.0, 1.0, M_PI / 2, 1.0);
  VelocityLimits limits;
  limits.max_vel_theta = 10.0;  // keep e_1 out of the way
  EdgeVelocity chord(band.p1, band.p2, band.dt, limits);
  limits.exact_arc_length = true;
  EdgeVelocity arc(band.p1, band.p2, band.dt, limits);
  EXPECT_TRUE(
      testing::ErrorNear(chord, {std::sqrt(2.0) * kSigmoid100 - 0.35, 0.0}));
  EXPECT_TRUE(testing::ErrorNear(arc, {M_PI / 2 * kSigmoid100 - 0.35, 0.0}));
  // Without rotation arc and chord agree.
  band.p2->Set(1.0, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(arc, {kSigmoid100 - 0.35, 0.0}));
}

// Draws a band step of up to 0.6 m and 0.8 rad in 0.1 - 1 s, so that all
// regions of both hinges are visited.
void SampleStep(const std::vector<VertexBase*>& v, std::mt19937* rng) {
  std::uniform_real_distribution<double> step(-0.6, 0.6);
  std::uniform_real_distribution<double> turn(-0.8, 0.8);
  testing::SamplePose(v[0], rng);
  v[1]->data()[0] = v[0]->data()[0] + step(*rng);
  v[1]->data()[1] = v[0]->data()[1] + step(*rng);
  v[1]->data()[2] = NormalizeAngle(v[0]->data()[2] + turn(*rng));
  testing::SampleTimeDiff(v[2], rng, 0.1, 1.0);
}

// The places where the error is not smooth: the hinges' kinks at v = -0.15,
// 0.35 and omega = +-0.25, the sign change of the sigmoid's argument (a jump
// of its second derivative) and the heading wrap.
std::vector<int> VelocityRegions(const EdgeBase& edge,
                                 const VelocityLimits& limits) {
  const double* a = edge.vertex(0)->data();
  const double* b = edge.vertex(1)->data();
  const double dt = edge.vertex(2)->data()[0];
  const double forward =
      (b[0] - a[0]) * std::cos(a[2]) + (b[1] - a[1]) * std::sin(a[2]);
  const double v = BandLinearVelocity(a, b, dt, limits.exact_arc_length);
  const double omega = NormalizeAngle(b[2] - a[2]) / dt;
  const double eps = limits.penalty_epsilon;
  return {testing::Side(forward, 0.0),
          testing::Side(v, -limits.max_vel_x_backwards + eps),
          testing::Side(v, limits.max_vel_x - eps),
          testing::Side(omega, -limits.max_vel_theta + eps),
          testing::Side(omega, limits.max_vel_theta - eps),
          testing::WrapBranch(b[2] - a[2])};
}

// Also away from coincident positions, where the distance is a cone, and
// from the sigmoid's bend: fast_sigmoid(100 f) bends on the scale
// (1 + 100 |f|) / 100, a few tenths of a metre or radian for band steps,
// while the kit's Ridders differences start with steps of 0.04 - 0.12
// (RiddersReach); spanning the bend, their own error reached 1.1e-5
// relative, above the kit's 1e-6.
bool VelocityIsSmooth(const EdgeBase& edge, const VelocityLimits& limits) {
  const double* a = edge.vertex(0)->data();
  const double* b = edge.vertex(1)->data();
  return std::hypot(b[0] - a[0], b[1] - a[1]) > 0.15 &&
         testing::SigmoidIsGentleAcrossStencil(
             edge,
             [](const EdgeBase& e) {
               const double* p = e.vertex(0)->data();
               const double* q = e.vertex(1)->data();
               return (q[0] - p[0]) * std::cos(p[2]) +
                      (q[1] - p[1]) * std::sin(p[2]);
             }) &&
         testing::StencilStaysInOneRegion(edge, [&limits](const EdgeBase& e) {
           return VelocityRegions(e, limits);
         });
}

TEST(EdgeVelocity, JacobianMatchesNumeric) {
  for (bool exact : {false, true}) {
    Band band(0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.5);
    VelocityLimits limits;
    limits.exact_arc_length = exact;
    EdgeVelocity edge(band.p1, band.p2, band.dt, limits);
    EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
        edge, SampleStep,
        [&limits](const EdgeBase& e) { return VelocityIsSmooth(e, limits); },
        100, exact ? 23 : 21))
        << "exact_arc_length " << exact;
    // And at the far points of the kit's generic sampler.
    EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
        edge,
        [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
          testing::SampleAll(v, rng);
        },
        [&limits](const EdgeBase& e) { return VelocityIsSmooth(e, limits); },
        100, exact ? 27 : 25))
        << "exact_arc_length " << exact;
  }
}

TEST(EdgeVelocity, FiniteAtDegenerateInputs) {
  for (bool exact : {false, true}) {
    VelocityLimits limits;
    limits.exact_arc_length = exact;
    // Coincident poses, dT at its minimum, no rotation.
    Band same(1.0, 2.0, 0.5, 1.0, 2.0, 0.5, 0.01, 0.01);
    EdgeVelocity edge(same.p1, same.p2, same.dt, limits);
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
    EXPECT_TRUE(testing::ErrorIsZero(edge));
    // Coincident positions with a turn; a move with exactly no turn.
    same.p2->Set(1.0, 2.0, -2.0);
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
    same.p2->Set(1.3, 2.0, 0.5);
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
    // A move exactly sideways (the sigmoid's argument exactly 0).
    same.p2->Set(1.0 - 0.3 * std::sin(0.5), 2.0 + 0.3 * std::cos(0.5), 0.5);
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
    // Half a turn.
    same.p2->Set(1.3, 2.0, 0.5 + M_PI);
    EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  }
}

TEST(EdgeVelocity, NegativeLimitsAreProgrammerErrors) {
  Band band(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0);
  VelocityLimits limits;
  limits.max_vel_x = -1.0;
  EXPECT_DEATH(EdgeVelocity(band.p1, band.p2, band.dt, limits), "max_vel_x");
}

TEST(EdgeVelocity, LinearizeSkipsOnlyAtRest) {
  Band band(0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.5);
  EdgeVelocity edge(band.p1, band.p2, band.dt, VelocityLimits());
  edge.SetWeights({2.0, 1.0});
  EXPECT_TRUE(
      testing::HingeSkipIsExact(edge, testing::SampleSlowBand, 200, 61));
}

TEST(EdgeVelocity, HandWrittenJacobianEqualsAutodiff) {
  for (bool exact : {false, true}) {
    Band band(0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.5);
    VelocityLimits limits;
    limits.exact_arc_length = exact;
    EdgeVelocity edge(band.p1, band.p2, band.dt, limits);
    edge.SetWeights({2.0, 3.0});
    EXPECT_TRUE(testing::BandEdgeJacobianEqualsAutodiff(edge, 71))
        << "exact_arc_length " << exact;
  }
}

}  // namespace
}  // namespace mpteb
