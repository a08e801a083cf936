#include "experiments/experiment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "experiments/table1.h"
#include "framework/input_error.h"
#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"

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
  EXPECT_FALSE(runs[4].params["edges"]["priority_side"]["enabled"].as<bool>());
  // Same cell, same hash; seeds do not enter it; other params do.
  EXPECT_EQ(runs[0].config_hash, runs[1].config_hash);
  EXPECT_NE(runs[2].config_hash, runs[4].config_hash);
  EXPECT_EQ(runs[0].config_hash.size(), 16u);
}

// A variant's scenarios: limit it to those of the experiment's list; one
// that is not in the list is an error naming the variant's key.
TEST(Experiment, VariantsCanRunOnSomeScenarios) {
  const ExperimentSpec spec = ParseExperiment(
      YAML::Load("scenarios: [reverse_direction, corridor]\n"
                 "planners: [teb, dwa]\nseeds: [1, 2]\nvariants:\n"
                 "  - {name: all}\n"
                 "  - {name: corridor_only, scenarios: [corridor]}\n"
                 "  - {name: corridor_dwa, scenarios: [corridor.yaml],"
                 " planners: [dwa]}\n"),
      "e.yaml", Scenarios());
  const std::vector<RunSpec> runs = ExpandGrid(spec);
  // all: 2 scenarios x 2 planners x 2 seeds; corridor_only: 1 x 2 x 2;
  // corridor_dwa: 1 x 1 x 2.
  ASSERT_EQ(runs.size(), 8u + 4u + 2u);
  int corridor_only = 0, corridor_dwa = 0;
  for (const RunSpec& r : runs) {
    if (r.variant == "corridor_only") {
      ++corridor_only;
      EXPECT_EQ(r.scenario, "corridor");
    }
    if (r.variant == "corridor_dwa") {
      ++corridor_dwa;
      EXPECT_EQ(r.scenario, "corridor");
      EXPECT_EQ(r.planner, "dwa");
    }
  }
  EXPECT_EQ(corridor_only, 4);
  EXPECT_EQ(corridor_dwa, 2);
  const std::string message = Message(
      "scenarios: [corridor]\nplanners: [teb]\nseeds: [1]\n"
      "variants: [{name: a, scenarios: [turn_right]}]\n");
  EXPECT_NE(message.find("variants[0].scenarios"), std::string::npos)
      << message;
  EXPECT_NE(message.find("not one of the experiment's scenarios"),
            std::string::npos)
      << message;
}

TEST(Experiment, VariantsOverrideScenarioKeys) {
  const ExperimentSpec spec = ParseExperiment(
      YAML::Load("scenarios: [reverse_direction]\nplanners: [teb]\n"
                 "seeds: [1]\nvariants:\n  - {name: reactive}\n"
                 "  - {name: scripted, scenario: {social_force: "
                 "{react_to_robot: false}}}\n"),
      "e.yaml", Scenarios());
  const std::vector<RunSpec> runs = ExpandGrid(spec);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_TRUE(runs[0].scenario_overrides.IsNull());
  EXPECT_FALSE(
      runs[1].scenario_overrides["social_force"]["react_to_robot"].as<bool>());
  EXPECT_NE(runs[0].config_hash, runs[1].config_hash);
  EXPECT_NE(Message("scenarios: [corridor]\nplanners: [teb]\nseeds: [1]\n"
                    "variants: [{name: a, scenario: 3}]\n")
                .find("scenario"),
            std::string::npos);
}

// The committed ablation and development files stay loadable.
TEST(Experiment, EveryAblationFileLoads) {
  const fs::path experiments =
      fs::path(DefaultScenarioDirectory()).parent_path();
  int files = 0;
  for (const char* sub : {"ablations", "development"}) {
    for (const auto& entry : fs::directory_iterator(experiments / sub)) {
      if (entry.path().extension() != ".yaml") continue;
      SCOPED_TRACE(entry.path().string());
      const ExperimentSpec spec = LoadExperiment(entry.path().string());
      EXPECT_GE(ExpandGrid(spec).size(), 20u);
      ++files;
    }
  }
  EXPECT_GE(files, 11);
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
  const RunTable merged =
      MergeRunTables({{"a", ReadRunsCsv((dir / "a" / "runs.csv").string())},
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

// Runs without variants share one params tree, and yaml-cpp nodes are not
// safe to read from two threads (the predictor ablation crashed in
// yaml-cpp's memory merge): each episode must get its own copy.  Parallel
// and serial runs then give the same rows.
TEST(Experiment, ParallelRunsShareOneParamsTreeSafely) {
  // Many short episodes holding one params tree and one overrides tree (as
  // runs without variants do), so that the two workers read them at the
  // same time over and over.
  const YAML::Node params = YAML::LoadFile(std::string(MPTEB_SOURCE_DIR) +
                                           "/experiments/table1_params.yaml");
  const YAML::Node overrides = YAML::Load("{simulation: {duration: 0.3}}");
  std::vector<RunSpec> runs;
  for (int i = 0; i < 200; ++i) {
    RunSpec run;
    run.index = i;
    run.scenario_file = std::string(MPTEB_SOURCE_DIR) +
                        "/tests/experiments/fixtures/empty_world.yaml";
    run.scenario = "empty_world";
    run.planner = i % 2 == 0 ? "dwa" : "teb";
    run.variant = "default";
    run.predictor = "cv";
    run.perception = "gt";
    run.seed = 1 + i % 3;
    run.params = params;
    run.scenario_overrides = overrides;
    runs.push_back(run);
  }
  const RunTable parallel = RunExperiment(runs, 3, 2, "");
  const RunTable serial = RunExperiment(runs, 3, 1, "");
  ASSERT_EQ(parallel.rows.size(), runs.size());
  ASSERT_EQ(serial.rows.size(), runs.size());
  const auto& names = parallel.metric_names;
  const size_t success =
      std::find(names.begin(), names.end(), "success") - names.begin();
  const size_t length =
      std::find(names.begin(), names.end(), "path_length_m") - names.begin();
  ASSERT_LT(success, names.size());
  ASSERT_LT(length, names.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(parallel.rows[i].metrics[success],
              serial.rows[i].metrics[success])
        << i;
    EXPECT_EQ(parallel.rows[i].metrics[length], serial.rows[i].metrics[length])
        << i;
  }
}

// table1.csv's first columns are a contract other tools read.
TEST(Table1, CsvHasTheIssuesColumnsAndThePapersFigures) {
  RunTable t;
  t.metric_names = {"success",         "collisions",   "timeout",
                    "path_length_m",   "total_time_s", "min_hr_center_m",
                    "min_hr_surface_m"};
  for (int i = 0; i < 3; ++i) {
    RunRow r;
    r.index = i;
    r.scenario = "corridor";
    r.planner = "mpteb";
    r.variant = "default";
    r.predictor = "cv";
    r.perception = "sim";
    r.seed = i + 1;
    r.metrics = {i < 2 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0, 0.0, 7.0 + i, 20.0, 0.8,
                 0.3 + 0.1 * i};
    t.rows.push_back(r);
  }
  const fs::path dir = fs::temp_directory_path() / "mpteb_table1_test";
  fs::remove_all(dir);
  WriteTable1(t, dir.string());
  std::ifstream in((dir / "table1.csv").string());
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header.rfind(
                "scenario,planner,runs,success_rate,collisions,"
                "path_length_m_mean,path_length_m_std,total_time_s_mean,"
                "total_time_s_std,min_hr_center_m_mean,min_hr_surface_m_mean,"
                "min_hr_surface_m_std,",
                0),
            0u)
      << header;
  // 3 runs, 2 successes, 1 collision in total, lengths 7, 8, 9.
  EXPECT_EQ(row.rfind("corridor,mpteb,3,0.666667,1,8,1,20,0,0.8,0.4,0.1,", 0),
            0u)
      << row;
  std::ifstream md((dir / "table1.md").string());
  const std::string text(std::istreambuf_iterator<char>(md), {});
  EXPECT_NE(text.find("(7.11)"), std::string::npos);  // the paper's length
  double length = 0, time = 0, min_hr = 0;
  EXPECT_TRUE(PaperTable1("turn_right", "teb", &length, &time, &min_hr));
  EXPECT_DOUBLE_EQ(min_hr, 0.29);
  EXPECT_FALSE(PaperTable1("turn_right", "hteb", &length, &time, &min_hr));
  fs::remove_all(dir);
}

// Each scenario's figure holds the first seed's episode.png of every
// planner, two per row, found where the episodes were written, also when
// the predictor is a model file (its folder names the file's stem).
TEST(Table1, FiguresGridTheEpisodesPicturesWhateverThePredictor) {
  const fs::path dir = fs::temp_directory_path() / "mpteb_table1_figures";
  fs::remove_all(dir);
  const std::string runs = (dir / "runs").string();
  RunTable t;
  t.metric_names = {"success"};
  const char* planners[] = {"dwa", "teb", "hteb", "mpteb"};
  for (int i = 0; i < 4; ++i) {
    RunRow r;
    r.index = i;
    r.scenario = "corridor";
    r.planner = planners[i];
    r.variant = "default";
    r.predictor = "models/some/model.json";
    r.perception = "sim";
    r.seed = 1;
    r.metrics = {1.0};
    t.rows.push_back(r);
    const fs::path episode = EpisodeDirectory(runs, r);
    fs::create_directories(episode);
    ASSERT_TRUE(cv::imwrite((episode / "episode.png").string(),
                            cv::Mat(50, 100, CV_8UC3, cv::Scalar(0, 0, 255))));
  }
  const std::vector<std::string> written =
      ComposeTable1Figures(t, runs, dir.string());
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(written[0], (dir / "fig_corridor.png").string());
  const cv::Mat figure = cv::imread(written[0]);
  EXPECT_EQ(figure.cols, 2 * 100);
  EXPECT_EQ(figure.rows, 34 + 2 * 50);  // a title, two rows of panels
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mpteb
