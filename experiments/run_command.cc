// `mpteb run --scenario FILE.yaml --planner NAME [--seed N] --out DIR
//            [--perception gt|sim] [--predictor cv|linear|sgan|oracle|FILE]
//            [--samples K] [--params FILE.yaml] [--render] [--bands]`: one
// closed-loop episode (experiments/episode.h).  Prints the robot the
// planner drives (its limits: the scenario's robot unless the parameters
// set them; on stderr where the two disagree), a summary and every metric;
// writes DIR/metrics.json, DIR/trajectory.csv, DIR/cycles.csv,
// DIR/world.json, with
// --render DIR/episode.png and with --bands DIR/bands.csv.  Without --seed
// the scenario file's simulation.seed.  Exit code 0 when the episode ran,
// whatever its outcome (the outcome is in the metrics).

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "experiments/command.h"
#include "experiments/episode.h"
#include "framework/yaml_include.h"
#include "framework/yaml_util.h"
#include "planners/planner_factory.h"

namespace mpteb {
namespace {

struct RunOptions {
  EpisodeOptions episode;
  std::string params_file;
  uint64_t seed = 0;  // with seed_given
  bool seed_given = false;
};

int RunRun(RunOptions options) {
  if (!options.params_file.empty()) {
    options.episode.params = LoadYamlFileWithIncludes(options.params_file);
    options.episode.params_source = options.params_file;
  }
  if (options.seed_given) options.episode.seed = options.seed;
  const EpisodeResult result = RunEpisode(options.episode);
  const auto& o = options.episode;
  const char* outcome = result.Metric("success") > 0.0      ? "success"
                        : result.Metric("collisions") > 0.0 ? "collision"
                        : result.Metric("timeout") > 0.0    ? "timeout"
                                                            : "stopped";
  std::printf(
      "episode: scenario %s, planner %s, seed %llu, perception %s, "
      "predictor %s\n",
      result.scenario.c_str(), result.planner.c_str(),
      static_cast<unsigned long long>(result.seed), o.perception.c_str(),
      o.predictor.c_str());
  std::printf("robot limits: %s\n", result.limits.ToString().c_str());
  for (const std::string& note : result.limits.disagreements) {
    std::fprintf(stderr, "note: %s\n", note.c_str());
  }
  std::printf(
      "outcome: %s after %.2f s, path %.2f m, min H-R distance "
      "%.3f m centre / %.3f m surface, planning %.2f ms mean\n",
      outcome, result.Metric("total_time_s"), result.Metric("path_length_m"),
      result.Metric("min_hr_center_m"), result.Metric("min_hr_surface_m"),
      result.Metric("mean_planning_ms"));
  std::printf("metrics:\n");
  for (const auto& [name, value] : result.metrics) {
    std::printf("  %-28s %.6g\n", name.c_str(), value);
  }
  if (!o.out_dir.empty()) {
    std::printf(
        "wrote: %s/metrics.json %s/trajectory.csv %s/cycles.csv "
        "%s/world.json",
        o.out_dir.c_str(), o.out_dir.c_str(), o.out_dir.c_str(),
        o.out_dir.c_str());
    if (o.render) std::printf(" %s/episode.png", o.out_dir.c_str());
    if (o.write_bands) std::printf(" %s/bands.csv", o.out_dir.c_str());
    std::printf("\n");
  }
  return 0;
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandAction* selected) {
  auto options = std::make_shared<RunOptions>();
  EpisodeOptions& e = options->episode;
  CLI::App* sub =
      app.add_subcommand("run", "Run one closed-loop episode in the simulator");
  sub->add_option("--scenario", e.scenario_file,
                  "Scenario YAML (sim/README.md)")
      ->required();
  sub->add_option("--planner", e.planner, "Planner")
      ->check(CLI::IsMember(PlannerNames()));
  CLI::Option* seed =
      sub->add_option("--seed", options->seed,
                      "Seed (replaces simulation.seed; default: the file's)")
          ->check(CLI::Range(0ull, 2147483647ull));
  sub->add_option("--out", e.out_dir,
                  "Output directory (metrics.json, trajectory.csv, "
                  "episode.png)")
      ->required();
  sub->add_option("--perception", e.perception,
                  "gt (ground-truth tracks) or sim (sensors + tracker)")
      ->check(CLI::IsMember({"gt", "sim"}));
  sub->add_option("--predictor", e.predictor,
                  "cv, linear, sgan, oracle or a Social GAN model file");
  sub->add_option("--samples", e.num_samples, "Predicted futures per person")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--params", options->params_file,
                  "Planner parameters YAML (teb names, dwa: section, ...)");
  sub->add_option("--threads", e.planner_threads,
                  "TBB threads of the hteb/mpteb planner (default 2)")
      ->check(CLI::Range(1, 256));
  sub->add_flag("--render", e.render, "Also write episode.png");
  sub->add_flag("--bands", e.write_bands,
                "Also write bands.csv (every cycle's plan and predictions)");
  sub->callback([options, selected, seed] {
    options->seed_given = seed->count() > 0;
    *selected = [options] { return RunRun(*options); };
  });
}

}  // namespace mpteb
