// hteb (homotopy-class TEB) benchmarks.  BM_HomotopyStandardScene is the
// built-in standard scene (StandardScene(), planners/scene.h) with up to
// max_number_classes (5) bands, one cold planning call per iteration,
// range(0) threads for the bands; compare with BM_TebStandardScene
// (bench_teb.cc) in the same run.  The visibility-graph series times class
// generation alone.

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "benchmark/benchmark.h"
#include "planners/scene.h"
#include "planners/band_checks.h"
#include "planners/h_signature.h"
#include "planners/homotopy_planner.h"
#include "planners/visibility_graph.h"

namespace mpteb {
namespace {

void RunHomotopyColdPlans(benchmark::State& state, const Scene& scene) {
  const int threads = static_cast<int>(state.range(0));
  PlanResult result;
  std::unique_ptr<HomotopyTebPlanner> planner;
  for (auto _ : state) {
    // Cold start: a new planner (no warm band), built outside the timing.
    state.PauseTiming();
    planner = std::make_unique<HomotopyTebPlanner>(scene.config, nullptr,
                                                   threads);
    state.ResumeTiming();
    result = planner->Plan(scene.request);
    // Not DoNotOptimize on a double (see bench_framework.cc).
    benchmark::DoNotOptimize(result.trajectory.data());
  }
  const int chosen = planner->chosen_index();
  state.counters["classes"] = static_cast<double>(planner->classes_found());
  state.counters["bands"] = static_cast<double>(planner->candidates().size());
  state.counters["cost_best"] =
      chosen >= 0 ? planner->candidates()[chosen].cost : -1.0;
  // Each band's cost (a screened-out band's after the screening
  // iterations), and how many were finished.
  int finished = 0;
  for (size_t i = 0; i < planner->candidates().size(); ++i) {
    const CandidateBand& c = planner->candidates()[i];
    state.counters["cost_" + std::to_string(i)] = c.cost;
    if (!c.screened_out) ++finished;
  }
  state.counters["finished"] = static_cast<double>(finished);
  state.counters["min_obstacle_dist"] =
      MinClearance(planner->band(), scene.config.footprint,
                   scene.request.obstacles);
  state.counters["poses"] = static_cast<double>(result.trajectory.size());
  state.counters["ok"] = result.status == PlanStatus::kOk ? 1.0 : 0.0;
}

// The defaults: every band screened with 1 outer iteration, the best 2
// finished.
void BM_HomotopyStandardScene(benchmark::State& state) {
  RunHomotopyColdPlans(state, StandardScene());
}
BENCHMARK(BM_HomotopyStandardScene)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Every band optimised in full (teb's way, selection_screening_iterations
// 0): the baseline for the screening, in the same run.
void BM_HomotopyStandardSceneFull(benchmark::State& state) {
  Scene scene = StandardScene();
  scene.config.selection_screening_iterations = 0;
  RunHomotopyColdPlans(state, scene);
}
BENCHMARK(BM_HomotopyStandardSceneFull)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Screening: every band range(1) outer iterations
// (selection_screening_iterations), the range(2) best
// (selection_screening_keep) the rest, range(0) threads.
void BM_HomotopyStandardSceneScreened(benchmark::State& state) {
  Scene scene = StandardScene();
  scene.config.selection_screening_iterations =
      static_cast<int>(state.range(1));
  scene.config.selection_screening_keep = static_cast<int>(state.range(2));
  RunHomotopyColdPlans(state, scene);
}
BENCHMARK(BM_HomotopyStandardSceneScreened)
    ->ArgNames({"threads", "iterations", "keep"})
    ->Args({1, 1, 1})
    ->Args({2, 1, 1})
    ->Args({1, 2, 2})
    ->Args({2, 2, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The visibility graph and the class search alone (5 classes) for the
// standard scene's corridor plus range(0) point obstacles scattered beside
// it as in BM_TebScalingObstacles.
void BM_HomotopyClassGeneration(benchmark::State& state) {
  Scene scene = StandardScene();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.5, 9.5), offset(0.8, 3.0);
  std::bernoulli_distribution side(0.5);
  Obstacles obstacles = scene.request.obstacles;
  for (int i = 5; i < state.range(0); ++i) {
    obstacles.push_back(
        Obstacle::Point(x(rng), (side(rng) ? 1.0 : -1.0) * offset(rng)));
  }
  VisibilityGraphOptions options;
  options.inflation = scene.config.min_obstacle_dist;
  size_t classes = 0;
  int arcs = 0;
  for (auto _ : state) {
    const VisibilityGraph graph(obstacles, scene.request.start.position(),
                                scene.request.goal.position(), options);
    const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
    classes = paths.size();
    arcs = graph.NumArcs();
    benchmark::DoNotOptimize(paths.data());
  }
  state.counters["classes"] = static_cast<double>(classes);
  state.counters["arcs"] = static_cast<double>(arcs);
}
BENCHMARK(BM_HomotopyClassGeneration)
    ->Arg(5)->Arg(25)->Arg(50)->Arg(100)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mpteb
