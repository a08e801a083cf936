// MP-TEB benchmarks.  BM_MptebCycle: one planning cycle of the
// mpteb planner in the TEB standard scene with 5 predicted people, 3
// sampled futures each.  A cycle in the closed loop warm-starts from the
// previous band, so BM_MptebCycle times warm cycles (the planner has planned
// the request before); BM_MptebCycleCold a new planner's first call.  The
// TEB baselines of the same run: BM_TebCycle (warm, people as
// constant-velocity obstacles) and BM_TebStandardScene (bench_teb.cc).

#include <cmath>
#include <memory>
#include <random>

#include "benchmark/benchmark.h"
#include "planners/scene.h"
#include "planners/mpteb_planner.h"
#include "planners/planner_factory.h"
#include "planners/teb_planner.h"

namespace mpteb {
namespace {

// `count` people around the standard scene's corridor, walking at 0.6-1.2
// m/s, each with 3 futures of 12 positions 0.4 s apart whose headings fan
// out by +-10 degrees (as a sampling predictor gives them).  The first five
// are the same for every count.
std::vector<PredictedPerson> People(int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(2.0, 9.0), y(-2.5, 2.5),
      heading(-3.14159, 3.14159), speed(0.6, 1.2);
  std::vector<PredictedPerson> people;
  for (int i = 0; i < count; ++i) {
    PredictedPerson p;
    p.id = i;
    p.position = {x(rng), y(rng)};
    const double h = heading(rng);
    const double s = speed(rng);
    p.velocity = {s * std::cos(h), s * std::sin(h)};
    for (int j = 1; j <= 12; ++j) p.times.push_back(0.4 * j);
    for (int k = 0; k < 3; ++k) {
      const double hk = h + (k - 1) * 10.0 * 3.14159 / 180.0;
      std::vector<Eigen::Vector2d> sample;
      for (double t : p.times) {
        sample.push_back(p.position +
                         t * s * Eigen::Vector2d(std::cos(hk), std::sin(hk)));
      }
      p.samples.push_back(sample);
      p.weights.push_back(1.0 / 3.0);
    }
    people.push_back(p);
  }
  return people;
}

PlanRequest CrowdedStandardScene(const Scene& scene, int people = 5) {
  PlanRequest request = scene.request;
  request.people = People(people);
  return request;
}

void ReportResult(benchmark::State& state, const PlanResult& result) {
  state.counters["ok"] = result.status == PlanStatus::kOk ? 1.0 : 0.0;
  state.counters["poses"] = static_cast<double>(result.trajectory.size());
  int social = 0;
  for (const char* name :
       {"human_like", "predicted_human", "priority_side", "personal_space"}) {
    auto it = result.edges_per_type.find(name);
    if (it != result.edges_per_type.end()) social += it->second;
  }
  state.counters["social_edges"] = social;
}

void RunWarmCycles(benchmark::State& state, const MptebConfig& config,
                   bool skip_zero_hinges = true, int people = 5) {
  Scene scene = StandardScene();
  scene.config.skip_zero_hinges = skip_zero_hinges;
  const PlanRequest request = CrowdedStandardScene(scene, people);
  MptebPlanner planner(scene.config, config);
  PlanResult result = planner.Plan(request);  // the previous cycle
  for (auto _ : state) {
    result = planner.Plan(request);
    benchmark::DoNotOptimize(result.trajectory.data());
  }
  ReportResult(state, result);
}

// The default: on the hteb base (up to 5 classes, 2 threads).
void BM_MptebCycle(benchmark::State& state) {
  RunWarmCycles(state, MptebConfig());
}
BENCHMARK(BM_MptebCycle)->Unit(benchmark::kMillisecond);

// The same cycle with 20 tracked people (3 samples each) in the scene, a
// crowd as crowd_20 gives it.
void BM_MptebCycleCrowd20(benchmark::State& state) {
  RunWarmCycles(state, MptebConfig(), /*skip_zero_hinges=*/true,
                /*people=*/20);
}
BENCHMARK(BM_MptebCycleCrowd20)->Unit(benchmark::kMillisecond);

// Ages the process as 1000 episodes of `mpteb experiment` do, once: each
// episode a new MP-TEB planner making 139 planning calls (the mean number
// of cycles of reverse_direction under table1_params).  The calls are cheap
// ones (no obstacles, no people, one outer and one inner iteration: the
// warm band and one class, planned on two threads as every hteb call with
// a warm band is): what aged a process was the number of planning calls
// (each made new TBB arenas, which oneTBB never frees,
// planners/task_arena_pool.h), not their cost.
void AgeProcessBy1000Episodes() {
  static const bool aged = [] {
    constexpr int kEpisodes = 1000;
    constexpr int kCallsPerEpisode = 139;
    Scene scene = StandardScene();
    scene.config.no_outer_iterations = 1;
    scene.config.no_inner_iterations = 1;
    scene.request.obstacles.clear();
    for (int e = 0; e < kEpisodes; ++e) {
      MptebPlanner planner(scene.config, MptebConfig());
      for (int c = 0; c < kCallsPerEpisode; ++c) {
        const PlanResult result = planner.Plan(scene.request);
        benchmark::DoNotOptimize(result.trajectory.data());
      }
    }
    return true;
  }();
  benchmark::DoNotOptimize(aged);
}

// BM_MptebCycle after AgeProcessBy1000Episodes: equal to BM_MptebCycle
// when planning time does not depend on how long the process has run.
void BM_MptebCycleAfter1000(benchmark::State& state) {
  AgeProcessBy1000Episodes();
  RunWarmCycles(state, MptebConfig());
}
BENCHMARK(BM_MptebCycleAfter1000)->Unit(benchmark::kMillisecond);

// The same with every penalty term linearised even at rest
// (skip_zero_hinges: false): the baseline for that skip, same run.
void BM_MptebCycleNoHingeSkip(benchmark::State& state) {
  RunWarmCycles(state, MptebConfig(), /*skip_zero_hinges=*/false);
}
BENCHMARK(BM_MptebCycleNoHingeSkip)->Unit(benchmark::kMillisecond);

// MP-TEB with the defaults before 2026-12-22 (presets/paper_eq8.yaml):
// no giving way, bands selected on obstacles alone, the full
// priority margin, the predicted-human weight 50 over the predictor's
// samples alone, teb's time weight.  The baseline for what the new
// defaults cost, same run.
void BM_MptebCycleBefore(benchmark::State& state) {
  const MptebConfig config =
      ReadPlannerParams(
          YAML::Load("mpteb: {give_way: {enabled: false}, selection: "
                     "{clear_of_predictions: false}, weight_optimaltime: 1, "
                     "priority_side: {margin_within_walls: false}, "
                     "predicted_human: {weight: 50, constant_velocity_sample: "
                     "{enabled: false}}}"),
          "BM_MptebCycleBefore")
          .mpteb;
  RunWarmCycles(state, config);
}
BENCHMARK(BM_MptebCycleBefore)->Unit(benchmark::kMillisecond);

// Two options added on 2026-12-22, each on: hteb's selection checks every
// band's first poses against the predictions (select_clear_of_predictions),
// and the priority side's margin is limited by the walls
// (priority_margin_within_walls).  Both are on by default since
// 2026-12-22, so these two now run BM_MptebCycle's configuration
// (kept under their names, which earlier reports quote).
void BM_MptebCycleSelectClear(benchmark::State& state) {
  MptebConfig config;
  config.selection.clear_of_predictions = true;
  RunWarmCycles(state, config);
}
BENCHMARK(BM_MptebCycleSelectClear)->Unit(benchmark::kMillisecond);

void BM_MptebCyclePriorityWithinWalls(benchmark::State& state) {
  RunWarmCycles(state, MptebConfig());  // margin_within_walls is the default
}
BENCHMARK(BM_MptebCyclePriorityWithinWalls)->Unit(benchmark::kMillisecond);

// On one band (base_planner teb): what the social terms cost by themselves.
void BM_MptebCycleOneBand(benchmark::State& state) {
  MptebConfig config;
  config.base_planner = "teb";
  RunWarmCycles(state, config);
}
BENCHMARK(BM_MptebCycleOneBand)->Unit(benchmark::kMillisecond);

void BM_MptebCycleCold(benchmark::State& state) {
  const Scene scene = StandardScene();
  const PlanRequest request = CrowdedStandardScene(scene);
  PlanResult result;
  std::unique_ptr<MptebPlanner> planner;
  for (auto _ : state) {
    state.PauseTiming();
    planner = std::make_unique<MptebPlanner>(scene.config, MptebConfig());
    state.ResumeTiming();
    result = planner->Plan(request);
    benchmark::DoNotOptimize(result.trajectory.data());
  }
  ReportResult(state, result);
}
BENCHMARK(BM_MptebCycleCold)->Unit(benchmark::kMillisecond);

// TEB on the same request: people as constant-velocity dynamic obstacles.
void BM_TebCycle(benchmark::State& state) {
  const Scene scene = StandardScene();
  const PlanRequest request = CrowdedStandardScene(scene);
  TebPlanner planner(scene.config);
  PlanResult result = planner.Plan(request);
  for (auto _ : state) {
    result = planner.Plan(request);
    benchmark::DoNotOptimize(result.trajectory.data());
  }
  ReportResult(state, result);
}
BENCHMARK(BM_TebCycle)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mpteb
