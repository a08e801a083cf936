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
  const std::vector<int32_t>& sizes = cost->parameter_block_sizes();
  std::vector<const double*> parameters;
  for (const VertexBase* v : edge.vertices()) parameters.push_back(v->data());
  std::vector<double> residuals(num_residuals);
  std::vector<std::vector<double>> jacobians(sizes.size());
  std::vector<double*> jacobian_ptrs;
  for (size_t i = 0; i < sizes.size(); ++i) {
    jacobians[i].resize(num_residuals * sizes[i]);
    jacobian_ptrs.push_back(jacobians[i].data());
  }
  if (!cost->Evaluate(parameters.data(), residuals.data(),
                      jacobian_ptrs.data())) {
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
  std::vector<double> sqrt_weights;
  for (double w : edge.weights()) sqrt_weights.push_back(std::sqrt(w));
  const std::vector<int> sizes = edge.ParameterBlockSizes();
  std::vector<const double*> parameters;
  for (const VertexBase* v : edge.vertices()) parameters.push_back(v->data());
  std::vector<std::vector<double>> analytic(sizes.size()),
      autodiff(sizes.size());
  std::vector<double*> analytic_ptrs, autodiff_ptrs;
  for (size_t k = 0; k < sizes.size(); ++k) {
    analytic[k].assign(m * sizes[k], std::nan(""));
    autodiff[k].assign(m * sizes[k], std::nan(""));
    analytic_ptrs.push_back(analytic[k].data());
    autodiff_ptrs.push_back(autodiff[k].data());
  }
  std::vector<double> analytic_r(m, std::nan("")), autodiff_r(m, std::nan(""));
  const bool analytic_ok =
      edge.EvaluateWeighted(sqrt_weights.data(), parameters.data(),
                            analytic_r.data(), analytic_ptrs.data());
  const std::unique_ptr<ceres::CostFunction> cost = edge.MakeCostFunction();
  const bool autodiff_ok = cost->Evaluate(parameters.data(), autodiff_r.data(),
                                          autodiff_ptrs.data());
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
    if (!(analytic_r[i] == autodiff_r[i])) {
      return differ(("residual " + std::to_string(i)).c_str(), analytic_r[i],
                    autodiff_r[i]);
    }
  }
  for (size_t k = 0; k < sizes.size(); ++k) {
    for (size_t c = 0; c < analytic[k].size(); ++c) {
      if (!(analytic[k][c] == autodiff[k][c])) {
        return differ(("Jacobian block " + std::to_string(k) + " entry " +
                       std::to_string(c))
                          .c_str(),
                      analytic[k][c], autodiff[k][c]);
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
  std::vector<double> sqrt_weights;
  for (double w : edge.weights()) sqrt_weights.push_back(std::sqrt(w));
  const std::vector<int> sizes = edge.ParameterBlockSizes();
  std::vector<const double*> parameters;
  for (const VertexBase* v : edge.vertices()) parameters.push_back(v->data());
  // Full evaluation, and Linearize's into storage pre-filled with NaN so
  // that a Jacobian it should have written and did not shows.
  std::vector<std::vector<double>> full(sizes.size()), lin(sizes.size());
  std::vector<double*> full_ptrs, lin_ptrs;
  for (size_t k = 0; k < sizes.size(); ++k) {
    full[k].resize(m * sizes[k]);
    lin[k].resize(m * sizes[k]);
    full_ptrs.push_back(full[k].data());
    lin_ptrs.push_back(lin[k].data());
  }
  std::vector<double> full_r(m), lin_r(m);
  std::mt19937 rng(seed);
  int zero = 0;
  int active = 0;
  for (int p = 0; p < num_points; ++p) {
    sampler(edge.vertices().ToVector(), &rng);
    if (!edge.EvaluateWeighted(sqrt_weights.data(), parameters.data(),
                               full_r.data(), full_ptrs.data())) {
      return ::testing::AssertionFailure()
             << DescribeValues(edge) << ": evaluation failed";
    }
    for (auto& j : lin) std::fill(j.begin(), j.end(), std::nan(""));
    const EdgeBase::Linearization done = edge.Linearize(
        sqrt_weights.data(), parameters.data(), lin_r.data(), lin_ptrs.data());
    bool all_zero = true;
    for (int i = 0; i < m; ++i) all_zero = all_zero && full_r[i] == 0.0;
    if (all_zero) {
      ++zero;
      for (size_t k = 0; k < sizes.size(); ++k) {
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
    for (size_t k = 0; k < sizes.size(); ++k) {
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
