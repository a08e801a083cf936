#include "edges/edge_kinematics_car_like.h"

#include <cmath>
#include <random>
#include <vector>

#include "framework/geometry.h"
#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

struct TwoPoses {
  Graph graph;
  VertexPose* p1 = graph.AddVertex<VertexPose>();
  VertexPose* p2 = graph.AddVertex<VertexPose>();
};

// Puts the poses on a circle of radius r about (0, r), tangent headings,
// from angle a to angle b (counter-clockwise for b > a).
void OnArc(double r, double a, double b, TwoPoses* band) {
  band->p1->Set(r * std::sin(a), r - r * std::cos(a), a);
  band->p2->Set(r * std::sin(b), r - r * std::cos(b), b);
}

TEST(EdgeKinematicsCarLike, ZeroOnAWideArcAndStraight) {
  TwoPoses band;
  EdgeKinematicsCarLike edge(band.p1, band.p2, 1.0);
  // Radius 2 >= 1.
  OnArc(2.0, 0.1, 0.4, &band);
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-15));
  // Straight: the heading difference exactly 0, r infinite.
  band.p1->Set(0.0, 0.0, 0.5);
  band.p2->Set(std::cos(0.5), std::sin(0.5), 0.5);
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-15));
  // Reversing along the wide arc is allowed.
  OnArc(2.0, 0.4, 0.1, &band);
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-15));
}

TEST(EdgeKinematicsCarLike, PenalisesATightArc) {
  TwoPoses band;
  EdgeKinematicsCarLike edge(band.p1, band.p2, 1.0);
  // Radius 0.5 < 1: the chord over 2 sin(dth / 2) is the radius exactly,
  // e_1 = 1 - 0.5.
  OnArc(0.5, 0.1, 0.7, &band);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 0.5}, 1e-12));
  // Clockwise and backwards the same.
  OnArc(0.5, 0.7, 0.1, &band);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 0.5}, 1e-12));
  // A half turn of radius 0.3: chord 0.6, 2 sin(pi / 2) = 2, r = 0.3.
  OnArc(0.3, -M_PI / 2, M_PI / 2 - 1e-9, &band);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 0.7}, 1e-9));
  // Turning on the spot: r = SafeNorm(0) / 2 sin(0.25) ~ 1e-9, e_1 ~ 1.
  band.p1->Set(0.0, 0.0, 0.0);
  band.p2->Set(0.0, 0.0, 0.5);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 1.0}, 1e-8));
}

TEST(EdgeKinematicsCarLike, ZeroTurningRadiusNeverPenalises) {
  TwoPoses band;
  EdgeKinematicsCarLike edge(band.p1, band.p2, 0.0);
  band.p2->Set(0.0, 0.0, 1.0);
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

constexpr double kMinRadius = 0.8;

// The kinks: the radius against its bound, the sign of the heading change
// (|sin(dth / 2)|) and its wrap.
std::vector<int> CarLikeRegions(const EdgeBase& edge) {
  const double* a = edge.vertex(0)->data();
  const double* b = edge.vertex(1)->data();
  const double turn = NormalizeAngle(b[2] - a[2]);
  const double chord = std::hypot(b[0] - a[0], b[1] - a[1]);
  return {testing::Side(chord, 2.0 * std::abs(std::sin(turn / 2)) * kMinRadius),
          testing::Side(turn, 0.0), testing::WrapBranch(b[2] - a[2])};
}

TEST(EdgeKinematicsCarLike, JacobianMatchesNumeric) {
  TwoPoses band;
  EdgeKinematicsCarLike edge(band.p1, band.p2, kMinRadius);
  // Steps up to 0.6 m with turns up to 2 rad: tight and wide arcs.
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        std::uniform_real_distribution<double> step(-0.6, 0.6);
        std::uniform_real_distribution<double> turn(-2.0, 2.0);
        testing::SamplePose(v[0], rng);
        v[1]->data()[0] = v[0]->data()[0] + step(*rng);
        v[1]->data()[1] = v[0]->data()[1] + step(*rng);
        v[1]->data()[2] = NormalizeAngle(v[0]->data()[2] + turn(*rng));
      },
      [](const EdgeBase& e) {
        const double* a = e.vertex(0)->data();
        const double* b = e.vertex(1)->data();
        // Coincident positions make the chord a cone.
        return std::hypot(b[0] - a[0], b[1] - a[1]) > 0.15 &&
               testing::StencilStaysInOneRegion(e, CarLikeRegions);
      },
      100, 43));
}

TEST(EdgeKinematicsCarLike, FiniteAtDegenerateInputs) {
  TwoPoses band;
  EdgeKinematicsCarLike edge(band.p1, band.p2, 1.0);
  // Coincident poses, heading difference exactly 0.
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  // Coincident positions, turned; a half turn in place.
  band.p2->Set(0.0, 0.0, 0.3);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  band.p2->Set(0.0, 0.0, M_PI);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  // A move with exactly no turn.
  band.p2->Set(0.5, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

TEST(EdgeKinematicsCarLike, NegativeRadiusIsAProgrammerError) {
  TwoPoses band;
  EXPECT_DEATH(EdgeKinematicsCarLike(band.p1, band.p2, -1.0),
               "min_turning_radius");
}

}  // namespace
}  // namespace mpteb
