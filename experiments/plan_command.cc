// `mpteb plan`: one optimisation of a scene, printing the result.  Until the
// TEB planner lands, the built-in scene is the framework's chain example.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "experiments/chain_scene.h"
#include "experiments/command.h"
#include "framework/optimizer.h"

namespace mpteb {
namespace {

struct PlanOptions {
  int num_poses = 30;
  int iterations = 50;
};

int RunPlan(const PlanOptions& options) {
  ChainSceneOptions scene_options;
  scene_options.num_poses = options.num_poses;
  ChainScene scene;
  BuildChainScene(scene_options, &scene);

  OptimizerOptions optimizer_options;
  optimizer_options.max_iterations = options.iterations;
  const Optimizer optimizer(optimizer_options);
  const auto start = std::chrono::steady_clock::now();
  const OptimizerResult result = optimizer.Optimize(&scene.graph);
  const double ms = std::chrono::duration<double, std::milli>(
                        std::chrono::steady_clock::now() - start)
                        .count();

  double duration = 0.0;
  for (const VertexTimeDiff* dt : scene.time_diffs) duration += dt->dt();
  double max_lateral = 0.0;
  for (const VertexPose* p : scene.poses) {
    max_lateral = std::max(max_lateral, std::abs(p->y()));
  }
  std::printf("scene: built-in chain, %d poses from (0, 0) to (10, 0)\n",
              options.num_poses);
  std::printf("status: %s (%s)\n", ToString(result.status),
              result.message.c_str());
  std::printf("iterations: %d\n",
              static_cast<int>(result.summary.iterations.size()) - 1);
  std::printf("cost: initial %.6g final %.6g\n", result.initial_cost,
              result.final_cost);
  for (const auto& [name, cost] : result.cost_per_edge_type) {
    std::printf("  %-16s %4d edges  cost %.6g\n", name.c_str(), cost.count,
                cost.cost);
  }
  std::printf("band duration: %.3f s, max |y|: %.3g m\n", duration,
              max_lateral);
  std::printf("solve time: %.3f ms\n", ms);
  return result.usable() ? 0 : 1;
}

}  // namespace

void AddPlanCommand(CLI::App& app, CommandAction* selected) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* sub = app.add_subcommand(
      "plan", "Optimise one scene and print the result (built-in scene)");
  sub->add_option("--poses", options->num_poses,
                  "Number of poses of the built-in chain")
      ->check(CLI::Range(3, 10000));
  sub->add_option("--iterations", options->iterations,
                  "Solver iterations")
      ->check(CLI::Range(1, 10000));
  sub->callback([options, selected] {
    *selected = [options] { return RunPlan(*options); };
  });
}

}  // namespace mpteb
