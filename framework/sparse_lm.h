#ifndef MPTEB_FRAMEWORK_SPARSE_LM_H_
#define MPTEB_FRAMEWORK_SPARSE_LM_H_

#include "framework/edge_config.h"
#include "framework/graph.h"
#include "framework/optimizer.h"

namespace mpteb {

// The Levenberg-Marquardt loop of Ceres' trust-region minimizer (Jacobi
// scaling, LM diagonal clamped to [1e-6, 1e32], radius update
// 1 / max(1/3, 1 - (2 rho - 1)^3) on success and halving with a doubling
// decrease factor on failure, step accepted when rho > 1e-3, Triggs'
// correction for robust losses) run directly on a
// graph: the edges' autodiff cost functions are evaluated as Ceres would,
// J^T J is accumulated into a sparse matrix whose pattern is built once
// per solve from the edges' vertex pairs (vertices numbered in reverse
// Cuthill-McKee order, which makes a band's J^T J banded without fill;
// ordering and pattern are reused when a solve's blocks and block adjacency
// are those of the thread's solve before or of one of its last
// OptimizerOptions::band_cache_size banded structures,
// OptimizerResult::structure_reused), and each step is one banded Cholesky
// (band_cholesky.h) or Eigen::SimplicialLDLT factorisation.
//
// Why it exists: a TEB band is a chain of ~100 small blocks solved for 5
// iterations, rebuilt 4 times per planning call.  Measured on the standard
// scene, ceres::Solve spent more time setting up (program, ordering, J^T J
// structure, CHOLMOD analysis) and in its generic block-sparse kernels
// than in evaluating the cost functions; this loop does only the latter
// plus a banded factorisation.  Dogleg, bounded vertices (Ceres adds a
// projected line search for them) and multi-threaded evaluation stay with
// Ceres: Optimizer sends those graphs there.  Tested to take Ceres' steps
// (tests/framework/sparse_lm_test.cc).
//
// Each thread keeps one solver's arrays from call to call (a planner calls
// this once per outer iteration with graphs of about the same size), so a
// warm call allocates little; calls on different threads are independent,
// and a call's result does not depend on what the thread solved before
// (tested).
OptimizerResult SolveSparseLm(const OptimizerOptions& options, Graph* graph,
                              const EdgeConfig* config);

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_SPARSE_LM_H_
