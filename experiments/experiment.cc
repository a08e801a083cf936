#include "experiments/experiment.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "experiments/episode.h"
#include "framework/input_error.h"
#include "framework/yaml_include.h"
#include "framework/yaml_util.h"
#include "glog/logging.h"
#include "planners/planner_factory.h"

#ifndef MPTEB_SOURCE_DIR
#error "MPTEB_SOURCE_DIR must be defined by the build"
#endif

namespace mpteb {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> GetStrings(const YamlMap& map, const std::string& key,
                                    const std::vector<std::string>& fallback) {
  if (!map.Has(key)) return fallback;
  const YAML::Node node = map.node()[key];
  std::vector<std::string> out;
  if (node.IsScalar()) {
    out.push_back(node.as<std::string>());
  } else if (node.IsSequence() && node.size() > 0) {
    for (const YAML::Node& item : node) {
      if (!item.IsScalar()) map.Fail(key, "expected a list of names");
      out.push_back(item.as<std::string>());
    }
  } else {
    map.Fail(key, "expected a name or a non-empty list of names");
  }
  return out;
}

// A params value: an inline map or a file name relative to `base`.
// *source names it for messages.
YAML::Node ReadParams(const YamlMap& map, const std::string& key,
                      const std::string& base, std::string* source) {
  *source = map.source() + ": " + map.KeyPath(key);
  if (!map.Has(key)) return YAML::Node();
  const YAML::Node node = map.node()[key];
  if (node.IsMap()) {
    return ResolveYamlIncludes(YAML::Clone(node), base, map.source());
  }
  if (node.IsScalar()) {
    fs::path file = node.as<std::string>();
    if (file.is_relative()) file = fs::path(base) / file;
    *source = file.lexically_normal().string();
    return LoadYamlFileWithIncludes(file.string());
  }
  map.Fail(key, "expected a map of planner parameters or a file name");
}

// fs::is_regular_file that answers false where the path cannot be looked
// at (a name too long, a component that is a file): the caller's message
// then names the key, instead of a std::filesystem_error escaping.
bool IsRegularFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

std::string ResolveScenario(const YamlMap& map, const std::string& name,
                            const std::string& base) {
  std::vector<fs::path> tries;
  fs::path given = name;
  if (given.is_absolute()) {
    tries.push_back(given);
  } else {
    tries.push_back(fs::path(base) / given);
    tries.push_back(fs::path(DefaultScenarioDirectory()) / given);
  }
  const size_t count = tries.size();
  for (size_t i = 0; i < count; ++i) {
    if (tries[i].extension() != ".yaml") {
      tries.push_back(fs::path(tries[i].string() + ".yaml"));
    }
  }
  for (const fs::path& p : tries) {
    if (IsRegularFile(p)) return p.lexically_normal().string();
  }
  map.Fail("scenarios", "no scenario file '" + name + "' (looked in " + base +
                            " and " + DefaultScenarioDirectory() + ")");
}

// YAML with map keys sorted, so that equal parameters hash equally.
void Canonical(const YAML::Node& node, std::ostream& out) {
  if (!node || node.IsNull()) {
    out << "~";
  } else if (node.IsScalar()) {
    out << node.Scalar().size() << ":" << node.Scalar();
  } else if (node.IsSequence()) {
    out << "[";
    for (const YAML::Node& item : node) {
      Canonical(item, out);
      out << ",";
    }
    out << "]";
  } else {
    std::map<std::string, YAML::Node> sorted;
    for (const auto& item : node) {
      sorted[item.first.as<std::string>()] = item.second;
    }
    out << "{";
    for (const auto& [key, value] : sorted) {
      out << key.size() << ":" << key << "=";
      Canonical(value, out);
      out << ",";
    }
    out << "}";
  }
}

uint64_t Fnv1a(const std::string& bytes, uint64_t hash = 1469598103934665603ULL) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// CSV fields here never hold commas or quotes (names are checked).
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string FormatNumber(double v) {
  if (std::isnan(v)) return "nan";
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

const std::vector<std::string>& KeyColumns() {
  static const std::vector<std::string> columns = {
      "run",        "scenario", "planner", "variant",    "predictor",
      "perception", "seed",     "config_hash"};
  return columns;
}

void CheckName(const YamlMap& map, const std::string& key,
               const std::string& name) {
  if (name.empty() ||
      name.find_first_of(",\"\n\r|") != std::string::npos) {
    map.Fail(key, "name '" + name +
                      "' must be non-empty and free of , \" | and newlines");
  }
}

// The cell of an episode: everything but the seed.  Names never hold '|'
// (CheckName).
std::string CellKeyOf(const std::string& scenario, const std::string& variant,
                      const std::string& planner, const std::string& predictor,
                      const std::string& perception) {
  return scenario + "|" + variant + "|" + planner + "|" + predictor + "|" +
         perception;
}

void CheckPlanner(const YamlMap& map, const std::string& key,
                  const std::string& name) {
  const std::vector<std::string> known = PlannerNames();
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  std::string list;
  for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
  map.Fail(key, "unknown planner '" + name + "' (known: " + list + ")");
}

// A predictor: a built-in name, or a model file relative to the working
// directory (kept as written) or else to the experiment file.
std::string ResolvePredictor(const YamlMap& map, const std::string& key,
                             const std::string& name,
                             const std::string& base) {
  if (name == "cv" || name == "linear" || name == "sgan" || name == "oracle") {
    return name;
  }
  CheckName(map, key, name);
  if (IsRegularFile(name)) return name;
  const fs::path beside = fs::path(base) / name;
  if (IsRegularFile(beside)) return beside.lexically_normal().string();
  map.Fail(key, "unknown predictor '" + name +
                    "' (cv, linear, sgan, oracle or a Social GAN model file; "
                    "no such file here or in " + base + ")");
}

}  // namespace

std::string DefaultScenarioDirectory() {
  return std::string(MPTEB_SOURCE_DIR) + "/experiments/scenarios";
}

ExperimentSpec ParseExperiment(const YAML::Node& node,
                               const std::string& source,
                               const std::string& base_directory) {
  if (!node.IsMap()) throw InputError(source + ": expected a map");
  const YamlMap map(node, source);
  map.CheckKeys({"name", "scenarios", "planners", "seeds", "predictors",
                 "perceptions", "num_samples", "params", "variants"});
  ExperimentSpec spec;
  spec.source = source;
  spec.name = map.GetString("name", fs::path(source).stem().string());
  CheckName(map, "name", spec.name);
  if (!map.Has("scenarios")) map.Fail("scenarios", "required");
  for (const std::string& s : GetStrings(map, "scenarios", {})) {
    spec.scenario_files.push_back(ResolveScenario(map, s, base_directory));
  }
  if (!map.Has("planners")) map.Fail("planners", "required");
  spec.planners = GetStrings(map, "planners", {});
  for (const std::string& p : spec.planners) CheckPlanner(map, "planners", p);

  if (!map.Has("seeds")) map.Fail("seeds", "required");
  const YAML::Node seeds = node["seeds"];
  if (seeds.IsMap()) {
    const YamlMap s = map.GetMap("seeds");
    s.CheckKeys({"first", "count"});
    const int first = s.GetInt("first", 0, 0, 2147483647);
    const int count = s.GetInt("count", 1, 100000);
    for (int i = 0; i < count; ++i) {
      spec.seeds.push_back(static_cast<uint64_t>(first) + i);
    }
  } else {
    const std::vector<double> values = map.GetDoubles("seeds", -1);
    for (double v : values) {
      if (v < 0 || v > 2147483647.0 || v != std::floor(v)) {
        map.Fail("seeds", "seeds must be whole numbers in [0, 2147483647]");
      }
      spec.seeds.push_back(static_cast<uint64_t>(v));
    }
  }
  if (spec.seeds.empty()) map.Fail("seeds", "at least one seed");
  spec.predictors = GetStrings(map, "predictors", spec.predictors);
  for (std::string& p : spec.predictors) {
    p = ResolvePredictor(map, "predictors", p, base_directory);
  }
  spec.perceptions = GetStrings(map, "perceptions", spec.perceptions);
  for (const std::string& p : spec.perceptions) {
    if (p != "gt" && p != "sim") map.Fail("perceptions", "gt or sim, not " + p);
  }
  spec.num_samples = map.GetInt("num_samples", spec.num_samples, 1, 100);
  spec.params = ReadParams(map, "params", base_directory, &spec.params_source);

  if (map.Has("variants")) {
    spec.variants.clear();
    std::set<std::string> names;
    for (const YamlMap& v : map.GetMapSequence("variants")) {
      v.CheckKeys({"name", "params", "scenario", "scenarios", "planners",
                   "predictor", "perception"});
      ExperimentVariant variant;
      variant.name = v.GetString("name");
      CheckName(v, "name", variant.name);
      if (!names.insert(variant.name).second) {
        v.Fail("name", "duplicate variant name '" + variant.name + "'");
      }
      std::string unused;
      variant.params = ReadParams(v, "params", base_directory, &unused);
      if (v.Has("scenario")) {
        if (!v.node()["scenario"].IsMap()) {
          v.Fail("scenario", "expected a map of scenario keys to override");
        }
        variant.scenario = YAML::Clone(v.node()["scenario"]);
      }
      for (const std::string& name : GetStrings(v, "scenarios", {})) {
        const std::string file = ResolveScenario(v, name, base_directory);
        if (std::find(spec.scenario_files.begin(), spec.scenario_files.end(),
                      file) == spec.scenario_files.end()) {
          v.Fail("scenarios",
                 "'" + name + "' is not one of the experiment's scenarios");
        }
        variant.scenario_files.push_back(file);
      }
      variant.planners = GetStrings(v, "planners", {});
      for (const std::string& p : variant.planners) {
        CheckPlanner(v, "planners", p);
      }
      variant.predictor = v.GetString("predictor", "");
      if (!variant.predictor.empty()) {
        variant.predictor = ResolvePredictor(v, "predictor", variant.predictor,
                                             base_directory);
      }
      variant.perception = v.GetEnum("perception", {"", "gt", "sim"}, "");
      spec.variants.push_back(variant);
    }
    if (spec.variants.empty()) map.Fail("variants", "at least one variant");
  }
  return spec;
}

ExperimentSpec LoadExperiment(const std::string& path) {
  const YAML::Node node = LoadYamlFile(path);
  std::string base = fs::path(path).parent_path().string();
  if (base.empty()) base = ".";
  return ParseExperiment(node, path, base);
}

std::string RunSpec::CellKey() const {
  return CellKeyOf(scenario, variant, planner, predictor, perception);
}

std::string RunRow::CellKey() const {
  return CellKeyOf(scenario, variant, planner, predictor, perception);
}

std::string ConfigHash(const RunSpec& run, int num_samples) {
  std::ostringstream s;
  s << ReadFileBytes(run.scenario_file) << "\n"
    << run.planner << "\n"
    << run.predictor << "\n"
    << run.perception << "\n"
    << num_samples << "\n";
  Canonical(run.params, s);
  s << "\n";
  Canonical(run.scenario_overrides, s);
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx",
                static_cast<unsigned long long>(Fnv1a(s.str())));
  return hex;
}

std::vector<RunSpec> ExpandGrid(const ExperimentSpec& spec) {
  std::vector<RunSpec> runs;
  for (const std::string& file : spec.scenario_files) {
    for (size_t v = 0; v < spec.variants.size(); ++v) {
      const ExperimentVariant& variant = spec.variants[v];
      if (!variant.scenario_files.empty() &&
          std::find(variant.scenario_files.begin(),
                    variant.scenario_files.end(),
                    file) == variant.scenario_files.end()) {
        continue;
      }
      const YAML::Node params = MergeYaml(spec.params, variant.params);
      for (const std::string& planner : spec.planners) {
        if (!variant.planners.empty() &&
            std::find(variant.planners.begin(), variant.planners.end(),
                      planner) == variant.planners.end()) {
          continue;
        }
        const std::vector<std::string> predictors =
            variant.predictor.empty()
                ? spec.predictors
                : std::vector<std::string>{variant.predictor};
        const std::vector<std::string> perceptions =
            variant.perception.empty()
                ? spec.perceptions
                : std::vector<std::string>{variant.perception};
        for (const std::string& predictor : predictors) {
          for (const std::string& perception : perceptions) {
            RunSpec base;
            base.scenario_file = file;
            base.scenario = fs::path(file).stem().string();
            base.planner = planner;
            base.variant = variant.name;
            base.variant_index = static_cast<int>(v);
            base.predictor = predictor;
            base.perception = perception;
            base.params = params;
            base.scenario_overrides = variant.scenario;
            base.config_hash = ConfigHash(base, spec.num_samples);
            for (uint64_t seed : spec.seeds) {
              RunSpec run = base;
              run.seed = seed;
              run.render = seed == spec.seeds.front();
              run.index = static_cast<int>(runs.size());
              runs.push_back(run);
            }
          }
        }
      }
    }
  }
  return runs;
}

std::vector<RunSpec> SelectShard(const std::vector<RunSpec>& runs, int shard,
                                 int num_shards) {
  CHECK_GE(num_shards, 1);
  CHECK_GE(shard, 0);
  CHECK_LT(shard, num_shards);
  std::vector<RunSpec> out;
  for (const RunSpec& r : runs) {
    if (r.index % num_shards == shard) out.push_back(r);
  }
  return out;
}

std::string GridHash(const std::vector<RunSpec>& runs) {
  uint64_t hash = Fnv1a("mpteb grid\n");
  for (const RunSpec& r : runs) {
    hash = Fnv1a(std::to_string(r.index) + "|" + r.CellKey() + "|" +
                     r.config_hash + "|" + std::to_string(r.seed) + "\n",
                 hash);
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx",
                static_cast<unsigned long long>(hash));
  return hex;
}

void ValidateGrid(const ExperimentSpec& spec, const std::vector<RunSpec>& runs,
                  int planner_threads, std::vector<std::string>* robot) {
  // The base parameters alone, so that their errors name their own file.
  ReadPlannerParams(spec.params, spec.params_source);
  auto variant_source = [&](int v) {
    return spec.source + ": variants[" + std::to_string(v) + "] (" +
           spec.variants[v].name + ")";
  };
  for (size_t v = 0; v < spec.variants.size(); ++v) {
    if (!spec.variants[v].params || spec.variants[v].params.IsNull()) continue;
    ReadPlannerParams(MergeYaml(spec.params, spec.variants[v].params),
                      variant_source(v) + ".params");
  }
  std::set<std::string> cells_checked;
  // Limits text -> the scenario/variant cells with them, in grid order.
  std::vector<std::pair<std::string, std::vector<std::string>>> limit_lines;
  std::vector<std::string> notes;
  auto add_limits = [&](const RobotLimits& limits, const RunSpec& run) {
    const std::string text = limits.ToString();
    const std::string cell = run.scenario + "/" + run.variant;
    auto it = std::find_if(limit_lines.begin(), limit_lines.end(),
                           [&](const auto& l) { return l.first == text; });
    if (it == limit_lines.end()) {
      limit_lines.push_back({text, {}});
      it = limit_lines.end() - 1;
    }
    if (std::find(it->second.begin(), it->second.end(), cell) ==
        it->second.end()) {
      it->second.push_back(cell);
    }
    for (const std::string& note : limits.disagreements) {
      if (std::find(notes.begin(), notes.end(), note) == notes.end()) {
        notes.push_back(note);
      }
    }
  };
  for (const RunSpec& run : runs) {
    const std::string cell = run.CellKey() + "|" + run.config_hash;
    if (!cells_checked.insert(cell).second) continue;
    EpisodeOptions options;
    options.scenario_file = run.scenario_file;
    options.planner = run.planner;
    options.seed = run.seed;
    options.perception = run.perception;
    options.predictor = run.predictor;
    options.num_samples = spec.num_samples;
    options.planner_threads = planner_threads;
    options.params = YAML::Clone(run.params);
    const ExperimentVariant& variant = spec.variants[run.variant_index];
    options.params_source =
        variant.params && !variant.params.IsNull()
            ? variant_source(run.variant_index) + ".params"
            : spec.params_source;
    // Without the variant's overrides first: the scenario file's own errors
    // name it.
    RobotLimits limits = CheckEpisodeInput(options);
    if (run.scenario_overrides && !run.scenario_overrides.IsNull()) {
      options.scenario_overrides = YAML::Clone(run.scenario_overrides);
      try {
        limits = CheckEpisodeInput(options);
      } catch (const InputError& e) {
        throw InputError(variant_source(run.variant_index) +
                         ".scenario (merged into " + run.scenario_file +
                         "): " + e.what());
      }
    }
    add_limits(limits, run);
  }
  if (robot == nullptr) return;
  for (const auto& [text, cells] : limit_lines) {
    std::string which = cells.front();
    if (cells.size() > 1) {
      which = std::to_string(cells.size()) + " cells: " + which + ", ...";
    }
    robot->push_back("robot limits (" + which + "): " + text);
  }
  for (const std::string& note : notes) robot->push_back("note: " + note);
}

void WriteGridIdentity(const GridIdentity& identity, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  out << "{\n  \"name\": \"" << identity.name << "\",\n  \"grid_hash\": \""
      << identity.grid_hash << "\",\n  \"total_runs\": " << identity.total_runs
      << ",\n  \"shard\": " << identity.shard
      << ",\n  \"num_shards\": " << identity.num_shards << "\n}\n";
  if (!out) throw InputError(path + ": write failed");
}

GridIdentity ReadGridIdentity(const std::string& path) {
  if (!IsRegularFile(path)) {
    throw InputError(path +
                     ": no such file (every `mpteb experiment` folder has "
                     "one; is this an experiment's output folder?)");
  }
  const YamlMap map(LoadYamlFile(path), path);
  map.CheckKeys({"name", "grid_hash", "total_runs", "shard", "num_shards"});
  GridIdentity id;
  id.name = map.GetString("name");
  id.grid_hash = map.GetString("grid_hash");
  id.total_runs = map.GetInt("total_runs", 1, 100000000);
  id.num_shards = map.GetInt("num_shards", 1, 100000000);
  id.shard = map.GetInt("shard", 0, id.num_shards - 1);
  return id;
}

RunTable RunExperiment(const std::vector<RunSpec>& runs, int num_samples,
                       int jobs, const std::string& runs_directory,
                       const std::function<void(int, int)>& progress) {
  ExperimentRunOptions options;
  options.jobs = jobs;
  options.runs_directory = runs_directory;
  options.progress = progress;
  return RunExperiment(runs, num_samples, options);
}

namespace {

RunRow RowOf(const RunSpec& run, const EpisodeResult& result) {
  RunRow row;
  row.index = run.index;
  row.scenario = run.scenario;
  row.planner = run.planner;
  row.variant = run.variant;
  row.predictor = run.predictor;
  row.perception = run.perception;
  row.seed = run.seed;
  row.config_hash = run.config_hash;
  for (const auto& [name, value] : result.metrics) {
    row.metrics.push_back(value);
  }
  return row;
}

std::vector<std::string> MetricNames(const EpisodeResult& result) {
  std::vector<std::string> names;
  for (const auto& [name, value] : result.metrics) names.push_back(name);
  return names;
}

}  // namespace

RunTable RunExperiment(const std::vector<RunSpec>& runs, int num_samples,
                       const ExperimentRunOptions& run_options) {
  const int jobs = run_options.jobs;
  const std::string& runs_directory = run_options.runs_directory;
  CHECK_GE(jobs, 1);
  std::vector<EpisodeResult> results(runs.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;  // progress, finished and the first error
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= runs.size()) return;
      const RunSpec& run = runs[i];
      EpisodeOptions options;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (error) return;
        // yaml-cpp nodes share their memory between copies and are not
        // safe to read from two threads (runs without variants share one
        // params tree: the predictor ablation crashed in yaml-cpp's
        // memory merge).  Each episode gets deep copies, made under the
        // lock.
        options.params = YAML::Clone(run.params);
        options.scenario_overrides = YAML::Clone(run.scenario_overrides);
      }
      options.scenario_file = run.scenario_file;
      options.planner = run.planner;
      options.seed = run.seed;
      options.perception = run.perception;
      options.predictor = run.predictor;
      options.params_source = run.scenario + "/" + run.variant + " params";
      options.num_samples = num_samples;
      options.planner_threads = run_options.planner_threads;
      if (!runs_directory.empty()) {
        options.out_dir = EpisodeDirectory(runs_directory, run);
        options.render = run.render;
        options.write_bands = run_options.write_bands;
      }
      try {
        results[i] = RunEpisode(options);
        // Only the metrics are kept: an episode's cycles (each with its
        // band's edge counts and costs per type) would grow a long sweep
        // by ~0.25 MB per episode (LongRunTest).
        results[i].cycles = std::vector<CycleRecord>();
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        return;
      }
      const int finished = ++done;
      std::lock_guard<std::mutex> lock(mutex);
      if (run_options.finished) {
        run_options.finished(MetricNames(results[i]), RowOf(run, results[i]));
      }
      if (run_options.progress) {
        run_options.progress(finished, static_cast<int>(runs.size()));
      }
    }
  };
  std::vector<std::thread> threads;
  const int count = std::min<int>(jobs, std::max<size_t>(runs.size(), 1));
  for (int j = 0; j < count; ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);

  RunTable table;
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::vector<std::string> names = MetricNames(results[i]);
    if (i == 0) {
      table.metric_names = names;
    } else if (names != table.metric_names) {
      // Planners report the same metrics; a difference is a bug.
      LOG(FATAL) << "episode " << runs[i].index << " reports other metrics";
    }
    table.rows.push_back(RowOf(runs[i], results[i]));
  }
  return table;
}

std::string EpisodeDirectory(const std::string& runs_directory,
                             const RunSpec& run) {
  std::string dir = (fs::path(runs_directory) / run.scenario / run.variant /
                     run.planner / ("seed_" + std::to_string(run.seed)))
                        .string();
  if (run.predictor != "cv" || run.perception != "gt") {
    dir += "_" + fs::path(run.predictor).stem().string() + "_" +
           run.perception;
  }
  return dir;
}

std::string EpisodeDirectory(const std::string& runs_directory,
                             const RunRow& row) {
  RunSpec run;
  run.scenario = row.scenario;
  run.variant = row.variant;
  run.planner = row.planner;
  run.predictor = row.predictor;
  run.perception = row.perception;
  run.seed = row.seed;
  return EpisodeDirectory(runs_directory, run);
}

std::string RunsCsvHeader(const std::vector<std::string>& metric_names) {
  std::string out;
  for (size_t i = 0; i < KeyColumns().size(); ++i) {
    out += (i ? "," : "") + KeyColumns()[i];
  }
  for (const std::string& m : metric_names) out += "," + m;
  return out;
}

std::string FormatExactRow(const RunRow& r) {
  std::string out = std::to_string(r.index) + "," + r.scenario + "," +
                    r.planner + "," + r.variant + "," + r.predictor + "," +
                    r.perception + "," + std::to_string(r.seed) + "," +
                    r.config_hash;
  char buffer[40];
  for (double v : r.metrics) {
    if (std::isnan(v)) {
      out += ",nan";
    } else {
      std::snprintf(buffer, sizeof(buffer), ",%.17g", v);
      out += buffer;
    }
  }
  return out;
}

void WriteRunsExactCsv(const RunTable& table, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  out << RunsCsvHeader(table.metric_names) << "\n";
  for (const RunRow& r : table.rows) out << FormatExactRow(r) << "\n";
  if (!out) throw InputError(path + ": write failed");
}

void WriteRunsCsv(const RunTable& table, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  for (size_t i = 0; i < KeyColumns().size(); ++i) {
    out << (i ? "," : "") << KeyColumns()[i];
  }
  for (const std::string& m : table.metric_names) out << "," << m;
  out << "\n";
  for (const RunRow& r : table.rows) {
    out << r.index << "," << r.scenario << "," << r.planner << ","
        << r.variant << "," << r.predictor << "," << r.perception << ","
        << r.seed << "," << r.config_hash;
    for (double v : r.metrics) out << "," << FormatNumber(v);
    out << "\n";
  }
  if (!out) throw InputError(path + ": write failed");
}

RunTable ReadRunsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file");
  const std::vector<std::string> header = SplitCsv(line);
  const size_t keys = KeyColumns().size();
  if (header.size() < keys ||
      !std::equal(KeyColumns().begin(), KeyColumns().end(), header.begin())) {
    throw InputError(path + ": line 1: not a runs.csv header (expected it to "
                            "start with run,scenario,planner,...)");
  }
  RunTable table;
  table.metric_names.assign(header.begin() + keys, header.end());
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitCsv(line);
    const std::string where = path + ": line " + std::to_string(line_number);
    if (f.size() != header.size()) {
      throw InputError(where + ": " + std::to_string(f.size()) +
                       " fields, the header has " +
                       std::to_string(header.size()));
    }
    RunRow row;
    try {
      row.index = std::stoi(f[0]);
      row.seed = std::stoull(f[6]);
      for (size_t i = keys; i < f.size(); ++i) {
        row.metrics.push_back(f[i] == "nan" ? NAN : std::stod(f[i]));
      }
    } catch (const std::exception&) {
      throw InputError(where + ": a number does not parse");
    }
    row.scenario = f[1];
    row.planner = f[2];
    row.variant = f[3];
    row.predictor = f[4];
    row.perception = f[5];
    row.config_hash = f[7];
    table.rows.push_back(row);
  }
  std::sort(table.rows.begin(), table.rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  return table;
}

RunTable MergeRunTables(
    const std::vector<std::pair<std::string, RunTable>>& tables) {
  RunTable merged;
  if (tables.empty()) return merged;
  merged.metric_names = tables[0].second.metric_names;
  std::map<int, std::pair<RunRow, std::string>> rows;
  for (const auto& [source, table] : tables) {
    if (table.metric_names != merged.metric_names) {
      throw InputError(source + ": its metric columns differ from " +
                       tables[0].first + "'s");
    }
    for (const RunRow& row : table.rows) {
      auto [it, inserted] = rows.emplace(row.index, std::make_pair(row, source));
      if (inserted) continue;
      const RunRow& other = it->second.first;
      bool same = other.CellKey() == row.CellKey() && other.seed == row.seed &&
                  other.config_hash == row.config_hash;
      if (same) {
        for (size_t i = 0; i < row.metrics.size(); ++i) {
          same = same && (row.metrics[i] == other.metrics[i] ||
                          (std::isnan(row.metrics[i]) &&
                           std::isnan(other.metrics[i])) ||
                          merged.metric_names[i].find("_ms") !=
                              std::string::npos);
        }
      }
      if (!same) {
        throw InputError(source + ": run " + std::to_string(row.index) +
                         " differs from the same run in " + it->second.second);
      }
    }
  }
  for (const auto& [index, row] : rows) merged.rows.push_back(row.first);
  return merged;
}

MergedShards MergeShards(const std::vector<std::string>& directories,
                         bool allow_partial) {
  CHECK(!directories.empty());
  struct Shard {
    std::string dir;
    GridIdentity id;
    RunTable table;
  };
  std::vector<Shard> shards;
  for (const std::string& d : directories) {
    Shard s;
    s.dir = d;
    s.id = ReadGridIdentity((fs::path(d) / "grid.json").string());
    s.table = ReadRunsCsv((fs::path(d) / "runs_exact.csv").string());
    shards.push_back(std::move(s));
  }
  const Shard& first = shards.front();
  for (const Shard& s : shards) {
    if (s.id.grid_hash != first.id.grid_hash ||
        s.id.total_runs != first.id.total_runs || s.id.name != first.id.name) {
      throw InputError(
          s.dir + ": a shard of another grid (grid.json: experiment '" +
          s.id.name + "', grid_hash " + s.id.grid_hash + ", " +
          std::to_string(s.id.total_runs) + " runs; " + first.dir +
          " has '" + first.id.name + "', " + first.id.grid_hash + ", " +
          std::to_string(first.id.total_runs) +
          " runs): other scenarios, seeds, parameters or planners");
    }
    if (s.table.metric_names != first.table.metric_names) {
      throw InputError(s.dir + "/runs_exact.csv: its metric columns differ "
                               "from " + first.dir + "'s");
    }
  }
  const int total = first.id.total_runs;
  std::vector<int> owner(total, -1);
  MergedShards merged;
  merged.table.metric_names = first.table.metric_names;
  for (size_t k = 0; k < shards.size(); ++k) {
    for (const RunRow& row : shards[k].table.rows) {
      if (row.index < 0 || row.index >= total) {
        throw InputError(shards[k].dir + "/runs_exact.csv: run " +
                         std::to_string(row.index) + " is outside the grid (" +
                         std::to_string(total) + " runs)");
      }
      if (owner[row.index] >= 0) {
        throw InputError("run " + std::to_string(row.index) + " is in both " +
                         shards[owner[row.index]].dir + " and " +
                         shards[k].dir + " (the same shard given twice?)");
      }
      owner[row.index] = static_cast<int>(k);
      merged.table.rows.push_back(row);
    }
  }
  std::sort(merged.table.rows.begin(), merged.table.rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  std::vector<int> missing;
  for (int i = 0; i < total; ++i) {
    if (owner[i] < 0) missing.push_back(i);
  }
  merged.title = "Experiment " + first.id.name;
  if (!missing.empty()) {
    // Which shards are absent (all shards of one count) or incomplete.
    std::string what;
    std::set<int> given;
    bool one_count = true;
    for (const Shard& s : shards) {
      given.insert(s.id.shard);
      one_count = one_count && s.id.num_shards == first.id.num_shards;
    }
    if (one_count) {
      const int n = first.id.num_shards;
      std::string absent;
      for (int i = 0; i < n; ++i) {
        if (!given.count(i)) {
          absent += (absent.empty() ? "" : ", ") + std::to_string(i) + "/" +
                    std::to_string(n);
        }
      }
      if (!absent.empty()) what += "; shards not given: " + absent;
    }
    for (const Shard& s : shards) {
      int lacking = 0;
      for (int i : missing) lacking += i % s.id.num_shards == s.id.shard;
      if (lacking > 0) {
        what += "; " + s.dir + " (shard " + std::to_string(s.id.shard) + "/" +
                std::to_string(s.id.num_shards) + ") lacks " +
                std::to_string(lacking) +
                " of its runs (failed or still running? --resume continues it)";
      }
    }
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 10; ++i) {
      list += (i ? ", " : "") + std::to_string(missing[i]);
    }
    if (missing.size() > 10) list += ", ...";
    merged.missing = "missing " + std::to_string(missing.size()) + " of " +
                     std::to_string(total) + " runs (" + list + ")" + what;
    if (!allow_partial) {
      throw InputError(merged.missing +
                       " (--allow-partial merges what there is)");
    }
    merged.title += " (partial: " + std::to_string(total - missing.size()) +
                    " of " + std::to_string(total) + " runs)";
  }
  return merged;
}

double StudentT95(int dof) {
  static const double kTable[] = {
      0.0,   12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262,
      2.228, 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093,
      2.086, 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045,
      2.042};
  if (dof <= 0) return 0.0;
  if (dof <= 30) return kTable[dof];
  if (dof <= 60) return 2.000;
  if (dof <= 120) return 1.980;
  return 1.960;
}

std::vector<CellSummary> Summarize(const RunTable& table) {
  std::vector<CellSummary> cells;
  std::map<std::string, std::vector<const RunRow*>> rows_of;
  for (const RunRow& row : table.rows) {
    auto& list = rows_of[row.CellKey()];
    if (list.empty()) {
      CellSummary cell;
      cell.scenario = row.scenario;
      cell.planner = row.planner;
      cell.variant = row.variant;
      cell.predictor = row.predictor;
      cell.perception = row.perception;
      cells.push_back(cell);
    }
    list.push_back(&row);
  }
  for (CellSummary& cell : cells) {
    const std::vector<const RunRow*>& rows =
        rows_of[CellKeyOf(cell.scenario, cell.variant, cell.planner,
                          cell.predictor, cell.perception)];
    cell.runs = static_cast<int>(rows.size());
    for (size_t m = 0; m < table.metric_names.size(); ++m) {
      MetricSummary s;
      double sum = 0.0;
      for (const RunRow* r : rows) sum += r->metrics[m];
      s.mean = sum / rows.size();
      if (rows.size() > 1) {
        double squares = 0.0;
        for (const RunRow* r : rows) {
          squares += (r->metrics[m] - s.mean) * (r->metrics[m] - s.mean);
        }
        s.std = std::sqrt(squares / (rows.size() - 1));
        s.ci95 = StudentT95(static_cast<int>(rows.size()) - 1) * s.std /
                 std::sqrt(static_cast<double>(rows.size()));
      }
      cell.metrics.push_back(s);
    }
  }
  return cells;
}

void WriteSummaryCsv(const RunTable& table,
                     const std::vector<CellSummary>& cells,
                     const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  out << "scenario,planner,variant,predictor,perception,runs";
  for (const std::string& m : table.metric_names) {
    out << "," << m << "_mean," << m << "_std," << m << "_ci95";
  }
  out << "\n";
  for (const CellSummary& c : cells) {
    out << c.scenario << "," << c.planner << "," << c.variant << ","
        << c.predictor << "," << c.perception << "," << c.runs;
    for (const MetricSummary& s : c.metrics) {
      out << "," << FormatNumber(s.mean) << "," << FormatNumber(s.std) << ","
          << FormatNumber(s.ci95);
    }
    out << "\n";
  }
  if (!out) throw InputError(path + ": write failed");
}

void WriteSummaryMarkdown(const RunTable& table,
                          const std::vector<CellSummary>& cells,
                          const std::string& title, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  static const std::vector<std::string> kMain = {
      "success",          "collisions",       "timeout",
      "path_length_m",    "total_time_s",     "min_hr_center_m",
      "min_hr_surface_m", "personal_time_s",  "mean_planning_ms"};
  std::vector<size_t> shown;
  for (const std::string& m : kMain) {
    auto it = std::find(table.metric_names.begin(), table.metric_names.end(), m);
    if (it != table.metric_names.end()) {
      shown.push_back(it - table.metric_names.begin());
    }
  }
  out << "# " << title << "\n\n"
      << "Mean ± sample standard deviation [95% interval of the mean, "
         "Student t] over the runs of each cell; every metric of every run "
         "is in runs.csv, every aggregate in summary.csv.\n\n"
      << "| scenario | planner | variant | predictor | perception | runs |";
  for (size_t m : shown) out << " " << table.metric_names[m] << " |";
  out << "\n|---|---|---|---|---|---|";
  for (size_t i = 0; i < shown.size(); ++i) out << "---|";
  out << "\n";
  char buffer[128];
  for (const CellSummary& c : cells) {
    out << "| " << c.scenario << " | " << c.planner << " | " << c.variant
        << " | " << c.predictor << " | " << c.perception << " | " << c.runs
        << " |";
    for (size_t m : shown) {
      const MetricSummary& s = c.metrics[m];
      std::snprintf(buffer, sizeof(buffer), " %.3g ± %.2g [%.3g, %.3g] |",
                    s.mean, s.std, s.mean - s.ci95, s.mean + s.ci95);
      out << buffer;
    }
    out << "\n";
  }
  if (!out) throw InputError(path + ": write failed");
}

void WriteExperimentOutputs(const RunTable& table, const std::string& title,
                            const std::string& directory) {
  fs::create_directories(directory);
  const std::vector<CellSummary> cells = Summarize(table);
  WriteRunsCsv(table, (fs::path(directory) / "runs.csv").string());
  WriteRunsExactCsv(table, (fs::path(directory) / "runs_exact.csv").string());
  WriteSummaryCsv(table, cells, (fs::path(directory) / "summary.csv").string());
  WriteSummaryMarkdown(table, cells, title,
                       (fs::path(directory) / "summary.md").string());
}

}  // namespace mpteb
