#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "ceres/cost_function.h"
#include "framework/edge.h"
#include "gtest/gtest.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {
namespace {

// Two residuals over a pose and a time difference, nonlinear in all four.
struct TwoResidualFunctor {
  template <typename T>
  bool operator()(const T* pose, const T* dt, T* residuals) const {
    residuals[0] = pose[0] * pose[1] - dt[0] * dt[0];
    residuals[1] = sin(pose[2]) * dt[0] + pose[0] * offset;
    return true;
  }
  double offset = 0.5;
};

class FunctorEdge
    : public Edge<TwoResidualFunctor, 2, VertexPose, VertexTimeDiff> {
 public:
  using Edge::Edge;
  const char* Name() const override { return "two_residuals"; }
  const char* Group() const override { return "test"; }
};

// The same error through EdgeBase's default EvaluateWeighted (an edge that
// is not an Edge<>, e.g. one written against ceres::CostFunction).
class CostFunctionEdge : public EdgeBase {
 public:
  CostFunctionEdge(VertexPose* pose, VertexTimeDiff* dt)
      : EdgeBase({pose, dt}, 2) {}
  const char* Name() const override { return "two_residuals_by_hand"; }
  const char* Group() const override { return "test"; }
  std::vector<int> ParameterBlockSizes() const override { return {3, 1}; }
  std::unique_ptr<ceres::CostFunction> MakeErrorFunction() const override {
    return std::make_unique<
        ceres::AutoDiffCostFunction<TwoResidualFunctor, 2, 3, 1>>(
        new TwoResidualFunctor);
  }
  void ComputeError(double* error) const override {
    TwoResidualFunctor()(vertices()[0]->data(), vertices()[1]->data(), error);
  }

 protected:
  std::unique_ptr<ceres::CostFunction> MakeWeightedCostFunction(
      const std::vector<double>& weights, double scale) const override {
    using Weighted = internal::WeightedFunctor<TwoResidualFunctor, 2>;
    const std::array<double, 2> w = {std::sqrt(weights[0] * scale),
                                     std::sqrt(weights[1] * scale)};
    return std::make_unique<ceres::AutoDiffCostFunction<Weighted, 2, 3, 1>>(
        new Weighted(TwoResidualFunctor(), w));
  }
};

// EvaluateWeighted against the ceres::CostFunction of the same edge:
// residuals and both Jacobians, with and without Jacobians, and with the
// Jacobian of one block not requested.
void ExpectSameAsCostFunction(const EdgeBase& edge, double scale) {
  const std::unique_ptr<ceres::CostFunction> cost =
      edge.MakeCostFunction(scale);
  std::vector<double> sqrt_weights;
  for (double w : edge.weights()) sqrt_weights.push_back(std::sqrt(w * scale));
  const double* parameters[2] = {edge.vertices()[0]->data(),
                                 edge.vertices()[1]->data()};
  double r_expected[2], r[2];
  double j0_expected[6], j1_expected[2], j0[6], j1[2];
  double* jacobians_expected[2] = {j0_expected, j1_expected};
  double* jacobians[2] = {j0, j1};
  ASSERT_TRUE(cost->Evaluate(parameters, r_expected, jacobians_expected));
  ASSERT_TRUE(
      edge.EvaluateWeighted(sqrt_weights.data(), parameters, r, jacobians));
  for (int i = 0; i < 2; ++i) EXPECT_DOUBLE_EQ(r[i], r_expected[i]) << i;
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(j0[i], j0_expected[i]) << i;
  for (int i = 0; i < 2; ++i) EXPECT_DOUBLE_EQ(j1[i], j1_expected[i]) << i;

  double r_only[2];
  ASSERT_TRUE(
      edge.EvaluateWeighted(sqrt_weights.data(), parameters, r_only, nullptr));
  for (int i = 0; i < 2; ++i) EXPECT_DOUBLE_EQ(r_only[i], r_expected[i]);

  double j1_only[2] = {-7.0, -7.0};
  double* partial[2] = {nullptr, j1_only};
  ASSERT_TRUE(
      edge.EvaluateWeighted(sqrt_weights.data(), parameters, r_only, partial));
  for (int i = 0; i < 2; ++i) EXPECT_DOUBLE_EQ(j1_only[i], j1_expected[i]);
}

TEST(EdgeEvaluateWeighted, MatchesTheCostFunction) {
  VertexPose pose(0.7, -1.3, 0.4);
  VertexTimeDiff dt(0.35);
  FunctorEdge edge(TwoResidualFunctor(), &pose, &dt);
  edge.SetWeights({4.0, 0.25});
  ExpectSameAsCostFunction(edge, 1.0);
  ExpectSameAsCostFunction(edge, 3.0);
  // A weight of zero zeroes its residual and Jacobian row.
  edge.SetWeights({0.0, 2.0});
  ExpectSameAsCostFunction(edge, 1.0);
}

TEST(EdgeEvaluateWeighted, DefaultPathMatchesTheCostFunction) {
  VertexPose pose(0.7, -1.3, 0.4);
  VertexTimeDiff dt(0.35);
  CostFunctionEdge edge(&pose, &dt);
  edge.SetWeights({4.0, 0.25});
  ExpectSameAsCostFunction(edge, 2.0);
}

}  // namespace
}  // namespace mpteb
