#include "framework/optimizer.h"

#include "framework/problem_builder.h"
#include "framework/sparse_lm.h"
#include "glog/logging.h"

namespace mpteb {

const char* ToString(OptimizerStatus status) {
  switch (status) {
    case OptimizerStatus::kConverged:
      return "converged";
    case OptimizerStatus::kIterationLimit:
      return "iteration_limit";
    case OptimizerStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

Optimizer::Optimizer(const OptimizerOptions& options) : options_(options) {
  CHECK_GT(options_.max_iterations, 0);
  CHECK_GT(options_.num_threads, 0);
}

OptimizerResult Optimizer::Optimize(Graph* graph,
                                    const EdgeConfig* config) const {
  CHECK(graph != nullptr);
  if (options_.backend == OptimizerOptions::Backend::kSparseLm &&
      options_.strategy == OptimizerOptions::Strategy::kLevenbergMarquardt) {
    // Ceres treats bounds with a projected line search, which the sparse
    // loop does not have: bounded graphs stay with Ceres.
    bool bounded = false;
    for (const auto& v : graph->vertices()) {
      bounded = bounded || (!v->fixed() && v->HasBounds());
    }
    if (!bounded) return SolveSparseLm(options_, graph, config);
  }
  OptimizerResult result;
  BuiltProblem built = BuildProblem(*graph, config);
  if (built.blocks.empty()) {
    result.status = OptimizerStatus::kConverged;
    result.message = "no enabled edges: nothing to optimise";
    return result;
  }

  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type =
      options_.strategy == OptimizerOptions::Strategy::kDogleg
          ? ceres::DOGLEG
          : ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = options_.linear_solver;
  options.max_num_iterations = options_.max_iterations;
  options.num_threads = options_.num_threads;
  options.function_tolerance = options_.function_tolerance;
  options.gradient_tolerance = options_.gradient_tolerance;
  options.parameter_tolerance = options_.parameter_tolerance;
  options.initial_trust_region_radius = options_.initial_trust_region_radius;
  options.minimizer_progress_to_stdout = options_.verbose;
  options.logging_type =
      options_.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;

  std::string error;
  if (!options.IsValid(&error)) {
    result.status = OptimizerStatus::kFailed;
    result.message = "invalid solver options: " + error;
    return result;
  }

  ceres::Solve(options, built.problem.get(), &result.summary);
  result.linear_solver = "ceres";
  result.initial_cost = result.summary.initial_cost;
  result.final_cost = result.summary.final_cost;
  result.message = result.summary.message;
  if (!result.summary.iterations.empty()) {
    result.final_trust_region_radius =
        result.summary.iterations.back().trust_region_radius;
  }
  if (!result.summary.IsSolutionUsable()) {
    result.status = OptimizerStatus::kFailed;
  } else if (result.summary.termination_type == ceres::NO_CONVERGENCE) {
    result.status = OptimizerStatus::kIterationLimit;
  } else {
    result.status = OptimizerStatus::kConverged;
  }

  for (const BuiltProblem::Block& block : built.blocks) {
    double cost = 0.0;
    built.problem->EvaluateResidualBlock(block.id, /*apply_loss_function=*/true,
                                         &cost, nullptr, nullptr);
    EdgeTypeCost& entry = result.cost_per_edge_type[block.edge->Name()];
    entry.cost += cost;
    ++entry.count;
  }
  return result;
}

}  // namespace mpteb
