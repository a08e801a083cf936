#include "framework/problem_builder.h"

#include <unordered_set>

#include "glog/logging.h"

namespace mpteb {

BuiltProblem BuildProblem(const Graph& graph, const EdgeConfig* config) {
  ceres::Problem::Options options;
  // Manifolds are shared, program-lifetime objects owned by vertex types.
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  BuiltProblem built;
  built.problem = std::make_unique<ceres::Problem>(options);
  ceres::Problem& problem = *built.problem;

  std::unordered_set<const VertexBase*> added;
  std::vector<double*> blocks;
  for (const auto& edge : graph.edges()) {
    const std::string name = edge->Name();
    if (config != nullptr && !config->Enabled(name)) continue;
    const double scale = config == nullptr ? 1.0 : config->WeightScale(name);

    blocks.clear();
    for (VertexBase* v : edge->vertices()) {
      blocks.push_back(v->data());
      if (!added.insert(v).second) continue;
      problem.AddParameterBlock(v->data(), v->Dimension(), v->manifold());
      if (v->fixed()) {
        problem.SetParameterBlockConstant(v->data());
      } else if (v->HasBounds()) {
        for (int i = 0; i < v->Dimension(); ++i) {
          problem.SetParameterLowerBound(v->data(), i, v->lower_bound(i));
          problem.SetParameterUpperBound(v->data(), i, v->upper_bound(i));
        }
      }
    }
    const ceres::ResidualBlockId id = problem.AddResidualBlock(
        edge->MakeCostFunction(scale).release(),
        edge->loss().MakeLossFunction(), blocks);
    built.blocks.push_back({id, edge.get()});
  }
  return built;
}

}  // namespace mpteb
