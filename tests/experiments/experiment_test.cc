#include "experiments/experiment.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "framework/input_error.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;

std::string Scenarios() { return DefaultScenarioDirectory(); }

std::string Message(const std::string& yaml) {
  try {
    ParseExperiment(YAML::Load(yaml), "e.yaml", Scenarios());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Experiment, ExpandsTheGridScenarioMajor) {
  const ExperimentSpec spec = ParseExperiment(
      YAML::Load("scenarios: [reverse_direction, corridor.yaml]\n"
                 "planners: [teb, mpteb]\n"
                 "seeds: {first: 3, count: 2}\n"
                 "params: {max_vel_x: 1.0}\n"
                 "variants:\n"
                 "  - {name: full}\n"
                 "  - {name: no_priority, planners: [mpteb],\n"
                 "     params: {edges: {priority_side: {enabled: false}}}}\n"),
      "e.yaml", Scenarios());
  EXPECT_EQ(spec.name, "e");
  const std::vector<RunSpec> runs = ExpandGrid(spec);
  // 2 scenarios x (2 planners full + 1 planner no_priority) x 2 seeds.
  ASSERT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs[0].scenario, "reverse_direction");
  EXPECT_EQ(runs[0].variant, "full");
  EXPECT_EQ(runs[0].planner, "teb");
  EXPECT_EQ(runs[0].seed, 3u);
  EXPECT_EQ(runs[1].seed, 4u);
  EXPECT_EQ(runs[4].variant, "no_priority");
  EXPECT_EQ(runs[4].planner, "mpteb");
  EXPECT_EQ(runs[6].scenario, "corridor");
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, int(i));
  // Merged parameters: the base value and the variant's switch.
  EXPECT_DOUBLE_EQ(runs[4].params["max_vel_x"].as<double>(), 1.0);
  EXPECT_FALSE(
      runs[4].params["edges"]["priority_side"]["enabled"].as<bool>());
  // Same cell, same hash; seeds do not enter it; other params do.
  EXPECT_EQ(runs[0].config_hash, runs[1].config_hash);
  EXPECT_NE(runs[2].config_hash, runs[4].config_hash);
  EXPECT_EQ(runs[0].config_hash.size(), 16u);
}

TEST(Experiment, ShardsPartitionTheGrid) {
  const ExperimentSpec spec = ParseExperiment(
      YAML::Load("scenarios: [reverse_direction]\nplanners: [dwa, teb]\n"
                 "seeds: [1, 2, 3, 4, 5]\n"),
      "e.yaml", Scenarios());
  const std::vector<RunSpec> runs = ExpandGrid(spec);
  std::vector<int> seen(runs.size(), 0);
  for (int s = 0; s < 3; ++s) {
    for (const RunSpec& r : SelectShard(runs, s, 3)) ++seen[r.index];
  }
  for (int count : seen) EXPECT_EQ(count, 1);
}

TEST(Experiment, BadFilesNameTheKey) {
  EXPECT_NE(Message("planners: [teb]\nseeds: [1]\n").find("scenarios"),
            std::string::npos);
  EXPECT_NE(Message("scenarios: [nowhere]\nplanners: [teb]\nseeds: [1]\n")
                .find("no scenario file 'nowhere'"),
            std::string::npos);
  EXPECT_NE(Message("scenarios: [corridor]\nplanners: [teb]\nseeds: [1.5]\n")
                .find("seeds"),
            std::string::npos);
  EXPECT_NE(Message("scenarios: [corridor]\nplanners: [teb]\nseeds: [1]\n"
                    "variant: []\n")
                .find("variants"),
            std::string::npos);
  EXPECT_NE(Message("scenarios: [corridor]\nplanners: [teb]\nseeds: [1]\n"
                    "perceptions: [lidar]\n")
                .find("perceptions"),
            std::string::npos);
  EXPECT_NE(Message("scenarios: [corridor]\nplanners: [teb]\nseeds: [1]\n"
                    "variants: [{name: a}, {name: a}]\n")
                .find("duplicate"),
            std::string::npos);
}

RunTable SmallTable() {
  RunTable t;
  t.metric_names = {"success", "path_length_m", "mean_planning_ms"};
  for (int i = 0; i < 4; ++i) {
    RunRow r;
    r.index = i;
    r.scenario = "s";
    r.planner = i < 2 ? "teb" : "mpteb";
    r.variant = "default";
    r.predictor = "cv";
    r.perception = "gt";
    r.seed = 1 + i % 2;
    r.config_hash = "00000000000000ab";
    r.metrics = {1.0, 7.0 + i, 2.5};
    t.rows.push_back(r);
  }
  return t;
}

TEST(Experiment, SummaryHasMeanStdAndStudentInterval) {
  const std::vector<CellSummary> cells = Summarize(SmallTable());
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].planner, "teb");
  EXPECT_EQ(cells[0].runs, 2);
  // Lengths 7 and 8: mean 7.5, sample std sqrt(0.5), 95% half-width
  // t(1) * std / sqrt(2) = 12.706 * 0.5.
  EXPECT_DOUBLE_EQ(cells[0].metrics[1].mean, 7.5);
  EXPECT_NEAR(cells[0].metrics[1].std, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(cells[0].metrics[1].ci95, 12.706 * 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(StudentT95(1000), 1.96);
}

TEST(Experiment, RunsCsvRoundTripsAndShardsMerge) {
  const fs::path dir = fs::temp_directory_path() / "mpteb_experiment_test";
  fs::remove_all(dir);
  const RunTable table = SmallTable();
  RunTable a;
  RunTable b;
  a.metric_names = b.metric_names = table.metric_names;
  for (const RunRow& r : table.rows) (r.index % 2 ? b : a).rows.push_back(r);
  WriteExperimentOutputs(a, "a", (dir / "a").string());
  WriteExperimentOutputs(b, "b", (dir / "b").string());
  WriteExperimentOutputs(table, "all", (dir / "all").string());
  const RunTable merged = MergeRunTables(
      {{"a", ReadRunsCsv((dir / "a" / "runs.csv").string())},
       {"b", ReadRunsCsv((dir / "b" / "runs.csv").string())}});
  WriteExperimentOutputs(merged, "all", (dir / "merged").string());
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read(dir / "merged" / "runs.csv"), read(dir / "all" / "runs.csv"));
  EXPECT_EQ(read(dir / "merged" / "summary.csv"),
            read(dir / "all" / "summary.csv"));
  EXPECT_NE(read(dir / "all" / "summary.md").find("| s | teb |"),
            std::string::npos);

  // The same run twice with other results is an error.
  RunTable c = a;
  c.rows[0].metrics[1] += 1.0;
  EXPECT_THROW(MergeRunTables({{"a", a}, {"c", c}}), InputError);
  // Timing differs between machines: not a conflict.
  RunTable d = a;
  d.rows[0].metrics[2] += 1.0;
  EXPECT_EQ(MergeRunTables({{"a", a}, {"d", d}}).rows.size(), a.rows.size());

  std::ofstream((dir / "bad.csv").string()) << "run,scenario\n1,2\n";
  EXPECT_THROW(ReadRunsCsv((dir / "bad.csv").string()), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mpteb
