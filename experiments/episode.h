#ifndef MPTEB_EXPERIMENTS_EPISODE_H_
#define MPTEB_EXPERIMENTS_EPISODE_H_

// One closed-loop episode: simulator -> perception (tracks) -> predictor ->
// planner -> command, at the scenario's control period.  `mpteb run` is a
// thin wrapper; `mpteb experiment` runs many of these.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planners/planner.h"
#include "terms/term_registry.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {

struct EpisodeOptions {
  std::string scenario_file;    // sim scenario YAML (sim/README.md)
  std::string planner = "teb";  // PlannerNames()
  // Replaces the scenario's simulation.seed (population, behaviour and
  // sensor seeds derive from it; explicit ones in the file still win);
  // unset: the file's seed.
  std::optional<uint64_t> seed;
  std::string perception = "gt";  // gt | sim
  // cv | linear | sgan | oracle | path to a Social GAN model file.
  std::string predictor = "cv";
  int num_samples = 3;  // K futures per person, equal weights
  YAML::Node params;    // ReadPlannerParams root; null: defaults
  // Where MP-TEB's terms are looked up: a program's own registry (its own
  // terms beside the built-in ones), which outlives the episode; null: the
  // built-in terms.
  const TermRegistry* terms = nullptr;
  // Merged into the scenario file's root before it is parsed (maps key by
  // key, framework/yaml_util.h MergeYaml), e.g. {social_force:
  // {react_to_robot: false}}; errors name the scenario file.
  YAML::Node scenario_overrides;
  std::string params_source = "params";  // file name for messages
  bool render = false;                   // write out_dir/episode.png
  // Write out_dir/episode.mp4: a frame per control cycle at real time, with
  // the clock, the cycle's status and command, its plan and predictions.
  bool write_video = false;
  // Write out_dir/bands.csv: every cycle's planned trajectory and the
  // people's predictions it was planned against (large: one row per band
  // pose and predicted position of every cycle).
  bool write_bands = false;
  std::string out_dir;  // empty: write nothing
  // TBB threads of hteb and MP-TEB (PlannerParams::threads), in [1, 256].
  int planner_threads = 2;
  // Called after every control cycle with the simulation time and the
  // episode's time limit (s), e.g. for a progress line; may be empty.
  std::function<void(double t, double duration)> progress;
  // Keep the simulator's log in EpisodeResult::trajectory (what
  // trajectory.csv holds), for a caller that wants it in memory.
  bool keep_trajectory = false;
};

// The simulator's log of an episode, column by column: one entry per
// simulation step (t, robot pose and velocity), and the people's positions
// as steps x person_ids.size() row-major, NaN where a person is absent.
struct EpisodeTrajectory {
  std::vector<double> t, x, y, theta, v, omega;
  std::vector<int> person_ids;
  std::vector<double> person_x, person_y;
};

// What one control cycle did (EpisodeResult::cycles).
struct CycleRecord {
  double t = 0.0;      // s, simulation time of the plan
  Pose2d pose;         // robot at that time
  double v = 0.0;      // robot's velocity then, m/s
  double omega = 0.0;  // rad/s
  PlanStatus status = PlanStatus::kFailed;
  double cmd_v = 0.0;          // the command sent, m/s
  double cmd_omega = 0.0;      // rad/s
  double planning_ms = 0.0;    // wall time of Plan()
  double prediction_ms = 0.0;  // wall time of the predictor
  int num_people = 0;          // tracks given to the planner
  std::string reason;          // the planner's reason, when it gave one
  // The optimiser's breakdown of the chosen band after its last solve
  // (PlanResult): edge type -> edges, and -> cost; empty for dwa.  Shows
  // which terms were in the bands, e.g. a program's own term switched on
  // or off from YAML (examples/custom_term).
  std::map<std::string, int> edges_per_type;
  std::map<std::string, double> cost_per_edge_type;
};

// One of the robot's limits as the planner got it (teb's name and unit):
// from the parameters when they set the key, else from the scenario's robot
// block (RunEpisode).
struct RobotLimit {
  std::string key;  // max_vel_x, ..., footprint_radius
  double value = 0.0;
  std::string unit;  // m/s, rad/s, m/s^2, rad/s^2, m
  // "params", "default" (neither sets it), or the scenario key it came
  // from ("robot.max_v").
  std::string from;
};

// The planner's robot for an episode: the limits in a fixed order
// (max_vel_x, max_vel_x_backwards, max_vel_theta, acc_lim_x, acc_lim_theta,
// footprint_radius) and one line for each place where the parameters and
// the scenario's robot disagree.
struct RobotLimits {
  std::vector<RobotLimit> limits;
  std::vector<std::string> disagreements;
  // "max_vel_x 1 m/s (robot.max_v), ...".
  std::string ToString() const;
};

struct EpisodeResult {
  // Metric name -> value, in a fixed order (the columns of runs.csv and the
  // keys of metrics.json; experiments/README.md lists them with units).
  // NaN where a metric is undefined (distances to people without people).
  std::vector<std::pair<std::string, double>> metrics;
  double Metric(const std::string& name) const;  // CHECK-fails on unknown
  std::string planner, scenario;                 // scenario = file stem
  uint64_t seed = 0;  // the seed it ran with: the options' or the file's
  // Every control cycle, in order (for checks such as "every command was
  // within the limits"); the planner's limits are the three fields below.
  std::vector<CycleRecord> cycles;
  double max_vel_x = 0.0;  // the planner's limits (as in `limits`)
  double max_vel_x_backwards = 0.0;
  double max_vel_theta = 0.0;
  RobotLimits limits;  // also in metrics.json
  // One line: "reached the goal at 14.20 s", "collided at 5.30 s (person 2,
  // robot_on_person), then reached the goal at 14.20 s", "timed out at
  // 60.00 s, 2.31 m from the goal", "ended at 20.00 s, 0.52 m from the goal".
  std::string outcome;
  // Filled when EpisodeOptions::keep_trajectory.
  EpisodeTrajectory trajectory;
};

// Metrics that measure wall time (they differ between runs of the same
// seed): the names ending in "_ms".
bool IsTimingMetric(const std::string& name);

// Runs one episode; InputError on bad input (scenario file, parameters,
// planner or predictor name, seed out of range, a goal outside the world
// or without a route around the static obstacles), before the first cycle.
EpisodeResult RunEpisode(const EpisodeOptions& options);
// Every check RunEpisode makes before its first cycle, without running it
// (out_dir and render unused): parses the merged scenario and parameters,
// makes the planner and the predictor, checks the goal and its route.
// Returns the robot the planner would get.
RobotLimits CheckEpisodeInput(const EpisodeOptions& options);

namespace sim {
class Simulator;
}

// RunEpisode one control cycle at a time, for a program that puts its own
// policy in the loop (the Python bindings' Simulator): Cycle() is one of
// RunEpisode's cycles (the same numbers for the same options); Request()
// and Step() split it, so the command may come from elsewhere.  Nothing is
// written (out_dir, render and write_bands unused).
class EpisodeStepper {
 public:
  // InputError as RunEpisode, before the first cycle.
  explicit EpisodeStepper(EpisodeOptions options);
  ~EpisodeStepper();
  EpisodeStepper(const EpisodeStepper&) = delete;
  EpisodeStepper& operator=(const EpisodeStepper&) = delete;

  bool Done() const;
  const sim::Simulator& Simulator() const;
  // The request the episode's planner gets in this cycle (perception and
  // prediction now), made once per cycle.  CHECKs !Done().
  const PlanRequest& Request();
  // Plans Request() with the episode's planner and steps with its command.
  PlanResult Cycle();
  // Records `plan` as this cycle's and steps one control period with its
  // command (CHECKs a finite one and !Done()).
  void Step(const PlanResult& plan);
  // The episode's planner (EpisodeOptions::planner with the scenario's
  // robot), for a caller that plans Request() itself.
  LocalPlanner& Planner();
  // The metrics up to now and every cycle so far.
  EpisodeResult Result();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mpteb

#endif  // MPTEB_EXPERIMENTS_EPISODE_H_
