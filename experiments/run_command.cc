// `mpteb run --scenario FILE.yaml --planner NAME [--seed N] --out DIR
//            [--perception gt|sim] [--predictor cv|linear|sgan|oracle|FILE]
//            [--samples K] [--params FILE.yaml] [--render] [--video]
//            [--bands]`: one
// closed-loop episode (experiments/episode.h).  Prints the robot the
// planner drives (its limits: the scenario's robot unless the parameters
// set them; on stderr where the two disagree), a summary and every metric;
// writes DIR/metrics.json, DIR/trajectory.csv, DIR/cycles.csv,
// DIR/world.json, with --render DIR/episode.png, with --video
// DIR/episode.mp4 and with --bands DIR/bands.csv.  A progress line on
// stderr when the episode takes more than a few seconds.  Without --seed
// the scenario file's simulation.seed.  Exit code 0 when the episode ran,
// whatever its outcome (the outcome is in the metrics).

#include <unistd.h>

#include <chrono>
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

// A line on stderr while a long episode runs: nothing for the first
// kQuietSeconds of wall time, then the simulated time every second (one
// line rewritten in place on a terminal, a new line every 10 s otherwise).
class ProgressLine {
 public:
  ProgressLine() : start_(Clock::now()), terminal_(isatty(2) != 0) {}

  void Update(double t, double duration) {
    const double wall = Seconds(Clock::now() - start_);
    if (wall < kQuietSeconds) return;
    const double every = terminal_ ? 1.0 : 10.0;
    if (printed_ && wall - last_ < every) return;
    last_ = wall;
    std::fprintf(
        stderr, "%ssimulated %.1f s of at most %.0f s (%.1fx real time)%s",
        terminal_ ? "\r" : "", t, duration, t / wall, terminal_ ? "" : "\n");
    std::fflush(stderr);
    printed_ = true;
  }
  void Finish() {
    if (printed_ && terminal_) std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double Seconds(Clock::duration d) {
    return std::chrono::duration<double>(d).count();
  }
  static constexpr double kQuietSeconds = 3.0;
  Clock::time_point start_;
  bool terminal_;
  bool printed_ = false;
  double last_ = 0.0;
};

int RunRun(RunOptions options) {
  if (!options.params_file.empty()) {
    options.episode.params = LoadYamlFileWithIncludes(options.params_file);
    options.episode.params_source = options.params_file;
  }
  if (options.seed_given) options.episode.seed = options.seed;
  ProgressLine progress;
  options.episode.progress = [&progress](double t, double duration) {
    progress.Update(t, duration);
  };
  const EpisodeResult result = RunEpisode(options.episode);
  progress.Finish();
  const auto& o = options.episode;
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
      "outcome: %s; %s, path %.2f m, min H-R distance %.3f m centre / "
      "%.3f m surface, planning %.2f ms mean\n",
      result.outcome.c_str(),
      result.Metric("success") > 0.0 ? "success" : "no success",
      result.Metric("path_length_m"), result.Metric("min_hr_center_m"),
      result.Metric("min_hr_surface_m"), result.Metric("mean_planning_ms"));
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
    if (o.write_video) std::printf(" %s/episode.mp4", o.out_dir.c_str());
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
  CLI::Option* seed = sub->add_option("--seed", options->seed,
                                      "Seed (replaces simulation.seed)")
                          ->default_str("the scenario file's simulation.seed")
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
                  "TBB threads of the hteb/mpteb planner")
      ->check(CLI::Range(1, 256));
  sub->add_flag("--render", e.render, "Also write episode.png");
  sub->add_flag("--video", e.write_video,
                "Also write episode.mp4 (a frame per control cycle at real "
                "time, with the clock, status, plan and predictions)");
  sub->add_flag("--bands", e.write_bands,
                "Also write bands.csv (every cycle's plan and predictions)");
  sub->callback([options, selected, seed] {
    options->seed_given = seed->count() > 0;
    *selected = [options] { return RunRun(*options); };
  });
}

}  // namespace mpteb
