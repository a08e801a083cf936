// `mpteb plan [--scene FILE.yaml] [--planner teb|hteb] [--params FILE.yaml]
//             [--out DIR]`: one planning call on a scene (the built-in
// standard scene by default).  Prints status, number of poses, band
// duration, cost per edge type and solve time; writes DIR/trajectory.csv
// (t, x, y, theta, v, omega) and DIR/plan.png.  With hteb it also prints one
// line per homotopy class (`class <i>: cost <c> <status> ...`, after
// `solve time:`) and draws every class's band, the chosen one bold.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "experiments/command.h"
#include "experiments/plan_render.h"
#include "framework/input_error.h"
#include "framework/yaml_util.h"
#include "planners/band_checks.h"
#include "planners/homotopy_planner.h"
#include "planners/scene.h"
#include "planners/teb_planner.h"

namespace mpteb {
namespace {

struct PlanOptions {
  std::string scene;
  std::string planner = "teb";
  std::string params;
  std::string out = "out/plan";
};

void WriteTrajectory(const std::vector<TrajectoryPoint>& trajectory,
                     const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  out << "t,x,y,theta,v,omega\n";
  out.precision(9);
  for (const TrajectoryPoint& p : trajectory) {
    out << p.t << "," << p.x << "," << p.y << "," << p.theta << "," << p.v
        << "," << p.omega << "\n";
  }
}

int RunPlan(const PlanOptions& options) {
  TebConfig config;
  if (!options.params.empty()) {
    config.ApplyYaml(YamlMap(LoadYamlFile(options.params), options.params));
  }
  const Scene scene = options.scene.empty() ? [&] {
    Scene s = StandardScene();
    s.config = config;
    return s;
  }()
                                            : LoadScene(options.scene, config);

  // Constructed here directly (not through the planner factory) because
  // the printout needs each planner's band and, for hteb, its classes.
  std::unique_ptr<TebPlanner> teb;
  std::unique_ptr<HomotopyTebPlanner> hteb;
  LocalPlanner* chosen_planner = nullptr;
  if (options.planner == "hteb") {
    hteb = std::make_unique<HomotopyTebPlanner>(scene.config);
    chosen_planner = hteb.get();
  } else {
    teb = std::make_unique<TebPlanner>(scene.config);
    chosen_planner = teb.get();
  }
  LocalPlanner& planner = *chosen_planner;
  const PlanResult result = planner.Plan(scene.request);
  const TimedElasticBand& band = hteb ? hteb->band() : teb->band();

  std::printf("scene: %s\n", scene.name.c_str());
  std::printf("planner: %s\n", planner.Name());
  std::printf("status: %s%s%s\n", ToString(result.status),
              result.reason.empty() ? "" : " - ", result.reason.c_str());
  std::printf("poses: %d\n", static_cast<int>(result.trajectory.size()));
  const double duration =
      result.trajectory.empty() ? 0.0 : result.trajectory.back().t;
  std::printf("band duration: %.3f s\n", duration);
  std::printf("command: v %.4f m/s, omega %.4f rad/s\n", result.v,
              result.omega);
  double max_v = 0.0, max_omega = 0.0;
  for (const TrajectoryPoint& p : result.trajectory) {
    max_v = std::max(max_v, std::abs(p.v));
    max_omega = std::max(max_omega, std::abs(p.omega));
  }
  std::printf(
      "band max |v|: %.4f m/s (limit %.3f), max |omega|: %.4f rad/s "
      "(limit %.3f)\n",
      max_v, scene.config.max_vel_x, max_omega, scene.config.max_vel_theta);
  if (!band.IsEmpty()) {
    std::printf(
        "min obstacle distance: %.4f m (min_obstacle_dist %.3f)\n",
        MinClearance(band, scene.config.footprint, scene.request.obstacles),
        scene.config.min_obstacle_dist);
  }
  std::printf("cost per edge type:\n");
  for (const auto& [name, cost] : result.cost_per_edge_type) {
    std::printf("  %-22s %5d edges  %.6g\n", name.c_str(),
                result.edges_per_type.at(name), cost);
  }
  std::printf("total cost: %.6g\n", result.total_cost);
  std::printf("solve time: %.3f ms\n", result.solve_ms);
  std::vector<RenderedBand> rendered;
  if (hteb) {
    std::printf("classes: %d found, %d bands\n", hteb->classes_found(),
                static_cast<int>(hteb->candidates().size()));
    const std::vector<CandidateBand>& candidates = hteb->candidates();
    for (size_t i = 0; i < candidates.size(); ++i) {
      const CandidateBand& c = candidates[i];
      std::string notes;
      if (c.warm_start) notes += " warm";
      if (c.initial_plan_class) notes += " initial-plan";
      if (c.fallback) notes += " fallback";
      // A screened-out band's cost is after fewer outer iterations; it
      // does not compare with the finished ones.
      if (c.outer_iterations < scene.config.no_outer_iterations) {
        notes += " after " + std::to_string(c.outer_iterations) + " of " +
                 std::to_string(scene.config.no_outer_iterations) +
                 " outer iterations";
        // An idle thread continued it while others were screened.
        if (c.iterations_run > c.outer_iterations) {
          notes += " (ran " + std::to_string(c.iterations_run) + ")";
        }
      }
      std::printf("class %d: cost %.6g %s clearance %.4f h [%s]%s\n",
                  static_cast<int>(i), c.cost, c.Status().c_str(), c.clearance,
                  HSignatureString(c.signature).c_str(), notes.c_str());
      char label[96];
      std::snprintf(label, sizeof(label), "class %d: cost %.4g %s",
                    static_cast<int>(i), c.cost, c.Status().c_str());
      rendered.push_back({c.trajectory, label, c.chosen});
    }
  }
  if (rendered.empty()) rendered.push_back({result.trajectory, "", true});

  std::filesystem::create_directories(options.out);
  const std::string csv = options.out + "/trajectory.csv";
  const std::string png = options.out + "/plan.png";
  WriteTrajectory(result.trajectory, csv);
#ifdef MPTEB_HAVE_PLAN_RENDER
  if (!RenderPlan(scene.request, scene.config.footprint, rendered, png)) {
    throw InputError(png + ": cannot write image");
  }
  std::printf("wrote: %s %s\n", csv.c_str(), png.c_str());
#else
  std::printf("wrote: %s (no plan.png: this build has no sim/)\n", csv.c_str());
#endif
  return result.status == PlanStatus::kOk ||
                 result.status == PlanStatus::kGoalReached
             ? 0
             : 1;
}

}  // namespace

void AddPlanCommand(CLI::App& app, CommandAction* selected) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* sub =
      app.add_subcommand("plan", "Plan once on a scene and print the result");
  sub->add_option("--scene", options->scene,
                  "Scene YAML file (default: the built-in standard scene)");
  sub->add_option("--planner", options->planner,
                  "Planner: teb (one band) or hteb (homotopy classes)")
      ->check(CLI::IsMember({"teb", "hteb"}));
  sub->add_option("--params", options->params,
                  "Planner parameters YAML (teb_local_planner names)");
  sub->add_option("--out", options->out,
                  "Output directory for trajectory.csv and plan.png");
  sub->callback([options, selected] {
    *selected = [options] { return RunPlan(*options); };
  });
}

}  // namespace mpteb
