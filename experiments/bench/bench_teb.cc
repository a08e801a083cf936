// TEB planner benchmarks.  BM_TebStandardScene is the built-in standard
// scene (StandardScene(), planners/scene.h; one cold planning call); the
// scaling series vary the number of poses and of obstacles.

#include <algorithm>
#include <cmath>
#include <random>

#include "benchmark/benchmark.h"
#include "planners/scene.h"
#include "planners/band_checks.h"
#include "planners/teb_planner.h"

namespace mpteb {
namespace {

void ReportBand(benchmark::State& state, const TebPlanner& planner,
                const PlanResult& result, const Obstacles& obstacles) {
  double max_v = 0.0, max_omega = 0.0;
  for (const TrajectoryPoint& p : result.trajectory) {
    max_v = std::max(max_v, std::abs(p.v));
    max_omega = std::max(max_omega, std::abs(p.omega));
  }
  state.counters["max_v"] = max_v;
  state.counters["max_omega"] = max_omega;
  state.counters["min_obstacle_dist"] =
      MinClearance(planner.band(), planner.config().footprint, obstacles);
  state.counters["poses"] = static_cast<double>(result.trajectory.size());
  state.counters["ok"] = result.status == PlanStatus::kOk ? 1.0 : 0.0;
}

// Times one planning call per iteration, each from a cold start (a new
// planner, built outside the timing), and reports the last band.
void RunColdPlans(benchmark::State& state, const Scene& scene) {
  PlanResult result;
  std::unique_ptr<TebPlanner> planner;
  for (auto _ : state) {
    state.PauseTiming();
    planner = std::make_unique<TebPlanner>(scene.config);
    state.ResumeTiming();
    result = planner->Plan(scene.request);
    benchmark::DoNotOptimize(result.trajectory.data());
  }
  ReportBand(state, *planner, result, scene.request.obstacles);
}

void BM_TebStandardScene(benchmark::State& state) {
  RunColdPlans(state, StandardScene());
}
BENCHMARK(BM_TebStandardScene)->Unit(benchmark::kMillisecond);

// The same call solved by ceres::Solve instead of the framework's sparse LM
// loop (solver_backend: ceres): the baseline for the backend, same run.
void BM_TebStandardSceneCeres(benchmark::State& state) {
  Scene scene = StandardScene();
  scene.config.solver_backend = "ceres";
  RunColdPlans(state, scene);
}
BENCHMARK(BM_TebStandardSceneCeres)->Unit(benchmark::kMillisecond);

// The same call with every penalty term linearised even at rest
// (skip_zero_hinges: false): the baseline for that skip, same run, same
// band.
void BM_TebStandardSceneNoHingeSkip(benchmark::State& state) {
  Scene scene = StandardScene();
  scene.config.skip_zero_hinges = false;
  RunColdPlans(state, scene);
}
BENCHMARK(BM_TebStandardSceneNoHingeSkip)->Unit(benchmark::kMillisecond);

// The same call with mpteb's additions off (no segment obstacle edges, no
// retiming, teb's straight-line start): the baseline for what they cost and
// buy, in the same run.
void BM_TebStandardSceneWithoutAdditions(benchmark::State& state) {
  Scene scene = StandardScene();
  scene.config.init_around_obstacles = false;
  scene.config.segment_obstacle_edges = false;
  scene.config.retime_band = false;
  RunColdPlans(state, scene);
}
BENCHMARK(BM_TebStandardSceneWithoutAdditions)->Unit(benchmark::kMillisecond);

// The standard scene with a fixed number of poses (no resizing).
void BM_TebScalingPoses(benchmark::State& state) {
  Scene scene = StandardScene();
  scene.config.teb_autosize = false;
  scene.config.min_samples = static_cast<int>(state.range(0));
  RunColdPlans(state, scene);
}
BENCHMARK(BM_TebScalingPoses)
    ->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(400)
    ->Unit(benchmark::kMillisecond);

// The standard scene plus range(0) point obstacles scattered (seeded) beside
// the corridor, 0.8-3 m from the straight line.
void BM_TebScalingObstacles(benchmark::State& state) {
  Scene scene = StandardScene();
  scene.request.obstacles.clear();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.5, 9.5), offset(0.8, 3.0);
  std::bernoulli_distribution side(0.5);
  for (int i = 0; i < state.range(0); ++i) {
    scene.request.obstacles.push_back(
        Obstacle::Point(x(rng), (side(rng) ? 1.0 : -1.0) * offset(rng)));
  }
  RunColdPlans(state, scene);
}
BENCHMARK(BM_TebScalingObstacles)
    ->Arg(0)->Arg(10)->Arg(25)->Arg(50)->Arg(100)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mpteb
