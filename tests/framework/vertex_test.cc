#include <cmath>
#include <limits>

#include "ceres/manifold_test_utils.h"
#include "gtest/gtest.h"
#include "vertices/vertex_factory.h"
#include "vertices/vertex_human.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {
namespace {

TEST(VertexPose, ManifoldInvariantsHold) {
  // Ceres' invariant macro names its matchers unqualified.
  using namespace ceres;  // NOLINT(build/namespaces)
  const ceres::Manifold& manifold = *VertexPose().manifold();
  constexpr double kTolerance = 1e-9;
  // Points and steps in the ranges the planner uses, including headings near
  // the +-pi seam where the wrap matters.
  const double points[][3] = {
      {0, 0, 0}, {1.5, -2, 3.1}, {-4, 0.3, -3.1}, {2, 2, 3.0}};
  const double deltas[][3] = {
      {0, 0, 0}, {0.1, -0.2, 0.3}, {-1, 2, 0.2}, {0.5, 0.5, -0.3}};
  for (const auto& p : points) {
    for (const auto& d : deltas) {
      const Eigen::Vector3d x(p[0], p[1], p[2]);
      const Eigen::Vector3d delta(d[0], d[1], d[2]);
      Eigen::Vector3d y;
      ASSERT_TRUE(manifold.Plus(x.data(), delta.data(), y.data()));
      EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, kTolerance);
    }
  }
}

TEST(VertexPose, PlusWrapsHeadingAndMinusTakesShortestWay) {
  const ceres::Manifold& manifold = *VertexPose().manifold();
  const double x[3] = {1, 2, 3.0};
  const double delta[3] = {0.5, -0.5, 0.5};
  double y[3];
  ASSERT_TRUE(manifold.Plus(x, delta, y));
  EXPECT_DOUBLE_EQ(y[0], 1.5);
  EXPECT_DOUBLE_EQ(y[1], 1.5);
  EXPECT_NEAR(y[2], 3.5 - 2 * M_PI, 1e-12);
  double back[3];
  ASSERT_TRUE(manifold.Minus(y, x, back));
  EXPECT_NEAR(back[2], 0.5, 1e-12);
}

TEST(VertexPose, SetWrapsTheta) {
  VertexPose pose(1.0, 2.0, 3 * M_PI);
  EXPECT_NEAR(pose.theta(), M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(pose.x(), 1.0);
  EXPECT_EQ(pose.position(), Eigen::Vector2d(1.0, 2.0));
}

TEST(VertexTimeDiff, StaysAboveItsMinimumThroughTheManifold) {
  VertexTimeDiff dt(0.3, 0.02);
  EXPECT_DOUBLE_EQ(dt.dt(), 0.3);
  EXPECT_DOUBLE_EQ(dt.min_dt(), 0.02);
  // No Ceres bound: the manifold keeps dT above the minimum.
  EXPECT_FALSE(dt.HasBounds());
  const ceres::Manifold& manifold = *dt.manifold();
  double x = 0.3;
  for (double step : {-0.5, -10.0, -1e6}) {
    double y;
    ASSERT_TRUE(manifold.Plus(&x, &step, &y));
    // Far steps underflow onto the bound itself, never below it.
    EXPECT_GE(y, 0.02) << step;
    EXPECT_LE(y, x) << step;
    x = y;
  }
  // Upward steps are Euclidean.
  const double up = 0.25;
  double y;
  ASSERT_TRUE(manifold.Plus(&x, &up, &y));
  EXPECT_DOUBLE_EQ(y, x + 0.25);
  EXPECT_DEATH(dt.set_dt(0.01), "below its bound");
  EXPECT_DEATH(VertexTimeDiff(0.3, 0.0), "min_dt");
}

TEST(VertexTimeDiff, ManifoldInvariantsHold) {
  using namespace ceres;  // NOLINT(build/namespaces)
  const LowerBoundManifold manifold(0.02);
  for (double point : {0.1, 0.3, 2.0}) {
    const double gap = point - 0.02;
    // Downward steps of a few gaps: beyond ~700 gaps exp() underflows and
    // Minus can no longer recover the step.
    for (double step : {-3.0 * gap, -0.5 * gap, 0.0, 0.01, 0.7}) {
      Vector x(1), delta(1), y(1);
      x[0] = point;
      delta[0] = step;
      ASSERT_TRUE(manifold.Plus(x.data(), delta.data(), y.data()));
      // Plus is C1, not C2, at delta = 0 (its slope is exactly 1 from both
      // sides), so Ceres' central differences there carry an error that
      // grows like 1 / gap (1e-4 measured at gap 0.01): hence gaps of 0.08
      // and more and a 1e-4 tolerance.
      EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, 1e-4);
    }
  }
}

TEST(VertexTimeDiff, FiniteAtTheBound) {
  const LowerBoundManifold manifold(0.02);
  const double x = 0.02, y = 0.02, step = -1.0;
  double out;
  ASSERT_TRUE(manifold.Plus(&x, &step, &out));
  EXPECT_GE(out, 0.02);
  ASSERT_TRUE(manifold.Minus(&y, &x, &out));
  EXPECT_TRUE(std::isfinite(out));
}

TEST(VertexHuman, IsFixedDataWithIdentity) {
  VertexHuman human(1.0, -2.0, /*person_id=*/7, /*time=*/1.2, /*sample=*/2);
  EXPECT_TRUE(human.fixed());
  EXPECT_EQ(human.person_id(), 7);
  EXPECT_DOUBLE_EQ(human.time(), 1.2);
  EXPECT_EQ(human.sample(), 2);
  EXPECT_EQ(human.position(), Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(human.manifold(), nullptr);
}

TEST(VertexFactory, CreatesEveryTypeByName) {
  for (const std::string& name : VertexTypeNames()) {
    const std::unique_ptr<VertexBase> v = CreateVertex(name);
    EXPECT_EQ(std::string(v->TypeName()), name);
  }
  EXPECT_EQ(CreateVertex("pose")->Dimension(), 3);
  EXPECT_EQ(CreateVertex("time_diff")->Dimension(), 1);
  EXPECT_EQ(CreateVertex("human")->Dimension(), 2);
  EXPECT_DEATH(CreateVertex("bogus"), "unknown vertex type");
}

}  // namespace
}  // namespace mpteb
