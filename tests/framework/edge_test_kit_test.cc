// The kit must fail on a wrong Jacobian, or every edge test that uses it
// proves nothing.

#include "tests/edge_test_kit.h"

#include "ceres/jet.h"
#include "framework/edge.h"
#include "framework/graph.h"
#include "gtest/gtest.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {
namespace {

// x^2 with a deliberately wrong derivative for Jets: d/dx reported as 1
// instead of 2x.  Plain doubles get the right value, so only the Jacobian
// is broken.
inline double BrokenSquare(double x) { return x * x; }
template <typename T, int N>
ceres::Jet<T, N> BrokenSquare(const ceres::Jet<T, N>& x) {
  return ceres::Jet<T, N>(x.a * x.a, x.v);
}

struct BrokenCost {
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = BrokenSquare(pose[0]);
    return true;
  }
};

struct GoodCost {
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = pose[0] * pose[0];
    return true;
  }
};

template <typename Cost>
class OnePoseEdge final : public Edge<Cost, 1, VertexPose> {
 public:
  explicit OnePoseEdge(VertexPose* pose) : Edge<Cost, 1, VertexPose>(Cost{}, pose) {}
  const char* Name() const override { return "test_edge"; }
  const char* Group() const override { return "test"; }
};

// x / 3 with its derivative by hand.  Jets form the quotient as
// x * (1 / 3); kRounded writes x / 3 instead, which differs from it in the
// last bit for many x: the exact comparison must see that.
template <bool kRounded>
struct ThirdCost {
  static constexpr bool kAnalyticJacobian = true;
  bool AnalyticJacobianApplies() const { return true; }
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = pose[0] / T(3.0);
    return true;
  }
  bool Evaluate(double const* const* parameters, double* residual,
                double** jacobians) const {
    const double x = parameters[0][0];
    residual[0] = kRounded ? x / 3.0 : x * (1.0 / 3.0);
    if (jacobians[0] != nullptr) {
      jacobians[0][0] = 1.0 / 3.0;
      jacobians[0][1] = 0.0;
      jacobians[0][2] = 0.0;
    }
    return true;
  }
};

TEST(EdgeTestKit, HandWrittenJacobianMustEqualAutodiffExactly) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(1.5, 0.0, 0.0);
  auto sampler = [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
    testing::SamplePose(v[0], rng);
  };
  OnePoseEdge<ThirdCost<false>> exact(pose);
  EXPECT_TRUE(exact.HasAnalyticJacobian());
  EXPECT_TRUE(testing::AnalyticJacobianEqualsAutodiffAtRandomPoints(
      exact, sampler, 200, 3));
  OnePoseEdge<ThirdCost<true>> rounded(pose);
  EXPECT_FALSE(testing::AnalyticJacobianEqualsAutodiffAtRandomPoints(
      rounded, sampler, 200, 3));
  // An edge without hand-written Jacobians is refused, not passed.
  OnePoseEdge<GoodCost> autodiff_only(pose);
  EXPECT_FALSE(autodiff_only.HasAnalyticJacobian());
  EXPECT_FALSE(testing::AnalyticJacobianEqualsAutodiff(autodiff_only));
}

TEST(EdgeTestKit, CatchesAWrongJacobian) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(1.5, 0.0, 0.0);
  OnePoseEdge<BrokenCost> broken(pose);
  EXPECT_FALSE(testing::JacobiansMatchNumeric(broken));
  EXPECT_FALSE(testing::JacobiansMatchNumericAtRandomPoints(
      broken, [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SamplePose(v[0], rng);
      },
      // x in (0.4, 0.6) is the only place 2x is near 1; stay away from it.
      [](const EdgeBase& e) {
        return std::abs(e.vertex(0)->data()[0] - 0.5) > 0.2;
      },
      20, 1));
}

TEST(EdgeTestKit, PassesTheCorrectJacobian) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(1.5, 0.0, 0.0);
  OnePoseEdge<GoodCost> good(pose);
  EXPECT_TRUE(testing::JacobiansMatchNumeric(good));
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      good, [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SamplePose(v[0], rng);
      },
      nullptr, 20, 1));
}

TEST(EdgeTestKit, ValueChecksReportMismatches) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(2.0, 0.0, 0.0);
  OnePoseEdge<GoodCost> edge(pose);
  EXPECT_TRUE(testing::ErrorNear(edge, {4.0}));
  EXPECT_FALSE(testing::ErrorNear(edge, {4.1}));
  EXPECT_FALSE(testing::ErrorIsZero(edge));
  pose->Set(0.0, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

TEST(EdgeTestKit, ComplainsWhenThePredicateRejectsEverything) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(1.5, 0.0, 0.0);
  OnePoseEdge<GoodCost> good(pose);
  EXPECT_FALSE(testing::JacobiansMatchNumericAtRandomPoints(
      good, [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SamplePose(v[0], rng);
      },
      [](const EdgeBase&) { return false; }, 10, 1));
}

// max(x, 0) declared a hinge, rightly; x declared a hinge wrongly (its
// residual is 0 at x = 0 with slope 1); max(x, 0) with the declaration
// forgotten.
struct TrueHingeCost {
  static constexpr bool kHinge = true;
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = pose[0] > T(0.0) ? pose[0] : T(0.0);
    return true;
  }
};

// y with its value taken away and its derivative kept: 0 with slope 1.
inline double ZeroWithSlope(double) { return 0.0; }
template <typename T, int N>
ceres::Jet<T, N> ZeroWithSlope(const ceres::Jet<T, N>& y) {
  return ceres::Jet<T, N>(T(0.0), y.v);
}

struct FalseHingeCost {
  static constexpr bool kHinge = true;
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = pose[0] > T(0.0) ? pose[0] : T(0.0);
    // Where the first residual rests this one is 0 too, but not its slope.
    residual[1] = pose[0] > T(0.0) ? T(0.0) : ZeroWithSlope(pose[1]);
    return true;
  }
};

struct UndeclaredHingeCost {
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = pose[0] > T(0.0) ? pose[0] : T(0.0);
    return true;
  }
};

template <typename Cost, int kResiduals>
class HingeEdge final : public Edge<Cost, kResiduals, VertexPose> {
 public:
  explicit HingeEdge(VertexPose* pose)
      : Edge<Cost, kResiduals, VertexPose>(Cost{}, pose) {}
  const char* Name() const override { return "test_hinge"; }
  const char* Group() const override { return "test"; }
};

void SampleSignedX(const std::vector<VertexBase*>& v, std::mt19937* rng) {
  testing::SamplePose(v[0], rng);
}

TEST(EdgeTestKit, HingeSkipChecksTheDeclaration) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>();
  HingeEdge<TrueHingeCost, 1> hinge(pose);
  EXPECT_TRUE(testing::HingeSkipIsExact(hinge, SampleSignedX, 50, 3));
  // At rest Linearize skips, and says so.
  pose->Set(-1.0, 0.0, 0.0);
  double sqrt_weight = 1.0, residual = 1.0, jacobian[3] = {7, 7, 7};
  const double* parameters[1] = {pose->data()};
  double* jacobians[1] = {jacobian};
  EXPECT_EQ(hinge.Linearize(&sqrt_weight, parameters, &residual, jacobians),
            EdgeBase::Linearization::kZeroJacobian);
  EXPECT_EQ(residual, 0.0);
  EXPECT_EQ(jacobian[0], 7.0);  // untouched

  // A residual 0 with a nonzero Jacobian: the kit must catch the false
  // declaration.
  HingeEdge<FalseHingeCost, 2> wrong(pose);
  EXPECT_FALSE(testing::HingeSkipIsExact(wrong, SampleSignedX, 50, 3));
  // A hinge left undeclared is never skipped: the kit reports it.
  HingeEdge<UndeclaredHingeCost, 1> undeclared(pose);
  EXPECT_FALSE(testing::HingeSkipIsExact(undeclared, SampleSignedX, 50, 3));
  EXPECT_EQ(
      undeclared.Linearize(&sqrt_weight, parameters, &residual, jacobians),
      EdgeBase::Linearization::kEvaluated);
}

}  // namespace
}  // namespace mpteb
