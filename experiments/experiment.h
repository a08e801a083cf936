#ifndef MPTEB_EXPERIMENTS_EXPERIMENT_H_
#define MPTEB_EXPERIMENTS_EXPERIMENT_H_

// Grids of closed-loop episodes: scenarios x planners x variants (parameter
// overrides, predictor, perception) x seeds, run in parallel, written as one
// row per episode (runs.csv) and aggregated per cell (summary.csv,
// summary.md).  Used by `mpteb experiment`, `mpteb merge` and `mpteb table`.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "yaml-cpp/yaml.h"

namespace mpteb {

// One line of the grid's fourth axis: overrides applied on top of the
// experiment's base parameters.
struct ExperimentVariant {
  std::string name = "default";
  YAML::Node params;                  // merged into the base params
  YAML::Node scenario;                // merged into every scenario file
  std::vector<std::string> planners;  // empty: every planner
  // Scenario files (resolved like the experiment's) the variant runs on;
  // empty: every scenario of the experiment.
  std::vector<std::string> scenario_files;
  std::string predictor;              // empty: the experiment's list
  std::string perception;             // empty: the experiment's list
};

struct ExperimentSpec {
  std::string name;
  std::string source;  // file, for messages
  std::vector<std::string> scenario_files;
  std::vector<std::string> planners;
  std::vector<uint64_t> seeds;
  std::vector<std::string> predictors = {"cv"};
  std::vector<std::string> perceptions = {"gt"};
  YAML::Node params;  // base planner parameters (a map or null)
  // Where `params` came from, for messages: the params file, or
  // "<source>: params" for an inline map.
  std::string params_source;
  std::vector<ExperimentVariant> variants = {ExperimentVariant()};
  int num_samples = 3;
};

// experiments/scenarios of the source tree the tool was built from.
std::string DefaultScenarioDirectory();

// Reads an experiment file:
//   name: ablation_edges                # default: the file's stem
//   scenarios: [reverse_direction, my/own.yaml]
//   planners: [teb, mpteb]
//   seeds: [1, 2, 3]                    # or {first: 1, count: 10}
//   predictors: [cv]                    # default [cv]
//   perceptions: [gt]                   # default [gt]
//   num_samples: 3                      # predicted samples per person
//   params: {max_vel_x: 1.0}            # or a file name
//   variants:                           # default: one variant "default"
//     - {name: full}
//     - {name: no_priority, planners: [mpteb],
//        params: {edges: {priority_side: {enabled: false}}}}
//     - {name: scripted, scenario: {social_force: {react_to_robot: false}}}
// A scenario is a path relative to the experiment file, or the name of a
// file in DefaultScenarioDirectory() (".yaml" may be left out).
// InputError naming the file and key for anything else.
ExperimentSpec LoadExperiment(const std::string& path);
ExperimentSpec ParseExperiment(const YAML::Node& node,
                               const std::string& source,
                               const std::string& base_directory);

// One episode of the grid.
struct RunSpec {
  int index = 0;  // position in the full grid (shards keep it)
  std::string scenario_file;
  std::string scenario;  // file stem
  std::string planner;
  std::string variant;
  int variant_index = 0;  // in ExperimentSpec::variants
  std::string predictor;
  std::string perception;
  uint64_t seed = 0;
  YAML::Node params;        // merged parameters
  YAML::Node scenario_overrides;  // the variant's scenario keys
  std::string config_hash;  // 16 hex digits, see ConfigHash
  // Draw episode.png (the first seed of every cell, when episode files are
  // written).
  bool render = false;
  std::string CellKey() const;
};

// Every episode, scenario-major (scenario, variant, planner, predictor,
// perception, seed).  Variants restricted to some planners skip the others.
std::vector<RunSpec> ExpandGrid(const ExperimentSpec& spec);

// The runs of shard `shard` of `num_shards` (0-based: runs whose index %
// num_shards == shard), for separate machines (e.g. SLURM_ARRAY_TASK_ID).
std::vector<RunSpec> SelectShard(const std::vector<RunSpec>& runs, int shard,
                                 int num_shards);

// FNV-1a (64 bit) of everything that defines an episode but its seed: the
// scenario file's bytes, planner, predictor, perception, sample count, the
// merged parameters and the scenario overrides (emitted with sorted keys).
std::string ConfigHash(const RunSpec& run, int num_samples);

// One row of runs.csv.
struct RunRow {
  int index = 0;
  std::string scenario, planner, variant, predictor, perception;
  uint64_t seed = 0;
  std::string config_hash;
  std::vector<double> metrics;  // in RunTable::metric_names order
  std::string CellKey() const;
};

struct RunTable {
  std::vector<std::string> metric_names;
  std::vector<RunRow> rows;  // sorted by index
};

// Checks every cell of the grid before any episode runs: the base
// parameters and each variant's merged ones are parsed, each scenario file
// alone and with each variant's overrides, the planner and predictor are
// made and the goal's route is checked (CheckEpisodeInput).  An InputError
// names the experiment file and the variant, e.g. "exp.yaml: variants[2]
// (no_priority).params: key 'mpteb.foo': unknown key ...".  *robot
// (optional) receives the robot the planners get, for the tool to print:
// one line per distinct set of limits (RobotLimits::ToString, with the
// scenario/variant cells it holds for), then each distinct disagreement
// between a scenario's robot and the parameters, "note: ...".
void ValidateGrid(const ExperimentSpec& spec, const std::vector<RunSpec>& runs,
                  int planner_threads = 2,
                  std::vector<std::string>* robot = nullptr);

// FNV-1a over every run of the full grid (index, cell, config_hash, seed):
// equal for shards of the same grid, different for another grid.
std::string GridHash(const std::vector<RunSpec>& runs);

// grid.json, written by every `mpteb experiment` run into its folder: what
// `mpteb merge` and `--resume` check.
struct GridIdentity {
  std::string name;       // the experiment's name
  std::string grid_hash;  // GridHash of the full grid
  int total_runs = 0;     // runs of the full grid
  int shard = 0;          // this folder's shard I of num_shards
  int num_shards = 1;
};
void WriteGridIdentity(const GridIdentity& identity, const std::string& path);
// InputError naming the file and key for a missing or malformed grid.json.
GridIdentity ReadGridIdentity(const std::string& path);

struct ExperimentRunOptions {
  int jobs = 1;
  // Non-empty: each episode's files under it (see RunExperiment).
  std::string runs_directory;
  int planner_threads = 2;  // EpisodeOptions::planner_threads
  // With runs_directory: each episode also writes bands.csv
  // (EpisodeOptions::write_bands), for `mpteb report`'s player.
  bool write_bands = false;
  // Called (done, total) after each episode.
  std::function<void(int, int)> progress;
  // Called after each episode with its row, under a lock (e.g. to append
  // it to runs_exact.csv); the first call also gives the metric names.
  std::function<void(const std::vector<std::string>& metric_names,
                     const RunRow& row)>
      finished;
};

// Runs every episode on `jobs` threads; results keep the grid order, so
// the table does not depend on `jobs`.  With `runs_directory` set, each
// episode writes its own files to
// runs_directory/<scenario>/<variant>/<planner>/seed_<seed>/ (with
// _<predictor>_<perception> appended unless those are cv and gt), and the
// first seed of each cell its episode.png.  `progress`
// gets (done, total) after each episode.
// On a failed episode no new episode starts, the running ones finish
// (and are reported to `finished`) and the first error is rethrown.
RunTable RunExperiment(
    const std::vector<RunSpec>& runs, int num_samples, int jobs,
    const std::string& runs_directory,
    const std::function<void(int, int)>& progress = nullptr);
RunTable RunExperiment(const std::vector<RunSpec>& runs, int num_samples,
                       const ExperimentRunOptions& options);

// runs_directory/<scenario>/<variant>/<planner>/seed_<seed>, with
// _<predictor>_<perception> appended unless those are cv and gt (a model
// file's stem).
std::string EpisodeDirectory(const std::string& runs_directory,
                             const RunSpec& run);
// The same folder for a row of runs.csv (its key columns).
std::string EpisodeDirectory(const std::string& runs_directory,
                             const RunRow& row);

void WriteRunsCsv(const RunTable& table, const std::string& path);
// The same columns with every number at full precision (%.17g, so that
// reading it back gives the same doubles): runs_exact.csv, what merge and
// --resume read.  Rows may come in any order (readers sort them).
void WriteRunsExactCsv(const RunTable& table, const std::string& path);
// One row of runs_exact.csv at full precision (no newline).
std::string FormatExactRow(const RunRow& row);
// The header line of runs.csv for these metrics (no newline).
std::string RunsCsvHeader(const std::vector<std::string>& metric_names);
// InputError naming the file and line for a malformed runs.csv.
RunTable ReadRunsCsv(const std::string& path);
// Joins shards: same columns required; an episode (index) present twice is
// kept once when the rows agree and an InputError when they do not.
RunTable MergeRunTables(const std::vector<std::pair<std::string, RunTable>>&
                            tables_with_sources);

// Joins the output folders of `mpteb experiment --shard` runs (their
// grid.json and runs_exact.csv): every run of the grid exactly once, all
// of one grid (same grid hash).  InputError naming the foreign shard, a
// run given twice, or what is missing (unless allow_partial: then
// `missing` says it and the title is marked partial).
struct MergedShards {
  RunTable table;
  std::string title;    // "Experiment <name>", as the unsharded run's
  std::string missing;  // empty when complete
};
MergedShards MergeShards(const std::vector<std::string>& directories,
                         bool allow_partial);

// Aggregate of one metric over a cell's runs.
struct MetricSummary {
  double mean = 0.0;
  double std = 0.0;   // sample standard deviation (0 for one run)
  double ci95 = 0.0;  // half-width of the 95% interval of the mean (t)
};

struct CellSummary {
  std::string scenario, planner, variant, predictor, perception;
  int runs = 0;
  std::vector<MetricSummary> metrics;  // RunTable::metric_names order
};

// Cells in the order of their first run.
std::vector<CellSummary> Summarize(const RunTable& table);
// Student's t quantile for a two-sided 95% interval with `dof` degrees of
// freedom (1.96 for large dof).
double StudentT95(int dof);

// summary.csv: scenario, planner, variant, predictor, perception, runs, then
// <metric>_mean, <metric>_std, <metric>_ci95 for every metric.
void WriteSummaryCsv(const RunTable& table,
                     const std::vector<CellSummary>& cells,
                     const std::string& path);
// summary.md: one table, the main metrics as mean ± std [95% interval].
void WriteSummaryMarkdown(const RunTable& table,
                          const std::vector<CellSummary>& cells,
                          const std::string& title, const std::string& path);

// Writes runs.csv, runs_exact.csv, summary.csv and summary.md into
// `directory`.
void WriteExperimentOutputs(const RunTable& table, const std::string& title,
                            const std::string& directory);

}  // namespace mpteb

#endif  // MPTEB_EXPERIMENTS_EXPERIMENT_H_
