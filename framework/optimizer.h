#ifndef MPTEB_FRAMEWORK_OPTIMIZER_H_
#define MPTEB_FRAMEWORK_OPTIMIZER_H_

#include <map>
#include <string>

#include "ceres/solver.h"
#include "framework/edge_config.h"
#include "framework/graph.h"

namespace mpteb {

struct OptimizerOptions {
  enum class Strategy { kLevenbergMarquardt, kDogleg };
  Strategy strategy = Strategy::kLevenbergMarquardt;
  // Who runs Levenberg-Marquardt: ceres::Solve, or SolveSparseLm (Ceres'
  // LM loop on the graph with a banded Cholesky, or Eigen's sparse LDL^T
  // for wide graphs; single-threaded, several times faster on chain-like
  // graphs, see sparse_lm.h).  Dogleg and bounded vertices always run in
  // Ceres.
  enum class Backend { kCeres, kSparseLm };
  Backend backend = Backend::kCeres;
  ceres::LinearSolverType linear_solver = ceres::SPARSE_NORMAL_CHOLESKY;
  // Ceres iterations of one solve (teb's no_inner_iterations).
  int max_iterations = 5;
  int num_threads = 1;
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  // Levenberg-Marquardt's first trust region (Ceres' default 1e4 is a pure
  // Gauss-Newton step, which the hinge penalties of a planner reject: a TEB
  // solve then spends its few iterations shrinking the region).
  double initial_trust_region_radius = 1e4;
  // SolveSparseLm: skip the Jacobian and the J^T J update of a hinge term
  // whose residuals are all 0 (EdgeBase::Linearize).  The same steps either
  // way; false is for the tests that show it.
  bool skip_zero_hinges = true;
  // SolveSparseLm: banded orderings and patterns kept per thread for later
  // solves with the same blocks and block adjacency (LRU).  A caller that
  // interleaves N graphs on a thread, each resized from one solve to the
  // next (hteb's bands), wants N and a few more.
  int band_cache_size = 8;
  // Ceres progress to stdout.
  bool verbose = false;
};

// Cost of all edges of one type after a solve.
struct EdgeTypeCost {
  double cost = 0.0;
  int count = 0;
};

enum class OptimizerStatus {
  kConverged,        // a Ceres convergence criterion was met
  kIterationLimit,   // stopped at max_iterations; the solution is usable
  kFailed,           // Ceres failed; the vertices hold the last usable values
};

const char* ToString(OptimizerStatus status);

struct OptimizerResult {
  OptimizerStatus status = OptimizerStatus::kFailed;
  std::string message;
  ceres::Solver::Summary summary;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  // What solved the linear systems: "ceres" (ceres::Solve), or the sparse
  // LM loop's "banded_cholesky" (J^T J banded after reordering) or
  // "sparse_ldlt" (Eigen::SimplicialLDLT, other graphs).
  std::string linear_solver;
  // The sparse LM loop only: the blocks and their adjacency were those of
  // the solve before on this thread or of a banded structure it kept, whose
  // ordering and J^T J pattern it reused (the numbers are the same either
  // way).
  bool structure_reused = false;
  // Where the trust region ended, to start a related solve from.
  double final_trust_region_radius = 0.0;
  // Edge type name -> cost (as the solver sees it: weighted, with loss) and
  // number of edges, evaluated at the solution.
  std::map<std::string, EdgeTypeCost> cost_per_edge_type;

  bool usable() const { return status != OptimizerStatus::kFailed; }
};

// Solves a graph with Ceres: builds the problem (see BuildProblem), runs the
// trust-region solver, writes the solution into the vertices and reports the
// cost per edge type.
class Optimizer {
 public:
  explicit Optimizer(const OptimizerOptions& options = OptimizerOptions());

  const OptimizerOptions& options() const { return options_; }
  OptimizerOptions* mutable_options() { return &options_; }

  OptimizerResult Optimize(Graph* graph,
                           const EdgeConfig* config = nullptr) const;

 private:
  OptimizerOptions options_;
};

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_OPTIMIZER_H_
