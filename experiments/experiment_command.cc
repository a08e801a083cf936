// `mpteb experiment FILE.yaml --out DIR [--jobs N] [--shard I/N]` runs a
// grid of episodes (experiments/experiment.h) and writes DIR/runs.csv,
// DIR/summary.csv, DIR/summary.md (and each episode's files under
// DIR/runs/).  `mpteb merge DIR... [--out DIR]` joins the runs.csv of shards
// into the same three files.  `mpteb table --out DIR [--jobs N]` runs the
// paper's Table 1 setting and writes DIR/table1.csv, DIR/table1.md, the
// figures DIR/fig_<scenario>.png and the experiment files; `make run` runs
// it.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "experiments/command.h"
#include "experiments/episode.h"
#include "experiments/experiment.h"
#include "experiments/experiment_progress.h"
#include "experiments/table1.h"
#include "framework/input_error.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;

struct ExperimentOptions {
  std::string file;
  std::string out;
  int jobs = 2;
  int threads = 2;
  std::string shard;
  bool keep_episode_files = true;
  bool bands = false;  // each episode's bands.csv
  bool count = false;
  bool slurm = false;
  int array_size = 0;  // 0: min(runs, 10)
  int cpus_per_task = 1;
  bool resume = false;
  bool force = false;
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
        "--shard",
        "expected I/N with 0 <= I < N (e.g. 0/4), got '" + text + "'");
  }
}

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

// The experiment as one self-standing file: scenario and model files by
// absolute path, the parameters inline.
YAML::Node StandaloneExperiment(const ExperimentSpec& spec) {
  auto absolute = [](const std::string& p) {
    return fs::absolute(p).lexically_normal().string();
  };
  auto predictor = [&](const std::string& p) {
    return p == "cv" || p == "linear" || p == "sgan" || p == "oracle"
               ? p
               : absolute(p);
  };
  YAML::Node root;
  root["name"] = spec.name;
  for (const std::string& f : spec.scenario_files) {
    root["scenarios"].push_back(absolute(f));
  }
  for (const std::string& p : spec.planners) root["planners"].push_back(p);
  for (uint64_t seed : spec.seeds) {
    root["seeds"].push_back(static_cast<long long>(seed));
  }
  for (const std::string& p : spec.predictors) {
    root["predictors"].push_back(predictor(p));
  }
  for (const std::string& p : spec.perceptions) {
    root["perceptions"].push_back(p);
  }
  root["num_samples"] = spec.num_samples;
  if (spec.params && spec.params.IsMap()) root["params"] = spec.params;
  for (const ExperimentVariant& v : spec.variants) {
    YAML::Node variant;
    variant["name"] = v.name;
    if (v.params && v.params.IsMap()) variant["params"] = v.params;
    if (v.scenario && v.scenario.IsMap()) variant["scenario"] = v.scenario;
    for (const std::string& f : v.scenario_files) {
      variant["scenarios"].push_back(absolute(f));
    }
    for (const std::string& p : v.planners) variant["planners"].push_back(p);
    if (!v.predictor.empty()) variant["predictor"] = predictor(v.predictor);
    if (!v.perception.empty()) variant["perception"] = v.perception;
    root["variants"].push_back(variant);
  }
  return root;
}

int WriteSlurmScript(const ExperimentOptions& options,
                     const ExperimentSpec& spec, size_t total) {
  const int tasks = options.array_size > 0
                        ? options.array_size
                        : static_cast<int>(std::min<size_t>(total, 10));
  const fs::path out = fs::absolute(options.out).lexically_normal();
  fs::create_directories(out / "logs");
  // The tool itself is copied next to the script: a rebuild while the array
  // waits in the queue does not change what its tasks run.
  const fs::path tool = out / "mpteb";
  fs::copy_file("/proc/self/exe", tool, fs::copy_options::overwrite_existing);
  const fs::path experiment = out / "experiment.yaml";
  {
    YAML::Emitter emitter;
    emitter << StandaloneExperiment(spec);
    std::ofstream file(experiment);
    file << "# Written by `mpteb experiment " << options.file
         << " --slurm`: the same grid, every file by absolute path.\n"
         << emitter.c_str() << "\n";
    if (!file) throw InputError(experiment.string() + ": cannot write file");
  }
  // The copy must be the same grid.
  const ExperimentSpec copy = LoadExperiment(experiment.string());
  if (GridHash(ExpandGrid(copy)) != GridHash(ExpandGrid(spec))) {
    throw InputError(experiment.string() +
                     ": the standalone copy is not the same grid (a bug)");
  }
  const fs::path script = out / (spec.name + ".sbatch");
  std::ofstream s(script);
  s << "#!/bin/bash\n"
    << "# Slurm array of `mpteb experiment " << options.file << "`: " << total
    << " episodes in " << tasks << " tasks.\n"
    << "# Submit: sbatch " << script.string() << "\n"
    << "# Then:   " << tool.string() << " merge " << out.string()
    << "/shard_* --out " << out.string() << "/merged\n"
    << "#SBATCH --job-name=" << spec.name << "\n"
    << "#SBATCH --array=0-" << tasks - 1 << "\n"
    << "#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --output=" << out.string() << "/logs/shard_%a.log\n"
    << "set -euo pipefail\n"
    << "task=${SLURM_ARRAY_TASK_ID:?run this script with sbatch}\n"
    << "# --resume: a requeued task continues what it had finished.\n"
    << "exec " << ShellQuote(tool.string()) << " experiment "
    << ShellQuote(experiment.string()) << " --shard \"$task/" << tasks
    << "\" --jobs 1 --threads " << options.cpus_per_task
    << (options.keep_episode_files ? "" : " --no-episode-files")
    << (options.bands ? " --bands" : "") << " --resume --out "
    << ShellQuote(out.string()) << "/shard_\"$task\"\n";
  s.close();
  if (!s) throw InputError(script.string() + ": cannot write file");
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec,
                  fs::perm_options::add);
  std::printf(
      "wrote %s (%d array tasks, %d CPU%s each, %zu episodes)\n"
      "submit:  sbatch %s\n"
      "merge:   %s merge %s/shard_* --out %s/merged\n",
      script.string().c_str(), tasks, options.cpus_per_task,
      options.cpus_per_task == 1 ? "" : "s", total, script.string().c_str(),
      tool.string().c_str(), out.string().c_str(), out.string().c_str());
  return 0;
}

bool IsEmptyDirectory(const fs::path& dir) {
  return !fs::exists(dir) ||
         (fs::is_directory(dir) &&
          fs::directory_iterator(dir) == fs::directory_iterator());
}

int RunExperimentCommand(const ExperimentOptions& options) {
  const ExperimentSpec spec = LoadExperiment(options.file);
  const std::vector<RunSpec> grid = ExpandGrid(spec);
  std::vector<RunSpec> runs = grid;
  int shard = 0;
  int shards = 1;
  if (!options.shard.empty()) {
    ParseShard(options.shard, &shard, &shards);
    runs = SelectShard(runs, shard, shards);
  }
  if (options.count) {
    std::printf("%zu\n", runs.size());
    return 0;
  }
  if (options.slurm) return WriteSlurmScript(options, spec, grid.size());

  // Every cell checked before the first episode; the robot the planners
  // get, and where the scenarios and the parameters disagree on it.
  std::vector<std::string> robot;
  ValidateGrid(spec, grid, options.threads, &robot);
  for (const std::string& line : robot) {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  GridIdentity identity;
  identity.name = spec.name;
  identity.grid_hash = GridHash(grid);
  identity.total_runs = static_cast<int>(grid.size());
  identity.shard = shard;
  identity.num_shards = shards;

  const fs::path out = options.out;
  const fs::path grid_json = out / "grid.json";
  const fs::path exact = out / "runs_exact.csv";
  const std::string runs_directory =
      options.keep_episode_files ? (out / "runs").string() : std::string();
  RunTable done;  // finished before (--resume)
  if (!IsEmptyDirectory(out)) {
    if (options.force) {
      for (const auto& entry : fs::directory_iterator(out)) {
        fs::remove_all(entry.path());
      }
    } else if (options.resume) {
      const GridIdentity before = ReadGridIdentity(grid_json.string());
      if (before.grid_hash != identity.grid_hash ||
          before.shard != identity.shard ||
          before.num_shards != identity.num_shards) {
        throw InputError(grid_json.string() +
                         ": --resume of another grid or shard (it "
                         "holds '" +
                         before.name + "' " + before.grid_hash + " shard " +
                         std::to_string(before.shard) + "/" +
                         std::to_string(before.num_shards) + ", this is '" +
                         spec.name + "' " + identity.grid_hash + " shard " +
                         std::to_string(shard) + "/" + std::to_string(shards) +
                         "); --force starts it anew");
      }
      if (fs::exists(exact)) {
        const RunTable table = ReadRunsCsv(exact.string());
        done.metric_names = table.metric_names;
        std::set<int> mine;
        for (const RunSpec& r : runs) mine.insert(r.index);
        std::map<int, const RunSpec*> by_index;
        for (const RunSpec& r : runs) by_index[r.index] = &r;
        for (const RunRow& row : table.rows) {
          const auto it = by_index.find(row.index);
          if (it == by_index.end()) continue;
          // An episode's folder appears whole (episode.h) or not at all.
          if (!runs_directory.empty() &&
              !fs::is_regular_file(
                  fs::path(EpisodeDirectory(runs_directory, *it->second)) /
                  "metrics.json")) {
            continue;
          }
          done.rows.push_back(row);
          by_index.erase(it);
        }
      }
    } else {
      throw InputError(out.string() +
                       ": not empty (an earlier run?): --resume continues "
                       "it, --force deletes it first");
    }
  }
  fs::create_directories(out);
  WriteGridIdentity(identity, grid_json.string());
  std::set<int> skip;
  for (const RunRow& row : done.rows) skip.insert(row.index);
  std::vector<RunSpec> todo;
  for (const RunSpec& r : runs) {
    if (!skip.count(r.index)) todo.push_back(r);
  }
  // Rows go to runs_exact.csv as episodes finish, so that a failure or a
  // killed task keeps them; it is rewritten whole (sorted) at the end.
  {
    std::ofstream rewrite(exact);
    if (!done.rows.empty()) {
      rewrite << RunsCsvHeader(done.metric_names) << "\n";
      for (const RunRow& row : done.rows)
        rewrite << FormatExactRow(row) << "\n";
    }
    if (!rewrite) throw InputError(exact.string() + ": cannot write file");
  }
  std::ofstream append(exact, std::ios::app);
  bool have_header = !done.rows.empty();
  RunTable finished = done;

  std::printf(
      "experiment %s: %zu episodes%s on %d jobs%s\n", spec.name.c_str(),
      runs.size(), shards > 1 ? (" (shard " + options.shard + ")").c_str() : "",
      options.jobs,
      skip.empty()
          ? ""
          : (", " + std::to_string(skip.size()) + " finished before").c_str());
  std::fflush(stdout);
  ProgressBar bar("episodes");
  ExperimentRunOptions run_options;
  run_options.jobs = options.jobs;
  run_options.runs_directory = runs_directory;
  run_options.planner_threads = options.threads;
  run_options.write_bands = options.bands;
  const int already = static_cast<int>(skip.size());
  run_options.progress = [&](int n, int) {
    bar.Update(already + n, static_cast<int>(runs.size()));
  };
  run_options.finished = [&](const std::vector<std::string>& names,
                             const RunRow& row) {
    if (!have_header) {
      append << RunsCsvHeader(names) << "\n";
      have_header = true;
      finished.metric_names = names;
    } else if (finished.metric_names.empty()) {
      finished.metric_names = names;
    }
    append << FormatExactRow(row) << "\n";
    append.flush();
    finished.rows.push_back(row);
  };
  try {
    RunExperiment(todo, spec.num_samples, run_options);
  } catch (...) {
    bar.Finish();
    append.close();
    std::sort(
        finished.rows.begin(), finished.rows.end(),
        [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
    if (!finished.rows.empty()) {
      WriteRunsCsv(finished, (out / "runs.csv").string());
    }
    std::fprintf(stderr,
                 "mpteb: %zu of %zu episodes finished; they are in %s/runs.csv "
                 "(--resume continues)\n",
                 finished.rows.size(), runs.size(), out.string().c_str());
    throw;
  }
  bar.Finish();
  append.close();
  std::sort(finished.rows.begin(), finished.rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  WriteExperimentOutputs(finished, "Experiment " + spec.name, out.string());
  std::printf("wrote %s/runs.csv, summary.csv, summary.md (%.1f s)\n",
              out.string().c_str(), bar.ElapsedSeconds());
  return 0;
}

int RunMerge(const std::vector<std::string>& directories,
             const std::string& out, bool allow_partial) {
  const MergedShards merged = MergeShards(directories, allow_partial);
  if (!merged.missing.empty()) {
    std::fprintf(stderr, "mpteb: warning: partial merge: %s\n",
                 merged.missing.c_str());
  }
  WriteExperimentOutputs(merged.table, merged.title, out);
  std::printf("merged %zu runs from %zu directories into %s\n",
              merged.table.rows.size(), directories.size(), out.c_str());
  return 0;
}

struct TableOptions {
  std::string out = "out/table1";
  int jobs = 2;
  int threads = 2;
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
  // Table 1 runs the paper's pipeline; say where it differs from what
  // `mpteb run` and `mpteb experiment` use by default.
  const EpisodeOptions episode_defaults;
  if (spec.predictors[0] != episode_defaults.predictor ||
      spec.perceptions[0] != episode_defaults.perception) {
    std::printf(
        "note: mpteb run and mpteb experiment default to predictor %s, "
        "perception %s\n",
        episode_defaults.predictor.c_str(),
        episode_defaults.perception.c_str());
  }
  std::fflush(stdout);
  ProgressBar bar("episodes");
  const std::string runs_directory = (fs::path(options.out) / "runs").string();
  ExperimentRunOptions run_options;
  run_options.jobs = options.jobs;
  run_options.runs_directory = runs_directory;
  run_options.planner_threads = options.threads;
  run_options.progress = [&](int done, int total) { bar.Update(done, total); };
  const RunTable table = RunExperiment(runs, spec.num_samples, run_options);
  bar.Finish();
  WriteExperimentOutputs(table, "Table 1 experiment", options.out);
  WriteTable1(table, options.out);
  const std::vector<std::string> figures =
      ComposeTable1Figures(table, runs_directory, options.out);
  PrintTable1(table);
  std::printf(
      "wrote %s/table1.csv, table1.md, %zu figures, runs.csv, "
      "summary.csv, summary.md (%.1f s)\n",
      options.out.c_str(), figures.size(), bar.ElapsedSeconds());
  return 0;
}

}  // namespace

void AddTableCommand(CLI::App& app, CommandAction* selected) {
  auto options = std::make_shared<TableOptions>();
  CLI::App* sub = app.add_subcommand(
      "table",
      "Reproduce the paper's Table 1 (4 scenarios x dwa, teb, mpteb "
      "x 10 seeds)");
  sub->add_option("--out", options->out, "Output directory");
  sub->add_option("--jobs", options->jobs, "Episodes run in parallel")
      ->check(CLI::Range(1, 256));
  sub->add_option("--threads", options->threads,
                  "TBB threads of each hteb/mpteb planner")
      ->check(CLI::Range(1, 256));
  sub->add_option("--seeds", options->table.num_seeds, "Seeds 1..N per cell")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--predictor", options->table.predictor,
                  "Predictor (cv, linear, sgan, oracle or a model file)")
      ->default_str(DefaultTable1Predictor());
  sub->add_option("--perception", options->table.perception,
                  "gt or sim (sim: the paper's RGB-D pipeline)")
      ->check(CLI::IsMember({"gt", "sim"}));
  sub->callback([options, selected] {
    *selected = [options] { return RunTable1(*options); };
  });
}

void AddExperimentCommand(CLI::App& app, CommandAction* selected) {
  auto options = std::make_shared<ExperimentOptions>();
  CLI::App* sub = app.add_subcommand(
      "experiment",
      "Run a grid of episodes: scenarios x planners x variants "
      "x seeds");
  sub->add_option("file", options->file, "Experiment YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", options->out,
                  "Output directory (required unless --count)");
  sub->add_option("--jobs", options->jobs, "Episodes run in parallel")
      ->check(CLI::Range(1, 256));
  sub->add_option("--threads", options->threads,
                  "TBB threads of each hteb/mpteb planner")
      ->check(CLI::Range(1, 256));
  sub->add_option("--shard", options->shard,
                  "Run only shard I of N (0-based, e.g. 3/8)");
  CLI::Option* no_files =
      sub->add_flag("!--no-episode-files", options->keep_episode_files,
                    "Do not write each episode's files under OUT/runs/")
          ->default_str("");
  sub->add_flag("--bands", options->bands,
                "Each episode also writes bands.csv (its plans and "
                "predictions, for mpteb report)")
      ->excludes(no_files);
  sub->add_flag("--count", options->count,
                "Print the number of episodes (of the shard) and exit");
  sub->add_flag("--slurm", options->slurm,
                "Write OUT/<name>.sbatch, a Slurm array job of the grid");
  sub->add_option("--array-size", options->array_size,
                  "With --slurm: array tasks")
      ->default_str("the episodes, at most 10")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--cpus-per-task", options->cpus_per_task,
                  "With --slurm: CPUs of each task (its --threads)")
      ->check(CLI::Range(1, 256));
  sub->add_flag("--resume", options->resume,
                "Continue an earlier run into OUT (same grid and shard)");
  sub->add_flag("--force", options->force,
                "Delete what OUT holds before running");
  sub->callback([options, selected] {
    if (!options->shard.empty()) {
      int a = 0;
      int b = 0;
      ParseShard(options->shard, &a, &b);
    }
    if (options->out.empty() && !options->count) {
      throw CLI::RequiredError("--out");
    }
    if (options->resume && options->force) {
      throw CLI::ValidationError("--resume",
                                 "--resume and --force exclude each other");
    }
    if (options->slurm && !options->shard.empty()) {
      throw CLI::ValidationError("--slurm", "--slurm makes its own shards");
    }
    *selected = [options] { return RunExperimentCommand(*options); };
  });
}

void AddMergeCommand(CLI::App& app, CommandAction* selected) {
  auto directories = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("out/merged");
  auto allow_partial = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "merge", "Join the shards of an experiment into one summary");
  sub->add_option("directories", *directories,
                  "Output directories of the shards")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", *out, "Output directory");
  sub->add_flag("--allow-partial", *allow_partial,
                "Merge even when runs are missing (says which)");
  sub->callback([directories, out, allow_partial, selected] {
    *selected = [directories, out, allow_partial] {
      return RunMerge(*directories, *out, *allow_partial);
    };
  });
}

}  // namespace mpteb
