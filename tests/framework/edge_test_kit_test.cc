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

}  // namespace
}  // namespace mpteb
