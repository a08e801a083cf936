#include "edges/edge_acceleration.h"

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

using testing::Side;
using testing::WrapBranch;

// 1 m forward in 1 s reads as fast_sigmoid(100) = 100 / 101 m/s.
constexpr double kV1 = 100.0 / 101.0;
// The acceleration hinges' kinks with the default limits: 0.5 - 0.05.
constexpr double kKink = 0.45;

// Draws a band step from pose `from` into `to`: up to 0.6 m and 0.8 rad.
void SampleStepFrom(const VertexBase* from, VertexBase* to, std::mt19937* rng) {
  std::uniform_real_distribution<double> step(-0.6, 0.6);
  std::uniform_real_distribution<double> turn(-0.8, 0.8);
  to->data()[0] = from->data()[0] + step(*rng);
  to->data()[1] = from->data()[1] + step(*rng);
  to->data()[2] = NormalizeAngle(from->data()[2] + turn(*rng));
}

// Forward projection of the step a -> b on a's heading.
double Forward(const double* a, const double* b) {
  return (b[0] - a[0]) * std::cos(a[2]) + (b[1] - a[1]) * std::sin(a[2]);
}

// Region codes of one band interval's velocity reading: the sigmoid's sign
// and the heading wrap.
void AppendIntervalRegions(const double* a, const double* b,
                           std::vector<int>* regions) {
  regions->push_back(Side(Forward(a, b), 0.0));
  regions->push_back(WrapBranch(b[2] - a[2]));
}

void AppendHingeRegions(double value, double kink, std::vector<int>* regions) {
  regions->push_back(Side(value, -kink));
  regions->push_back(Side(value, kink));
}

// The interval from vertex i to vertex j of the edge is away from coincident
// positions (the distance is a cone there) and from the sigmoid's bend.
bool IntervalIsSmooth(const EdgeBase& edge, int i, int j) {
  const double* a = edge.vertex(i)->data();
  const double* b = edge.vertex(j)->data();
  return std::hypot(b[0] - a[0], b[1] - a[1]) > 0.15 &&
         testing::SigmoidIsGentleAcrossStencil(edge, [i, j](const EdgeBase& e) {
           return Forward(e.vertex(i)->data(), e.vertex(j)->data());
         });
}

// Even with the sigmoid's bend kept out of the Ridders steps (see
// edge_velocity_test.cc), the numeric side's error reached 2.7e-5 relative
// here (4.7e-7 absolute, on a Jacobian entry of 0.017: these edges divide
// by dT twice), so they are checked at 1e-4 instead of the kit's 1e-6.  A
// wrong Jacobian term is off by far more.
const testing::JacobianCheckOptions kPrecision{1e-4};

// --- EdgeAcceleration ---

struct ThreePoses {
  Graph graph;
  VertexPose* p[3];
  VertexTimeDiff* dt[2];
  ThreePoses() {
    for (auto& pose : p) pose = graph.AddVertex<VertexPose>();
    for (auto& t : dt) t = graph.AddVertex<VertexTimeDiff>(1.0);
  }
};

TEST(EdgeAcceleration, ZeroAtConstantVelocity) {
  // 0.5 m per 1 s twice, turning 0.2 rad per second.
  ThreePoses band;
  band.p[0]->Set(0.0, 0.0, 0.0);
  band.p[1]->Set(0.5, 0.0, 0.2);
  band.p[2]->Set(0.5 + 0.5 * std::cos(0.2), 0.5 * std::sin(0.2), 0.4);
  EdgeAcceleration edge(band.p[0], band.p[1], band.p[2], band.dt[0], band.dt[1],
                        AccelerationLimits());
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

TEST(EdgeAcceleration, HandComputed) {
  ThreePoses band;
  // Standing still, then 1 m forward in 1 s while turning 1 rad:
  // v1 = 0, v2 = 100/101, a = (v2 - v1) * 2 / (1 + 1) = 0.990099,
  // e_0 = 0.990099 - 0.45; omega1 = 0, omega2 = 1, e_1 = 1 - 0.45.
  band.p[2]->Set(1.0, 0.0, 1.0);
  EdgeAcceleration edge(band.p[0], band.p[1], band.p[2], band.dt[0], band.dt[1],
                        AccelerationLimits());
  EXPECT_TRUE(testing::ErrorNear(edge, {kV1 - kKink, 1.0 - kKink}));
  // Unequal intervals with the same sum: the same.
  band.dt[0]->set_dt(0.5);
  band.dt[1]->set_dt(1.5);
  // v2 = 100/101 / 1.5, omega2 = 1 / 1.5; over (0.5 + 1.5) / 2 = 1 s.
  EXPECT_TRUE(testing::ErrorNear(edge, {kV1 / 1.5 - kKink, 1.0 / 1.5 - kKink}));
  // Forwards at 100/101 m/s then backwards at the same speed in 1 s
  // intervals: a = -2 * 0.990099, e_0 = 1.980198 - 0.45.
  band.dt[0]->set_dt(1.0);
  band.dt[1]->set_dt(1.0);
  band.p[0]->Set(-1.0, 0.0, 0.0);
  band.p[1]->Set(0.0, 0.0, 0.0);
  band.p[2]->Set(-1.0, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {2.0 * kV1 - kKink, 0.0}));
}

std::vector<int> AccelerationRegions(const EdgeBase& edge) {
  const double* a = edge.vertex(0)->data();
  const double* b = edge.vertex(1)->data();
  const double* c = edge.vertex(2)->data();
  const double dt1 = edge.vertex(3)->data()[0];
  const double dt2 = edge.vertex(4)->data()[0];
  std::vector<int> regions;
  AppendIntervalRegions(a, b, &regions);
  AppendIntervalRegions(b, c, &regions);
  const double half_span = (dt1 + dt2) / 2.0;
  const double acc = (BandLinearVelocity(b, c, dt2, false) -
                      BandLinearVelocity(a, b, dt1, false)) /
                     half_span;
  const double alpha =
      (BandAngularVelocity(b, c, dt2) - BandAngularVelocity(a, b, dt1)) /
      half_span;
  AppendHingeRegions(acc, kKink, &regions);
  AppendHingeRegions(alpha, kKink, &regions);
  return regions;
}

TEST(EdgeAcceleration, JacobianMatchesNumeric) {
  ThreePoses band;
  EdgeAcceleration edge(band.p[0], band.p[1], band.p[2], band.dt[0], band.dt[1],
                        AccelerationLimits());
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SamplePose(v[0], rng);
        SampleStepFrom(v[0], v[1], rng);
        SampleStepFrom(v[1], v[2], rng);
        testing::SampleTimeDiff(v[3], rng, 0.1, 1.0);
        testing::SampleTimeDiff(v[4], rng, 0.1, 1.0);
      },
      [](const EdgeBase& e) {
        return IntervalIsSmooth(e, 0, 1) && IntervalIsSmooth(e, 1, 2) &&
               testing::StencilStaysInOneRegion(e, AccelerationRegions);
      },
      100, 31, kPrecision));
}

TEST(EdgeAcceleration, FiniteAtDegenerateInputs) {
  ThreePoses band;
  band.dt[0]->set_dt(band.dt[0]->min_dt());
  band.dt[1]->set_dt(band.dt[1]->min_dt());
  EdgeAcceleration edge(band.p[0], band.p[1], band.p[2], band.dt[0], band.dt[1],
                        AccelerationLimits());
  // All three poses coincident, no rotation, dT at the minimum.
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  // Two coincident, one turned by half a turn.
  band.p[2]->Set(0.0, 0.0, M_PI);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  band.p[2]->Set(0.3, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

// --- EdgeAccelerationStart ---

struct TwoPoses {
  Graph graph;
  VertexPose* p1 = graph.AddVertex<VertexPose>();
  VertexPose* p2 = graph.AddVertex<VertexPose>();
  VertexTimeDiff* dt = graph.AddVertex<VertexTimeDiff>(1.0);
};

TEST(EdgeAccelerationStart, ZeroWhenContinuingTheStartVelocity) {
  // Moving on at the start velocity 0.2 m/s, 0.1 rad/s for 1 s.
  TwoPoses band;
  band.p2->Set(0.2, 0.0, 0.1);
  const double v = 0.2 * 20.0 / 21.0;  // fast_sigmoid(100 * 0.2)
  EdgeAccelerationStart edge(band.p1, band.p2, band.dt, AccelerationLimits(), v,
                             0.1);
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-15));
  // From rest the same step accelerates by 0.19 m/s^2 and 0.1 rad/s^2,
  // both inside 0.45.
  edge.SetStartVelocity(0.0, 0.0);
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

TEST(EdgeAccelerationStart, HandComputed) {
  // From rest, 1 m forward and 1 rad in 1 s: a = 100/101, alpha = 1.
  TwoPoses band;
  band.p2->Set(1.0, 0.0, 1.0);
  EdgeAccelerationStart edge(band.p1, band.p2, band.dt, AccelerationLimits(),
                             0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {kV1 - kKink, 1.0 - kKink}));
  // Starting at 0.4 m/s backwards and -0.5 rad/s:
  // a = (0.990099 + 0.4) / 1, alpha = (1 + 0.5) / 1.
  edge.SetStartVelocity(-0.4, -0.5);
  EXPECT_TRUE(testing::ErrorNear(edge, {kV1 + 0.4 - kKink, 1.5 - kKink}));
  // In 0.5 s from rest: v = 2 * 0.990099, a = v / 0.5, alpha = 2 / 0.5.
  edge.SetStartVelocity(0.0, 0.0);
  band.dt->set_dt(0.5);
  EXPECT_TRUE(testing::ErrorNear(edge, {4.0 * kV1 - kKink, 4.0 - kKink}));
}

std::vector<int> StartRegions(const EdgeBase& edge, double start_v,
                              double start_omega) {
  const double* a = edge.vertex(0)->data();
  const double* b = edge.vertex(1)->data();
  const double dt = edge.vertex(2)->data()[0];
  std::vector<int> regions;
  AppendIntervalRegions(a, b, &regions);
  AppendHingeRegions((BandLinearVelocity(a, b, dt, false) - start_v) / dt,
                     kKink, &regions);
  AppendHingeRegions((BandAngularVelocity(a, b, dt) - start_omega) / dt, kKink,
                     &regions);
  return regions;
}

void SampleTwoPoses(const std::vector<VertexBase*>& v, std::mt19937* rng) {
  testing::SamplePose(v[0], rng);
  SampleStepFrom(v[0], v[1], rng);
  testing::SampleTimeDiff(v[2], rng, 0.1, 1.0);
}

TEST(EdgeAccelerationStart, JacobianMatchesNumeric) {
  TwoPoses band;
  EdgeAccelerationStart edge(band.p1, band.p2, band.dt, AccelerationLimits(),
                             0.3, -0.2);
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      edge, SampleTwoPoses,
      [](const EdgeBase& e) {
        return IntervalIsSmooth(e, 0, 1) &&
               testing::StencilStaysInOneRegion(e, [](const EdgeBase& x) {
                 return StartRegions(x, 0.3, -0.2);
               });
      },
      100, 33, kPrecision));
}

TEST(EdgeAccelerationStart, FiniteAtDegenerateInputs) {
  TwoPoses band;
  band.dt->set_dt(band.dt->min_dt());
  EdgeAccelerationStart edge(band.p1, band.p2, band.dt, AccelerationLimits(),
                             0.0, 0.0);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  band.p2->Set(0.0, 0.0, M_PI);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

// --- EdgeAccelerationGoal ---

TEST(EdgeAccelerationGoal, ZeroWhenArrivingAtTheGoalVelocity) {
  TwoPoses band;
  band.p2->Set(0.2, 0.0, 0.1);
  const double v = 0.2 * 20.0 / 21.0;
  EdgeAccelerationGoal edge(band.p1, band.p2, band.dt, AccelerationLimits(), v,
                            0.1);
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-15));
}

TEST(EdgeAccelerationGoal, HandComputed) {
  // Arriving at 100/101 m/s and 1 rad/s to stop: a = -0.990099, alpha = -1;
  // the hinge is symmetric: e = 0.990099 - 0.45, 1 - 0.45.
  TwoPoses band;
  band.p2->Set(1.0, 0.0, 1.0);
  EdgeAccelerationGoal edge(band.p1, band.p2, band.dt, AccelerationLimits(),
                            0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {kV1 - kKink, 1.0 - kKink}));
  // Into a goal velocity of 2 m/s: a = 2 - 0.990099.
  edge.SetGoalVelocity(2.0, 1.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {2.0 - kV1 - kKink, 0.0}));
  // The goal edge measures goal minus band, the start edge band minus
  // start: the same pair of numbers gives opposite accelerations.
  EdgeAccelerationStart start(band.p1, band.p2, band.dt, AccelerationLimits(),
                              2.0, 1.0);
  EXPECT_TRUE(testing::ErrorNear(start, {2.0 - kV1 - kKink, 0.0}));
}

TEST(EdgeAccelerationGoal, JacobianMatchesNumeric) {
  TwoPoses band;
  EdgeAccelerationGoal edge(band.p1, band.p2, band.dt, AccelerationLimits(),
                            0.3, -0.2);
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      edge, SampleTwoPoses,
      [](const EdgeBase& e) {
        // (goal - v) / dT has its kinks where (v - goal) / dT has them.
        return IntervalIsSmooth(e, 0, 1) &&
               testing::StencilStaysInOneRegion(e, [](const EdgeBase& x) {
                 return StartRegions(x, 0.3, -0.2);
               });
      },
      100, 35, kPrecision));
}

TEST(EdgeAccelerationGoal, FiniteAtDegenerateInputs) {
  TwoPoses band;
  band.dt->set_dt(band.dt->min_dt());
  EdgeAccelerationGoal edge(band.p1, band.p2, band.dt, AccelerationLimits(),
                            0.0, 0.0);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  band.p2->Set(0.0, 0.0, -M_PI / 2);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

TEST(EdgeAcceleration, NegativeLimitsAreProgrammerErrors) {
  TwoPoses band;
  AccelerationLimits limits;
  limits.acc_lim_theta = -1.0;
  EXPECT_DEATH(
      EdgeAccelerationStart(band.p1, band.p2, band.dt, limits, 0.0, 0.0),
      "acc_lim_theta");
}

TEST(EdgeAcceleration, LinearizeSkipsOnlyAtRest) {
  ThreePoses band;
  EdgeAcceleration edge(band.p[0], band.p[1], band.p[2], band.dt[0], band.dt[1],
                        AccelerationLimits());
  EXPECT_TRUE(
      testing::HingeSkipIsExact(edge, testing::SampleSlowBand, 200, 62));
  TwoPoses two;
  EdgeAccelerationStart start(two.p1, two.p2, two.dt, AccelerationLimits(), 0.2,
                              0.1);
  EXPECT_TRUE(
      testing::HingeSkipIsExact(start, testing::SampleSlowBand, 200, 63));
  EdgeAccelerationGoal goal(two.p1, two.p2, two.dt, AccelerationLimits(), 0.2,
                            0.0);
  EXPECT_TRUE(
      testing::HingeSkipIsExact(goal, testing::SampleSlowBand, 200, 64));
}

TEST(EdgeAcceleration, HandWrittenJacobiansEqualAutodiff) {
  for (bool exact : {false, true}) {
    AccelerationLimits limits;
    limits.exact_arc_length = exact;
    ThreePoses band;
    EdgeAcceleration edge(band.p[0], band.p[1], band.p[2], band.dt[0],
                          band.dt[1], limits);
    edge.SetWeights({2.0, 3.0});
    EXPECT_TRUE(edge.HasAnalyticJacobian());
    EXPECT_TRUE(testing::BandEdgeJacobianEqualsAutodiff(edge, 91))
        << "exact_arc_length " << exact;
    TwoPoses two;
    EdgeAccelerationStart start(two.p1, two.p2, two.dt, limits, 0.2, -0.1);
    EXPECT_TRUE(testing::BandEdgeJacobianEqualsAutodiff(start, 93))
        << "exact_arc_length " << exact;
    EdgeAccelerationGoal goal(two.p1, two.p2, two.dt, limits, 0.1, 0.05);
    EXPECT_TRUE(testing::BandEdgeJacobianEqualsAutodiff(goal, 95))
        << "exact_arc_length " << exact;
  }
}

}  // namespace
}  // namespace mpteb
