// Framework benchmarks: the chain optimisation (graph -> Ceres problem ->
// solve), the cost of building the problem alone.

#include "benchmark/benchmark.h"
#include "edges/chain_scene.h"
#include "framework/optimizer.h"
#include "framework/problem_builder.h"

namespace mpteb {
namespace {

// One cold optimisation of a chain with range(0) poses, 5 Ceres iterations
// (teb's no_inner_iterations).
void BM_ChainOptimization(benchmark::State& state) {
  ChainSceneOptions options;
  options.num_poses = static_cast<int>(state.range(0));
  OptimizerOptions optimizer_options;
  optimizer_options.max_iterations = 5;
  const Optimizer optimizer(optimizer_options);
  double final_cost = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    ChainScene scene;
    BuildChainScene(options, &scene);
    state.ResumeTiming();
    const OptimizerResult result = optimizer.Optimize(&scene.graph);
    final_cost = result.final_cost;
    // Not DoNotOptimize(final_cost): with Debian's Google Benchmark 1.7.1
    // and -O3 the double came back corrupted (seen: 25 and 1.7e-320 for a
    // cost of 2.11); ClobberMemory keeps the solve without touching it.
    benchmark::ClobberMemory();
  }
  state.counters["final_cost"] = final_cost;
  state.counters["poses"] = static_cast<double>(options.num_poses);
}
BENCHMARK(BM_ChainOptimization)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(400)
    ->Unit(benchmark::kMicrosecond);

void BM_ChainBuildProblem(benchmark::State& state) {
  ChainSceneOptions options;
  options.num_poses = static_cast<int>(state.range(0));
  ChainScene scene;
  BuildChainScene(options, &scene);
  for (auto _ : state) {
    BuiltProblem built = BuildProblem(scene.graph, nullptr);
    benchmark::DoNotOptimize(built.problem.get());
  }
}
BENCHMARK(BM_ChainBuildProblem)->Arg(25)->Arg(100)->Arg(400)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mpteb
