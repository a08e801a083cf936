#include "tests/edge_test_kit.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>

#include "ceres/gradient_checker.h"
#include "ceres/numeric_diff_options.h"
#include "glog/logging.h"

namespace mpteb {
namespace testing {
namespace {

std::string DescribeValues(const EdgeBase& edge) {
  std::ostringstream out;
  out << edge.Name() << " at";
  for (const VertexBase* v : edge.vertices()) {
    out << " " << v->TypeName() << "(";
    for (int i = 0; i < v->Dimension(); ++i) {
      out << (i ? ", " : "") << v->data()[i];
    }
    out << ")";
  }
  return out.str();
}

// sqrt(w_i) of the edge's weights (scale 1), as EvaluateWeighted takes them.
std::vector<double> SqrtWeights(const EdgeBase& edge) {
  std::vector<double> sqrt_weights;
  for (double w : edge.weights()) sqrt_weights.push_back(std::sqrt(w));
  return sqrt_weights;
}

std::vector<const double*> ParameterPointers(const EdgeBase& edge) {
  std::vector<const double*> parameters;
  for (const VertexBase* v : edge.vertices()) parameters.push_back(v->data());
  return parameters;
}

// Storage for one evaluation of the edge: its residuals and one Jacobian
// block per vertex (row-major), every entry set to `fill`.
struct Evaluation {
  Evaluation(const EdgeBase& edge, double fill)
      : residuals(edge.NumResiduals(), fill) {
    for (int size : edge.ParameterBlockSizes()) {
      blocks.emplace_back(edge.NumResiduals() * size, fill);
      pointers.push_back(blocks.back().data());
    }
  }
  Evaluation(const Evaluation&) = delete;
  Evaluation& operator=(const Evaluation&) = delete;

  void FillBlocks(double value) {
    for (std::vector<double>& block : blocks) {
      std::fill(block.begin(), block.end(), value);
    }
  }

  std::vector<double> residuals;
  std::vector<std::vector<double>> blocks;
  std::vector<double*> pointers;  // into blocks
};

}  // namespace

::testing::AssertionResult JacobiansMatchNumeric(
    const EdgeBase& edge, const JacobianCheckOptions& options) {
  std::unique_ptr<ceres::CostFunction> cost = edge.MakeErrorFunction();
  std::vector<const ceres::Manifold*> manifolds;
  std::vector<const double*> parameters;
  for (const VertexBase* v : edge.vertices()) {
    manifolds.push_back(v->manifold());
    parameters.push_back(v->data());
  }
  ceres::NumericDiffOptions numeric_options;
  numeric_options.ridders_relative_initial_step_size = 1e-3;
  ceres::GradientChecker checker(cost.get(), &manifolds, numeric_options);
  ceres::GradientChecker::ProbeResults results;
  if (!checker.Probe(parameters.data(), options.relative_precision, &results)) {
    return ::testing::AssertionFailure()
           << "Jacobian mismatch for " << DescribeValues(edge)
           << ": max relative error " << results.maximum_relative_error
           << "\n"
           << results.error_log;
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult JacobiansMatchNumericAtRandomPoints(
    const EdgeBase& edge, const VertexSampler& sampler,
    const SmoothnessPredicate& is_smooth, int num_points, unsigned seed,
    const JacobianCheckOptions& options) {
  std::mt19937 rng(seed);
  int checked = 0;
  int draws = 0;
  while (checked < num_points && draws < 20 * num_points) {
    ++draws;
    sampler(edge.vertices().ToVector(), &rng);
    if (is_smooth && !is_smooth(edge)) continue;
    ::testing::AssertionResult result = JacobiansMatchNumeric(edge, options);
    if (!result) {
      return result << " (random point " << checked << ", seed " << seed
                    << ")";
    }
    ++checked;
  }
  if (2 * checked < num_points) {
    return ::testing::AssertionFailure()
           << edge.Name() << ": only " << checked << " of " << num_points
           << " random points were smooth; the sampler or predicate is off";
  }
  return ::testing::AssertionSuccess() << checked << " points checked";
}

::testing::AssertionResult ErrorIsZero(const EdgeBase& edge,
                                       double tolerance) {
  const std::vector<double> error = edge.ComputeError();
  for (size_t i = 0; i < error.size(); ++i) {
    if (!(std::abs(error[i]) <= tolerance)) {
      return ::testing::AssertionFailure()
             << DescribeValues(edge) << ": error[" << i << "] = " << error[i]
             << ", expected 0";
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult ErrorNear(const EdgeBase& edge,
                                     const std::vector<double>& expected,
                                     double tolerance) {
  const std::vector<double> error = edge.ComputeError();
  if (error.size() != expected.size()) {
    return ::testing::AssertionFailure()
           << edge.Name() << ": " << error.size() << " residuals, expected "
           << expected.size();
  }
  for (size_t i = 0; i < error.size(); ++i) {
    if (!(std::abs(error[i] - expected[i]) <= tolerance)) {
      return ::testing::AssertionFailure()
             << DescribeValues(edge) << ": error[" << i << "] = " << error[i]
             << ", expected " << expected[i] << " within " << tolerance;
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult ErrorAndJacobiansFinite(const EdgeBase& edge) {
  std::unique_ptr<ceres::CostFunction> cost = edge.MakeErrorFunction();
  const int num_residuals = cost->num_residuals();
  const std::vector<const double*> parameters = ParameterPointers(edge);
  Evaluation evaluation(edge, 0.0);
  const std::vector<double>& residuals = evaluation.residuals;
  const std::vector<std::vector<double>>& jacobians = evaluation.blocks;
  if (!cost->Evaluate(parameters.data(), evaluation.residuals.data(),
                      evaluation.pointers.data())) {
    return ::testing::AssertionFailure()
           << DescribeValues(edge) << ": evaluation failed";
  }
  for (int r = 0; r < num_residuals; ++r) {
    if (!std::isfinite(residuals[r])) {
      return ::testing::AssertionFailure()
             << DescribeValues(edge) << ": error[" << r << "] = "
             << residuals[r];
    }
  }
  for (size_t b = 0; b < jacobians.size(); ++b) {
    for (size_t k = 0; k < jacobians[b].size(); ++k) {
      if (!std::isfinite(jacobians[b][k])) {
        return ::testing::AssertionFailure()
               << DescribeValues(edge) << ": Jacobian of block " << b
               << " entry " << k << " = " << jacobians[b][k];
      }
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult AnalyticJacobianEqualsAutodiff(
    const EdgeBase& edge) {
  if (!edge.HasAnalyticJacobian()) {
    return ::testing::AssertionFailure()
           << edge.Name() << " has no hand-written Jacobian";
  }
  const int m = edge.NumResiduals();
  const std::vector<double> sqrt_weights = SqrtWeights(edge);
  const std::vector<const double*> parameters = ParameterPointers(edge);
  Evaluation analytic(edge, std::nan(""));
  Evaluation autodiff(edge, std::nan(""));
  const bool analytic_ok = edge.EvaluateWeighted(
      sqrt_weights.data(), parameters.data(), analytic.residuals.data(),
      analytic.pointers.data());
  const std::unique_ptr<ceres::CostFunction> cost = edge.MakeCostFunction();
  const bool autodiff_ok = cost->Evaluate(
      parameters.data(), autodiff.residuals.data(), autodiff.pointers.data());
  if (analytic_ok != autodiff_ok) {
    return ::testing::AssertionFailure()
           << DescribeValues(edge) << ": hand-written evaluation "
           << (analytic_ok ? "succeeded" : "failed") << ", autodiff "
           << (autodiff_ok ? "succeeded" : "failed");
  }
  auto differ = [&](const char* what, double a, double b) {
    std::ostringstream out;
    out.precision(17);
    out << DescribeValues(edge) << ": " << what << " hand-written " << a
        << " != autodiff " << b;
    return ::testing::AssertionFailure() << out.str();
  };
  for (int i = 0; i < m; ++i) {
    if (!(analytic.residuals[i] == autodiff.residuals[i])) {
      return differ(("residual " + std::to_string(i)).c_str(),
                    analytic.residuals[i], autodiff.residuals[i]);
    }
  }
  for (size_t k = 0; k < analytic.blocks.size(); ++k) {
    for (size_t c = 0; c < analytic.blocks[k].size(); ++c) {
      if (!(analytic.blocks[k][c] == autodiff.blocks[k][c])) {
        return differ(("Jacobian block " + std::to_string(k) + " entry " +
                       std::to_string(c))
                          .c_str(),
                      analytic.blocks[k][c], autodiff.blocks[k][c]);
      }
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult AnalyticJacobianEqualsAutodiffAtRandomPoints(
    const EdgeBase& edge, const VertexSampler& sampler, int num_points,
    unsigned seed) {
  std::mt19937 rng(seed);
  for (int p = 0; p < num_points; ++p) {
    sampler(edge.vertices().ToVector(), &rng);
    ::testing::AssertionResult result = AnalyticJacobianEqualsAutodiff(edge);
    if (!result) {
      return result << " (random point " << p << ", seed " << seed << ")";
    }
  }
  return ::testing::AssertionSuccess() << num_points << " points checked";
}

::testing::AssertionResult HingeSkipIsExact(const EdgeBase& edge,
                                            const VertexSampler& sampler,
                                            int num_points, unsigned seed) {
  const int m = edge.NumResiduals();
  const std::vector<double> sqrt_weights = SqrtWeights(edge);
  const std::vector<const double*> parameters = ParameterPointers(edge);
  // Full evaluation, and Linearize's into storage pre-filled with NaN so
  // that a Jacobian it should have written and did not shows.
  Evaluation full_evaluation(edge, 0.0);
  Evaluation lin_evaluation(edge, 0.0);
  std::vector<std::vector<double>>& full = full_evaluation.blocks;
  std::vector<std::vector<double>>& lin = lin_evaluation.blocks;
  std::vector<double>& full_r = full_evaluation.residuals;
  std::vector<double>& lin_r = lin_evaluation.residuals;
  std::mt19937 rng(seed);
  int zero = 0;
  int active = 0;
  for (int p = 0; p < num_points; ++p) {
    sampler(edge.vertices().ToVector(), &rng);
    if (!edge.EvaluateWeighted(sqrt_weights.data(), parameters.data(),
                               full_r.data(),
                               full_evaluation.pointers.data())) {
      return ::testing::AssertionFailure()
             << DescribeValues(edge) << ": evaluation failed";
    }
    lin_evaluation.FillBlocks(std::nan(""));
    const EdgeBase::Linearization done =
        edge.Linearize(sqrt_weights.data(), parameters.data(), lin_r.data(),
                       lin_evaluation.pointers.data());
    bool all_zero = true;
    for (int i = 0; i < m; ++i) all_zero = all_zero && full_r[i] == 0.0;
    if (all_zero) {
      ++zero;
      for (size_t k = 0; k < full.size(); ++k) {
        for (size_t c = 0; c < full[k].size(); ++c) {
          if (full[k][c] != 0.0) {
            return ::testing::AssertionFailure()
                   << DescribeValues(edge) << ": every residual 0 but "
                   << "Jacobian block " << k << " entry " << c << " = "
                   << full[k][c] << ": not a hinge";
          }
        }
      }
      if (done != EdgeBase::Linearization::kZeroJacobian) {
        return ::testing::AssertionFailure()
               << DescribeValues(edge)
               << ": every residual 0 but Linearize did not skip (does the "
                  "functor declare kHinge?)";
      }
      continue;
    }
    ++active;
    if (done != EdgeBase::Linearization::kEvaluated ||
        std::memcmp(full_r.data(), lin_r.data(), m * sizeof(double)) != 0) {
      return ::testing::AssertionFailure()
             << DescribeValues(edge)
             << ": Linearize's residuals differ from EvaluateWeighted's";
    }
    for (size_t k = 0; k < full.size(); ++k) {
      if (std::memcmp(full[k].data(), lin[k].data(),
                      full[k].size() * sizeof(double)) != 0) {
        return ::testing::AssertionFailure()
               << DescribeValues(edge) << ": Linearize's Jacobian block " << k
               << " differs from EvaluateWeighted's";
      }
    }
  }
  if (10 * zero < num_points || 10 * active < num_points) {
    return ::testing::AssertionFailure()
           << edge.Name() << ": " << zero << " points at rest and " << active
           << " active of " << num_points
           << "; the sampler should straddle the hinges";
  }
  return ::testing::AssertionSuccess()
         << zero << " points at rest, " << active << " active";
}

void SamplePose(VertexBase* pose, std::mt19937* rng, double half_width) {
  CHECK_EQ(pose->Dimension(), 3);
  std::uniform_real_distribution<double> xy(-half_width, half_width);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  pose->data()[0] = xy(*rng);
  pose->data()[1] = xy(*rng);
  pose->data()[2] = angle(*rng);
}

void SampleTimeDiff(VertexBase* dt, std::mt19937* rng, double min,
                    double max) {
  CHECK_EQ(dt->Dimension(), 1);
  std::uniform_real_distribution<double> value(min, max);
  dt->data()[0] = value(*rng);
}

void SampleHuman(VertexBase* human, std::mt19937* rng, double half_width) {
  CHECK_EQ(human->Dimension(), 2);
  std::uniform_real_distribution<double> xy(-half_width, half_width);
  human->data()[0] = xy(*rng);
  human->data()[1] = xy(*rng);
}

void SampleAll(const std::vector<VertexBase*>& vertices, std::mt19937* rng) {
  for (VertexBase* v : vertices) {
    const std::string type = v->TypeName();
    if (type == "pose") {
      SamplePose(v, rng);
    } else if (type == "time_diff") {
      SampleTimeDiff(v, rng);
    } else if (type == "human") {
      SampleHuman(v, rng);
    } else {
      LOG(FATAL) << "no sampler for vertex type " << type;
    }
  }
}

}  // namespace testing
}  // namespace mpteb
