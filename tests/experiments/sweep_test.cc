// Sweeps that hold up: grids checked before they run, shards merged only
// when complete and of one grid, summaries of a merge equal to the
// unsharded run's, goals checked before an episode, duplicate YAML keys.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/episode.h"
#include "experiments/experiment.h"
#include "framework/input_error.h"
#include "framework/yaml_util.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;

const std::string kFixtures =
    std::string(MPTEB_SOURCE_DIR) + "/tests/experiments/fixtures";

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// What InputError `f` throws ("no error" when none).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// dwa and teb, 3 seeds, in the empty hall cut to 0.5 s.
ExperimentSpec SmallGrid(const std::string& extra = "") {
  return ParseExperiment(
      YAML::Load(
          "name: small\n"
          "scenarios: [empty_world]\n"
          "planners: [dwa, teb]\n"
          "seeds: {first: 1, count: 3}\n"
          "variants:\n"
          "  - {name: short, scenario: {simulation: {duration: 0.5}}}\n" +
          extra),
      "small.yaml", kFixtures);
}

// Runs `runs` of `spec` into dir as `mpteb experiment` does (grid.json,
// runs_exact.csv, ...).
void RunInto(const ExperimentSpec& spec, const std::vector<RunSpec>& runs,
             int shard, int shards, const fs::path& dir) {
  const std::vector<RunSpec> grid = ExpandGrid(spec);
  GridIdentity id;
  id.name = spec.name;
  id.grid_hash = GridHash(grid);
  id.total_runs = static_cast<int>(grid.size());
  id.shard = shard;
  id.num_shards = shards;
  fs::create_directories(dir);
  WriteGridIdentity(id, (dir / "grid.json").string());
  WriteExperimentOutputs(RunExperiment(runs, spec.num_samples, 1, ""),
                         "Experiment " + spec.name, dir.string());
}

TEST(Sweep, GridIdentityRoundTripsAndTellsGridsApart) {
  const ExperimentSpec spec = SmallGrid();
  const std::vector<RunSpec> grid = ExpandGrid(spec);
  EXPECT_EQ(GridHash(grid), GridHash(ExpandGrid(SmallGrid())));
  ExperimentSpec other = spec;
  other.seeds.push_back(9);
  EXPECT_NE(GridHash(grid), GridHash(ExpandGrid(other)));

  const fs::path dir = fs::temp_directory_path() / "mpteb_sweep_identity";
  fs::create_directories(dir);
  GridIdentity id{"small", GridHash(grid), 6, 1, 4};
  WriteGridIdentity(id, (dir / "grid.json").string());
  const GridIdentity back = ReadGridIdentity((dir / "grid.json").string());
  EXPECT_EQ(back.name, "small");
  EXPECT_EQ(back.grid_hash, id.grid_hash);
  EXPECT_EQ(back.total_runs, 6);
  EXPECT_EQ(back.shard, 1);
  EXPECT_EQ(back.num_shards, 4);
  EXPECT_NE(ErrorOf([&] {
              ReadGridIdentity((dir / "none.json").string());
            }).find("no such file"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(Sweep, MergeNeedsEveryRunOfOneGridExactlyOnce) {
  const fs::path dir = fs::temp_directory_path() / "mpteb_sweep_merge";
  fs::remove_all(dir);
  const ExperimentSpec spec = SmallGrid();
  const std::vector<RunSpec> grid = ExpandGrid(spec);
  ASSERT_EQ(grid.size(), 6u);
  std::vector<std::string> shards;
  for (int i = 0; i < 3; ++i) {
    shards.push_back((dir / ("s" + std::to_string(i))).string());
    RunInto(spec, SelectShard(grid, i, 3), i, 3, shards.back());
  }
  const MergedShards merged = MergeShards(shards, false);
  EXPECT_EQ(merged.table.rows.size(), 6u);
  EXPECT_EQ(merged.title, "Experiment small");
  EXPECT_TRUE(merged.missing.empty());

  // A shard missing: an error naming it, or a partial table when allowed.
  const std::string missing = ErrorOf([&] {
    MergeShards({shards[0], shards[2]}, false);
  });
  EXPECT_NE(missing.find("missing 2 of 6 runs"), std::string::npos) << missing;
  EXPECT_NE(missing.find("shards not given: 1/3"), std::string::npos)
      << missing;
  const MergedShards partial = MergeShards({shards[0], shards[2]}, true);
  EXPECT_EQ(partial.table.rows.size(), 4u);
  EXPECT_NE(partial.missing.find("missing 2 of 6"), std::string::npos);
  EXPECT_NE(partial.title.find("partial: 4 of 6"), std::string::npos);

  // The same shard twice.
  EXPECT_NE(ErrorOf([&] {
              MergeShards({shards[0], shards[0]}, false);
            }).find("is in both"),
            std::string::npos);

  // A shard of another grid (another seed list).
  ExperimentSpec other = SmallGrid();
  other.seeds = {1, 2, 4};
  const std::string foreign = (dir / "foreign").string();
  RunInto(other, SelectShard(ExpandGrid(other), 1, 3), 1, 3, foreign);
  const std::string message = ErrorOf([&] {
    MergeShards({shards[0], foreign, shards[2]}, false);
  });
  EXPECT_NE(message.find(foreign + ": a shard of another grid"),
            std::string::npos)
      << message;
  fs::remove_all(dir);
}

// The merge's summary comes from the same doubles as the unsharded run's
// (runs_exact.csv holds them at full precision): byte for byte equal, the
// timing columns too when the rows are the same.
TEST(Sweep, MergedSummaryEqualsTheUnshardedOneByteForByte) {
  const fs::path dir = fs::temp_directory_path() / "mpteb_sweep_bytes";
  fs::remove_all(dir);
  RunTable table;
  table.metric_names = {"path_length_m", "x"};
  for (int i = 0; i < 12; ++i) {
    RunRow r;
    r.index = i;
    r.scenario = "s";
    r.planner = i < 6 ? "teb" : "dwa";
    r.variant = "default";
    r.predictor = "cv";
    r.perception = "gt";
    r.seed = i % 6;
    r.config_hash = "0123456789abcdef";
    // 7.3 is not a binary fraction: rounded to 10 digits and summed again
    // its standard deviation was 9.4e-16, not 0.
    r.metrics = {7.3, 0.1 * i + 1.0 / 3.0};
    table.rows.push_back(r);
  }
  WriteExperimentOutputs(table, "Experiment e", (dir / "all").string());
  std::vector<std::string> shards;
  for (int k = 0; k < 4; ++k) {
    RunTable part;
    part.metric_names = table.metric_names;
    for (const RunRow& r : table.rows) {
      if (r.index % 4 == k) part.rows.push_back(r);
    }
    shards.push_back((dir / ("s" + std::to_string(k))).string());
    WriteExperimentOutputs(part, "Experiment e", shards.back());
    WriteGridIdentity({"e", "feedfacefeedface", 12, k, 4},
                      shards.back() + "/grid.json");
  }
  const MergedShards merged = MergeShards(shards, false);
  WriteExperimentOutputs(merged.table, merged.title, (dir / "m").string());
  for (const char* file : {"summary.csv", "summary.md", "runs.csv"}) {
    EXPECT_EQ(Read(dir / "m" / file), Read(dir / "all" / file)) << file;
  }
  EXPECT_NE(Read(dir / "m" / "summary.md").find("7.3 ± 0 "), std::string::npos);
  fs::remove_all(dir);
}

// The grid check tells the tool the robot the planners get: one line per
// distinct set of limits with the cells it holds for, then each
// disagreement between a scenario's robot and the parameters once.
TEST(Sweep, ValidateGridSaysWhichRobotThePlannersDrive) {
  const ExperimentSpec spec = SmallGrid(
      "  - {name: slow, params: {max_vel_x: 0.4}}\n"
      "  - {name: slower, params: {max_vel_x: 0.3}}\n");
  std::vector<std::string> robot;
  ValidateGrid(spec, ExpandGrid(spec), 2, &robot);
  ASSERT_EQ(robot.size(), 6u) << ::testing::PrintToString(robot);
  EXPECT_EQ(robot[0].rfind("robot limits (empty_world/short): max_vel_x 1 "
                           "m/s (robot.max_v), ",
                           0),
            0u)
      << robot[0];
  EXPECT_EQ(robot[1].rfind("robot limits (empty_world/slow): max_vel_x 0.4 "
                           "m/s (params), ",
                           0),
            0u)
      << robot[1];
  EXPECT_EQ(robot[2].rfind("robot limits (empty_world/slower): max_vel_x "
                           "0.3 m/s (params), ",
                           0),
            0u)
      << robot[2];
  // empty_world's robot does not reverse; the slow variants disagree with
  // its 1 m/s (dwa and teb share the note).
  EXPECT_NE(robot[3].find("note: "), std::string::npos) << robot[3];
  EXPECT_NE(robot[3].find("robot.min_v is 0 m/s"), std::string::npos)
      << robot[3];
  EXPECT_NE(robot[4].find("sets max_vel_x 0.4"), std::string::npos) << robot[4];
  EXPECT_NE(robot[5].find("sets max_vel_x 0.3"), std::string::npos) << robot[5];
}

TEST(Sweep, ValidateGridNamesTheExperimentFileAndTheVariant) {
  const ExperimentSpec good = SmallGrid();
  EXPECT_EQ(ErrorOf([&] { ValidateGrid(good, ExpandGrid(good)); }), "no error");
  const ExperimentSpec bad_params = SmallGrid(
      "  - {name: odd, planners: [teb], params: {mpteb: {foo: 1}}}\n");
  EXPECT_NE(ErrorOf([&] {
              ValidateGrid(bad_params, ExpandGrid(bad_params));
            }).find("small.yaml: variants[1] (odd).params: key 'mpteb.foo'"),
            std::string::npos);
  const ExperimentSpec bad_scenario =
      SmallGrid("  - {name: odd, scenario: {simulation: {duraton: 1}}}\n");
  const std::string message =
      ErrorOf([&] { ValidateGrid(bad_scenario, ExpandGrid(bad_scenario)); });
  EXPECT_NE(message.find("small.yaml: variants[1] (odd).scenario"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("simulation.duraton"), std::string::npos) << message;
  // Unknown planners and predictors are found while parsing.
  EXPECT_NE(ErrorOf([] {
              ParseExperiment(YAML::Load("{scenarios: [empty_world], "
                                         "planners: [teb, tebb], seeds: [1]}"),
                              "e.yaml", kFixtures);
            }).find("e.yaml: key 'planners': unknown planner 'tebb'"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] {
              ParseExperiment(YAML::Load("{scenarios: [empty_world], "
                                         "planners: [teb], seeds: [1], "
                                         "predictors: [cvv]}"),
                              "e.yaml", kFixtures);
            }).find("e.yaml: key 'predictors': unknown predictor 'cvv'"),
            std::string::npos);
}

TEST(Sweep, GoalOutsideTheWorldOrWithoutARouteIsAnError) {
  EpisodeOptions options;
  options.scenario_file = kFixtures + "/empty_world.yaml";
  EXPECT_EQ(ErrorOf([&] { CheckEpisodeInput(options); }), "no error");
  options.scenario_overrides = YAML::Load("{robot: {goal: [40, 0]}}");
  std::string message = ErrorOf([&] { CheckEpisodeInput(options); });
  EXPECT_NE(message.find("empty_world.yaml: key 'robot.goal': [40, 0] lies "
                         "outside the world"),
            std::string::npos)
      << message;
  EXPECT_NE(ErrorOf([&] { RunEpisode(options); }).find("outside the world"),
            std::string::npos);
  // Inside the hall, but walled in.
  options.scenario_overrides = YAML::Load(
      "{world: {walls: [{points: [[-2, -3], [7, -3], [7, 3], [-2, 3]], "
      "closed: true}, {points: [[3, -1], [5, -1], [5, 1], [3, 1]], "
      "closed: true}]}}");
  message = ErrorOf([&] { CheckEpisodeInput(options); });
  EXPECT_NE(message.find("key 'robot.goal': no route around the static "
                         "obstacles"),
            std::string::npos)
      << message;
}

TEST(Sweep, EveryShippedScenarioPassesTheEpisodeChecks) {
  int checked = 0;
  for (const char* folder :
       {"experiments/scenarios", "experiments/scenarios/sim_examples",
        "experiments/development/scenarios", "tests/experiments/fixtures"}) {
    const fs::path dir = fs::path(MPTEB_SOURCE_DIR) / folder;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".yaml") continue;
      // Not a scenario (e.g. an occupancy map's metadata).
      if (!LoadYamlFile(entry.path().string())["robot"]) continue;
      EpisodeOptions options;
      options.scenario_file = entry.path().string();
      const std::string message = ErrorOf([&] { CheckEpisodeInput(options); });
      if (message.find("an episode needs a goal") != std::string::npos) {
        continue;
      }
      EXPECT_EQ(message, "no error") << entry.path();
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(Sweep, DuplicateYamlKeysAreErrorsNamingLineAndKey) {
  EXPECT_EQ(ErrorOf([] { ParseYaml("a: 1\nb: {c: 2, d: 3}\n", "f.yaml"); }),
            "no error");
  EXPECT_EQ(ErrorOf([] { ParseYaml("a: 1\nb:\n  c: 2\n  c: 3\n", "f.yaml"); }),
            "f.yaml: line 4: key 'b.c' appears twice (first at line 3)");
  EXPECT_EQ(
      ErrorOf([] { ParseYaml("v:\n  - {name: x, name: y}\n", "f.yaml"); }),
      "f.yaml: line 2: key 'v[0].name' appears twice (first at line 2)");
  EXPECT_NE(ErrorOf([] {
              ParseYaml(std::string(200, '[') + "1", "f.yaml");
            }).find("nested deeper than"),
            std::string::npos);
  const fs::path file = fs::temp_directory_path() / "mpteb_sweep_dup.yaml";
  std::ofstream(file) << "name: x\nscenarios: [empty_world]\nname: y\n";
  EXPECT_NE(ErrorOf([&] {
              LoadExperiment(file.string());
            }).find("line 3: key 'name' appears twice"),
            std::string::npos);
  fs::remove(file);
}

// Found by tests/fuzz/fuzz_scenario.cc: a list as a map key ("? - ...")
// made CheckKeys throw YAML::BadConversion instead of an InputError.
TEST(Sweep, FuzzFindingComplexKeyIsAnInputError) {
  const std::string file = std::string(MPTEB_SOURCE_DIR) +
                           "/tests/fuzz/regressions/scenario_complex_key.yaml";
  const std::string message = ErrorOf([&] { LoadYamlFile(file); });
  EXPECT_NE(message.find("scenario_complex_key.yaml: line 19: a key of the "
                         "document is a map or a list, not a name"),
            std::string::npos)
      << message;
  EXPECT_NE(ErrorOf([] {
              ParseYaml("? [a, b]\n: 1\n", "f.yaml");
            }).find("f.yaml: line 1: a key of the document is a map"),
            std::string::npos);
}

// Found by tests/fuzz/fuzz_experiment.cc: a scenario name longer than the
// file system allows made std::filesystem::is_regular_file throw
// (ENAMETOOLONG) instead of the reader's InputError naming the key.
TEST(Sweep, FuzzFindingNameTooLongIsAnInputError) {
  const std::string file = std::string(MPTEB_SOURCE_DIR) +
                           "/tests/fuzz/regressions/experiment_long_name.yaml";
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty());
  const std::string ablations =
      std::string(MPTEB_SOURCE_DIR) + "/experiments/ablations";
  EXPECT_NE(ErrorOf([&] {
              ParseExperiment(ParseYaml(text.str(), "fuzz.yaml"), "fuzz.yaml",
                              ablations);
            }).find("fuzz.yaml"),
            std::string::npos);
  const std::string long_name(5000, 'x');
  for (const std::string& key : {std::string("scenarios: [") + long_name + "]",
                                 std::string("scenarios: [corridor]\n"
                                             "predictors: [") +
                                     long_name + "]"}) {
    const std::string message = ErrorOf([&] {
      ParseExperiment(
          ParseYaml(key + "\nplanners: [teb]\nseeds: [1]\n", "e.yaml"),
          "e.yaml", ablations);
    });
    EXPECT_NE(message.find("e.yaml: key '"), std::string::npos) << message;
  }
}

TEST(Sweep, EpisodeFilesAppearTogether) {
  const fs::path dir = fs::temp_directory_path() / "mpteb_sweep_episode";
  fs::remove_all(dir);
  EpisodeOptions options;
  options.scenario_file = kFixtures + "/empty_world.yaml";
  options.scenario_overrides = YAML::Load("{simulation: {duration: 0.5}}");
  options.out_dir = (dir / "run").string();
  options.render = true;
  RunEpisode(options);
  for (const char* f :
       {"metrics.json", "trajectory.csv", "cycles.csv", "episode.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "run" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "run.partial"));
  // Into an existing folder: its files are replaced, others kept.
  std::ofstream(dir / "run" / "notes.txt") << "mine\n";
  RunEpisode(options);
  EXPECT_TRUE(fs::is_regular_file(dir / "run" / "notes.txt"));
  EXPECT_TRUE(fs::is_regular_file(dir / "run" / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / "run.partial"));
  // A bad input leaves nothing.
  options.out_dir = (dir / "bad").string();
  options.scenario_overrides = YAML::Load("{robot: {goal: [40, 0]}}");
  EXPECT_THROW(RunEpisode(options), InputError);
  EXPECT_FALSE(fs::exists(dir / "bad"));
  EXPECT_FALSE(fs::exists(dir / "bad.partial"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mpteb
