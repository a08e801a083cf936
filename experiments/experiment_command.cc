// `mpteb experiment FILE.yaml --out DIR [--jobs N] [--shard I/N]` runs a
// grid of episodes (experiments/experiment.h) and writes DIR/runs.csv,
// DIR/summary.csv, DIR/summary.md (and each episode's files under
// DIR/runs/).  `mpteb merge DIR... [--out DIR]` joins the runs.csv of shards
// into the same three files.  `mpteb table --out DIR [--jobs N]` runs the
// paper's Table 1 setting and writes DIR/table1.csv, DIR/table1.md, the
// figures DIR/fig_<scenario>.png and the experiment files; `make run` runs
// it.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "experiments/command.h"
#include "experiments/experiment.h"
#include "experiments/experiment_progress.h"
#include "experiments/table1.h"
#include "framework/input_error.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;

struct ExperimentOptions {
  std::string file;
  std::string out;
  int jobs = 2;
  std::string shard;
  bool keep_episode_files = true;
};

// "I/N" with 0 <= I < N.
void ParseShard(const std::string& text, int* shard, int* count) {
  const size_t slash = text.find('/');
  bool ok = slash != std::string::npos;
  if (ok) {
    try {
      size_t used_a = 0;
      size_t used_b = 0;
      *shard = std::stoi(text.substr(0, slash), &used_a);
      *count = std::stoi(text.substr(slash + 1), &used_b);
      ok = used_a == slash && used_b == text.size() - slash - 1 &&
           *count >= 1 && *shard >= 0 && *shard < *count;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) {
    throw CLI::ValidationError(
        "--shard", "expected I/N with 0 <= I < N (e.g. 0/4), got '" + text +
                       "'");
  }
}

int RunExperimentCommand(const ExperimentOptions& options) {
  const ExperimentSpec spec = LoadExperiment(options.file);
  std::vector<RunSpec> runs = ExpandGrid(spec);
  int shard = 0;
  int shards = 1;
  if (!options.shard.empty()) {
    ParseShard(options.shard, &shard, &shards);
    runs = SelectShard(runs, shard, shards);
  }
  std::printf("experiment %s: %zu episodes%s on %d jobs\n", spec.name.c_str(),
              runs.size(),
              shards > 1 ? (" (shard " + options.shard + ")").c_str() : "",
              options.jobs);
  std::fflush(stdout);
  ProgressBar bar("episodes");
  const RunTable table = RunExperiment(
      runs, spec.num_samples, options.jobs,
      options.keep_episode_files ? (fs::path(options.out) / "runs").string()
                                 : std::string(),
      [&](int done, int total) { bar.Update(done, total); });
  bar.Finish();
  WriteExperimentOutputs(table, "Experiment " + spec.name, options.out);
  std::printf("wrote %s/runs.csv, summary.csv, summary.md (%.1f s)\n",
              options.out.c_str(), bar.ElapsedSeconds());
  return 0;
}

int RunMerge(const std::vector<std::string>& directories,
             const std::string& out) {
  std::vector<std::pair<std::string, RunTable>> tables;
  for (const std::string& d : directories) {
    const std::string path = (fs::path(d) / "runs.csv").string();
    tables.emplace_back(path, ReadRunsCsv(path));
  }
  const RunTable merged = MergeRunTables(tables);
  WriteExperimentOutputs(merged, "Merged experiment", out);
  std::printf("merged %zu runs from %zu directories into %s\n",
              merged.rows.size(), directories.size(), out.c_str());
  return 0;
}

struct TableOptions {
  std::string out = "out/table1";
  int jobs = 2;
  Table1Options table;
};

int RunTable1(const TableOptions& options) {
  const ExperimentSpec spec = Table1Spec(options.table);
  const std::vector<RunSpec> runs = ExpandGrid(spec);
  std::printf(
      "Table 1: %zu scenarios x %zu planners x %zu seeds = %zu episodes, "
      "predictor %s, perception %s, %d jobs\n",
      spec.scenario_files.size(), spec.planners.size(), spec.seeds.size(),
      runs.size(), spec.predictors[0].c_str(), spec.perceptions[0].c_str(),
      options.jobs);
  std::fflush(stdout);
  ProgressBar bar("episodes");
  const std::string runs_directory = (fs::path(options.out) / "runs").string();
  const RunTable table = RunExperiment(
      runs, spec.num_samples, options.jobs, runs_directory,
      [&](int done, int total) { bar.Update(done, total); });
  bar.Finish();
  WriteExperimentOutputs(table, "Table 1 experiment", options.out);
  WriteTable1(table, options.out);
  const std::vector<std::string> figures =
      ComposeTable1Figures(table, runs_directory, options.out);
  PrintTable1(table);
  std::printf("wrote %s/table1.csv, table1.md, %zu figures, runs.csv, "
              "summary.csv, summary.md (%.1f s)\n",
              options.out.c_str(), figures.size(), bar.ElapsedSeconds());
  return 0;
}

}  // namespace

void AddTableCommand(CLI::App& app, CommandAction* selected) {
  auto options = std::make_shared<TableOptions>();
  CLI::App* sub = app.add_subcommand(
      "table", "Reproduce the paper's Table 1 (4 scenarios x dwa, teb, mpteb "
               "x 10 seeds)");
  sub->add_option("--out", options->out, "Output directory (default "
                                         "out/table1)");
  sub->add_option("--jobs", options->jobs, "Episodes run in parallel")
      ->check(CLI::Range(1, 256));
  sub->add_option("--seeds", options->table.num_seeds,
                  "Seeds 1..N per cell (default 10)")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--predictor", options->table.predictor,
                  "Predictor (default sgan when built with libtorch, else "
                  "cv)");
  sub->add_option("--perception", options->table.perception,
                  "gt or sim (default sim, the paper's RGB-D pipeline)")
      ->check(CLI::IsMember({"gt", "sim"}));
  sub->callback([options, selected] {
    *selected = [options] { return RunTable1(*options); };
  });
}

void AddExperimentCommand(CLI::App& app, CommandAction* selected) {
  auto options = std::make_shared<ExperimentOptions>();
  CLI::App* sub = app.add_subcommand(
      "experiment", "Run a grid of episodes: scenarios x planners x variants "
                    "x seeds");
  sub->add_option("file", options->file, "Experiment YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", options->out, "Output directory")->required();
  sub->add_option("--jobs", options->jobs, "Episodes run in parallel")
      ->check(CLI::Range(1, 256));
  sub->add_option("--shard", options->shard,
                  "Run only shard I of N (0-based, e.g. 3/8)");
  sub->add_flag("!--no-episode-files", options->keep_episode_files,
                "Do not write each episode's files under OUT/runs/");
  sub->callback([options, selected] {
    if (!options->shard.empty()) {
      int a = 0;
      int b = 0;
      ParseShard(options->shard, &a, &b);
    }
    *selected = [options] { return RunExperimentCommand(*options); };
  });
}

void AddMergeCommand(CLI::App& app, CommandAction* selected) {
  auto directories = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("out/merged");
  CLI::App* sub = app.add_subcommand(
      "merge", "Join the runs.csv of experiment shards into one summary");
  sub->add_option("directories", *directories,
                  "Output directories of the shards")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", *out, "Output directory (default out/merged)");
  sub->callback([directories, out, selected] {
    *selected = [directories, out] { return RunMerge(*directories, *out); };
  });
}

}  // namespace mpteb
