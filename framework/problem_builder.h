#ifndef MPTEB_FRAMEWORK_PROBLEM_BUILDER_H_
#define MPTEB_FRAMEWORK_PROBLEM_BUILDER_H_

#include <memory>
#include <vector>

#include "ceres/problem.h"
#include "framework/edge_config.h"
#include "framework/graph.h"

namespace mpteb {

// A ceres::Problem made from a graph, with the edge behind each residual
// block so costs can be reported per edge type.
struct BuiltProblem {
  std::unique_ptr<ceres::Problem> problem;
  struct Block {
    ceres::ResidualBlockId id;
    const EdgeBase* edge;
  };
  std::vector<Block> blocks;
};

// Turns a graph into a ceres::Problem: one parameter block per vertex used by
// an enabled edge (manifold, bounds and fixed flag carried over) and one
// residual block per enabled edge, its weights scaled as `config` says.
// `config` may be null (everything on, scale 1).  The problem points at the
// vertices' memory: the graph must outlive it.
BuiltProblem BuildProblem(const Graph& graph, const EdgeConfig* config);

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_PROBLEM_BUILDER_H_
