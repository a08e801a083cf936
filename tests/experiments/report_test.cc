#include "experiments/report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/episode.h"
#include "experiments/experiment.h"
#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "planners/planner.h"
#include "predictors/json_reader.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Fixture(const std::string& name) {
  return std::string(MPTEB_SOURCE_DIR) + "/tests/experiments/fixtures/" + name;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The object a data script assigns: `window.NAME = {...};`.
JsonValue ScriptData(const fs::path& path, const std::string& name) {
  const std::string text = ReadText(path);
  const std::string prefix = "window." + name + " = ";
  EXPECT_EQ(text.rfind(prefix, 0), 0u) << path;
  const size_t end = text.rfind("};");
  EXPECT_NE(end, std::string::npos) << path;
  return ParseJson(text.substr(prefix.size(), end + 1 - prefix.size()),
                   path.string());
}

const JsonValue& Member(const JsonValue& object, const std::string& key) {
  const JsonValue* value = object.Find(key);
  EXPECT_NE(value, nullptr) << key;
  static const JsonValue kNull;
  return value != nullptr ? *value : kNull;
}

// A 4 s episode of the oncoming person, its files in `dir`.
EpisodeResult RunShortEpisode(const fs::path& dir, bool bands) {
  EpisodeOptions o;
  o.scenario_file = Fixture("oncoming.yaml");
  o.planner = "teb";
  o.seed = 1;
  o.scenario_overrides = YAML::Load("{simulation: {duration: 4}}");
  o.out_dir = dir.string();
  o.write_bands = bands;
  return RunEpisode(o);
}

std::string ErrorOf(const std::string& dir) {
  try {
    WriteReport(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// The number of `kind` rows of bands.csv.
int BandsRows(const fs::path& path, const std::string& kind) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    const size_t comma = line.find(',');
    rows += line.compare(comma + 1, kind.size() + 1, kind + ",") == 0;
  }
  return rows;
}

TEST(Report, EpisodeFolderHasThePlayerWithEveryCycleAndBand) {
  const fs::path dir = fs::path(::testing::TempDir()) / "report_test_episode";
  fs::remove_all(dir);
  const EpisodeResult r = RunShortEpisode(dir, /*bands=*/true);
  ASSERT_FALSE(r.cycles.empty());
  ASSERT_TRUE(fs::is_regular_file(dir / "world.json"));

  const ReportResult report = WriteReport(dir.string());
  EXPECT_EQ(report.kind, "episode");
  EXPECT_EQ(report.episodes, 1);
  EXPECT_EQ(report.players, 1);
  EXPECT_EQ(report.index_html, (dir / "report" / "index.html").string());
  for (const char* file :
       {"index.html", "episode_0.html", "viewer.js", "viewer.css",
        "data/summary.js", "data/episode_0.js"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "report" / file)) << file;
  }
  EXPECT_FALSE(fs::exists(dir / "report.partial"));
  const std::string page = ReadText(dir / "report" / "episode_0.html");
  EXPECT_THAT(page, HasSubstr("<script src=\"data/episode_0.js\">"));
  EXPECT_THAT(page, Not(HasSubstr("@EPISODE_DATA@")));
  // Nothing the pages load comes from the network.
  for (const char* file : {"index.html", "episode_0.html", "viewer.js"}) {
    const std::string text = ReadText(dir / "report" / file);
    EXPECT_THAT(text, Not(HasSubstr("http://"))) << file;
    EXPECT_THAT(text, Not(HasSubstr("https://"))) << file;
    EXPECT_THAT(text, Not(HasSubstr("fetch("))) << file;
  }

  const JsonValue summary =
      ScriptData(dir / "report" / "data" / "summary.js", "MPTEB_SUMMARY");
  EXPECT_EQ(Member(summary, "kind").string(), "episode");
  const JsonValue& episodes = Member(summary, "episodes");
  ASSERT_EQ(episodes.size(), 1u);
  EXPECT_EQ(Member(episodes.items()[0], "page").string(), "episode_0.html");
  EXPECT_EQ(Member(Member(summary, "metrics"), "planner").string(), "teb");

  const JsonValue data =
      ScriptData(dir / "report" / "data" / "episode_0.js", "MPTEB_EPISODE");
  const JsonValue& cycles = Member(data, "cycles");
  ASSERT_EQ(Member(cycles, "t").size(), r.cycles.size());
  const JsonValue& status = Member(cycles, "status");
  ASSERT_EQ(status.size(), r.cycles.size());
  for (size_t i = 0; i < r.cycles.size(); ++i) {
    EXPECT_NEAR(Member(cycles, "t").numbers()[i], r.cycles[i].t, 1e-6) << i;
    EXPECT_EQ(status.items()[i].string(), ToString(r.cycles[i].status)) << i;
    EXPECT_NEAR(Member(cycles, "cmd_v").numbers()[i], r.cycles[i].cmd_v,
                1e-6 * (1 + std::abs(r.cycles[i].cmd_v)))
        << i;
  }
  // One entry per cycle; together every band and person row of bands.csv.
  const JsonValue& bands = Member(data, "bands");
  ASSERT_EQ(bands.size(), r.cycles.size());
  size_t band_numbers = 0;
  size_t person_points = 0;
  for (const JsonValue& cycle : bands.items()) {
    band_numbers += Member(cycle, "band").size();
    for (const JsonValue& person : Member(cycle, "people").items()) {
      EXPECT_EQ(Member(person, "id").number(), 1.0);
      for (const JsonValue& sample : Member(person, "samples").items()) {
        EXPECT_EQ(sample.size(), 2 * Member(person, "t").size());
        person_points += sample.size() / 2;
      }
    }
  }
  const int band_rows = BandsRows(dir / "bands.csv", "band");
  EXPECT_GT(band_rows, static_cast<int>(r.cycles.size()));
  EXPECT_EQ(band_numbers, 4u * band_rows);  // t, x, y, theta per pose
  EXPECT_EQ(person_points,
            static_cast<size_t>(BandsRows(dir / "bands.csv", "person")));
  EXPECT_GT(person_points, 0u);

  // The world: the walls of the fixture, the goal, the person's radius.
  const JsonValue& world = Member(data, "world");
  EXPECT_EQ(Member(world, "obstacles").size(), 4u);  // a closed wall
  EXPECT_EQ(Member(Member(world, "robot"), "goal").numbers(),
            (std::vector<double>{5, 0}));
  ASSERT_EQ(Member(world, "people").size(), 1u);
  const JsonValue& trajectory = Member(data, "trajectory");
  ASSERT_EQ(Member(trajectory, "people").size(), 1u);
  EXPECT_EQ(Member(Member(trajectory, "people").items()[0], "x").size(),
            Member(trajectory, "t").size());
  EXPECT_TRUE(Member(data, "episode_png").IsNull());  // not rendered
  EXPECT_EQ(Member(data, "folder").string(), "..");
}

TEST(Report, WithoutBandsThePlayerHasNone) {
  const fs::path dir = fs::path(::testing::TempDir()) / "report_test_plain";
  fs::remove_all(dir);
  RunShortEpisode(dir, /*bands=*/false);
  EXPECT_EQ(WriteReport(dir.string()).players, 1);
  const JsonValue data =
      ScriptData(dir / "report" / "data" / "episode_0.js", "MPTEB_EPISODE");
  EXPECT_TRUE(Member(data, "bands").IsNull());
  EXPECT_FALSE(Member(data, "cycles").IsNull());
  // The player says why (viewer.js).
  EXPECT_THAT(ReadText(dir / "report" / "viewer.js"),
              HasSubstr("no bands.csv (run with --bands)"));
}

// An experiment folder: runs.csv, summary.md, a figure; one episode with
// its files, one with metrics.json alone, one without a folder.
TEST(Report, ExperimentFolderListsEveryRunAndLinksThePlayers) {
  const fs::path dir = fs::path(::testing::TempDir()) / "report_test_exp";
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunTable table;
  table.metric_names = {"success", "total_time_s"};
  for (int i = 0; i < 3; ++i) {
    RunRow row;
    row.index = i;
    row.scenario = "oncoming";
    row.planner = "teb";
    row.variant = "default";
    row.predictor = "cv";
    row.perception = "gt";
    row.seed = i + 1;
    row.config_hash = "0123456789abcdef";
    row.metrics = {1.0, 4.0 + i};
    table.rows.push_back(row);
  }
  WriteRunsCsv(table, (dir / "runs.csv").string());
  RunSpec spec;
  spec.scenario = "oncoming";
  spec.variant = "default";
  spec.planner = "teb";
  spec.predictor = "cv";
  spec.perception = "gt";
  spec.seed = 1;
  RunShortEpisode(EpisodeDirectory((dir / "runs").string(), spec), true);
  spec.seed = 2;
  const fs::path metrics_only = EpisodeDirectory((dir / "runs").string(), spec);
  fs::create_directories(metrics_only);
  std::ofstream(metrics_only / "metrics.json") << "{\"success\": 1}\n";
  std::ofstream(dir / "summary.md")
      << "# Experiment x\n\nMean over the runs.\n\n| scenario | runs |\n"
         "|---|---|\n| oncoming | 3 |\n";
  std::ofstream(dir / "fig_oncoming.png") << "not really a png";

  const ReportResult report = WriteReport(dir.string());
  EXPECT_EQ(report.kind, "experiment");
  EXPECT_EQ(report.episodes, 3);
  EXPECT_EQ(report.players, 1);
  EXPECT_TRUE(fs::is_regular_file(dir / "report" / "episode_0.html"));
  EXPECT_FALSE(fs::exists(dir / "report" / "episode_1.html"));

  const JsonValue summary =
      ScriptData(dir / "report" / "data" / "summary.js", "MPTEB_SUMMARY");
  EXPECT_EQ(Member(summary, "markdown").string(), "summary.md");
  const JsonValue& blocks = Member(summary, "blocks");
  ASSERT_EQ(blocks.size(), 3u);  // heading, paragraph, table
  EXPECT_EQ(Member(blocks.items()[0], "h").string(), "Experiment x");
  EXPECT_EQ(Member(blocks.items()[1], "p").string(), "Mean over the runs.");
  const JsonValue& md_table = Member(blocks.items()[2], "table");
  ASSERT_EQ(Member(md_table, "rows").size(), 1u);
  EXPECT_EQ(Member(md_table, "rows").items()[0].items()[1].string(), "3");
  const JsonValue& episodes = Member(summary, "episodes");
  ASSERT_EQ(episodes.size(), 3u);
  EXPECT_EQ(Member(episodes.items()[0], "page").string(), "episode_0.html");
  EXPECT_EQ(Member(episodes.items()[0], "name").string(),
            "runs/oncoming/default/teb/seed_1");
  EXPECT_TRUE(Member(episodes.items()[1], "page").IsNull());
  EXPECT_EQ(Member(episodes.items()[1], "note").string(),
            "no cycles.csv: no player");
  EXPECT_EQ(Member(episodes.items()[2], "note").string(), "no episode files");
  EXPECT_EQ(Member(episodes.items()[2], "metrics").numbers(),
            (std::vector<double>{1.0, 6.0}));
  const JsonValue& figures = Member(summary, "figures");
  ASSERT_EQ(figures.size(), 1u);
  EXPECT_EQ(Member(figures.items()[0], "src").string(), "../fig_oncoming.png");
  const JsonValue data =
      ScriptData(dir / "report" / "data" / "episode_0.js", "MPTEB_EPISODE");
  EXPECT_EQ(Member(data, "folder").string(),
            "../runs/oncoming/default/teb/seed_1");
  EXPECT_EQ(Member(data, "title").string(),
            "oncoming / default / teb / seed 1");

  // table1.md makes it a table folder.
  std::ofstream(dir / "table1.md") << "# Table 1\n\n| a | b |\n|---|---|\n";
  EXPECT_EQ(WriteReport(dir.string()).kind, "table");
  EXPECT_EQ(Member(ScriptData(dir / "report" / "data" / "summary.js",
                              "MPTEB_SUMMARY"),
                   "markdown")
                .string(),
            "table1.md");
}

// `mpteb experiment --bands`: every episode folder has its bands.csv, so
// every player draws bands.
TEST(Report, ExperimentWithBandsGivesEveryPlayerItsBands) {
  const fs::path dir = fs::path(::testing::TempDir()) / "report_test_bands";
  fs::remove_all(dir);
  std::vector<RunSpec> runs;
  for (int i = 0; i < 2; ++i) {
    RunSpec run;
    run.index = i;
    run.scenario_file = Fixture("oncoming.yaml");
    run.scenario = "oncoming";
    run.planner = "teb";
    run.variant = "short";
    run.predictor = "cv";
    run.perception = "gt";
    run.seed = 1 + i;
    run.scenario_overrides = YAML::Load("{simulation: {duration: 3}}");
    runs.push_back(run);
  }
  ExperimentRunOptions options;
  options.runs_directory = (dir / "runs").string();
  options.write_bands = true;
  WriteRunsCsv(RunExperiment(runs, 3, options), (dir / "runs.csv").string());
  for (const RunSpec& run : runs) {
    EXPECT_TRUE(fs::is_regular_file(
        fs::path(EpisodeDirectory(options.runs_directory, run)) / "bands.csv"))
        << run.seed;
  }
  EXPECT_EQ(WriteReport(dir.string()).players, 2);
  for (const char* script : {"episode_0.js", "episode_1.js"}) {
    const JsonValue data =
        ScriptData(dir / "report" / "data" / script, "MPTEB_EPISODE");
    EXPECT_GT(Member(data, "bands").size(), 0u) << script;
    EXPECT_EQ(Member(data, "bands").size(),
              Member(Member(data, "cycles"), "t").size())
        << script;
  }
}

TEST(Report, BadFoldersAndFilesAreInputErrors) {
  const fs::path root = fs::path(::testing::TempDir()) / "report_test_bad";
  fs::remove_all(root);
  EXPECT_THAT(ErrorOf((root / "absent").string()),
              HasSubstr("absent: no such directory"));
  fs::create_directories(root / "empty");
  const std::string empty = ErrorOf((root / "empty").string());
  EXPECT_THAT(empty, HasSubstr("empty: not an output folder of mpteb"));
  EXPECT_THAT(empty, HasSubstr("table1.md"));
  EXPECT_THAT(empty, HasSubstr("runs.csv"));
  EXPECT_THAT(empty, HasSubstr("metrics.json"));
  EXPECT_FALSE(fs::exists(root / "empty" / "report"));

  // A cycles.csv with a value that is not a number: the file, the line and
  // the column; the earlier report stays.
  const fs::path dir = root / "episode";
  RunShortEpisode(dir, /*bands=*/true);
  WriteReport(dir.string());
  std::string cycles = ReadText(dir / "cycles.csv");
  const size_t second = cycles.find('\n') + 1;
  cycles.replace(second, cycles.find(',', second) - second, "soon");
  std::ofstream(dir / "cycles.csv") << cycles;
  const std::string message = ErrorOf(dir.string());
  EXPECT_THAT(message, HasSubstr("cycles.csv: line 2: column 't': 'soon' is "
                                 "not a number"));
  EXPECT_TRUE(fs::is_regular_file(dir / "report" / "episode_0.html"));
  EXPECT_FALSE(fs::exists(dir / "report.partial"));

  // bands.csv of another episode: its cycle times are no cycle's.
  std::ofstream(dir / "cycles.csv")
      << "t,x,y,theta,v,omega,status,cmd_v,cmd_omega,planning_ms,"
         "prediction_ms,num_people,reason\n"
         "0.5,0,0,0,0,0,ok,0,0,1,1,0,\"a, quoted \"\"reason\"\"\"\n";
  EXPECT_THAT(ErrorOf(dir.string()),
              HasSubstr("bands.csv: line 2: column 'cycle_t': 0 is the time "
                        "of no cycle of cycles.csv"));
  fs::remove(dir / "bands.csv");
  WriteReport(dir.string());
  const JsonValue data =
      ScriptData(dir / "report" / "data" / "episode_0.js", "MPTEB_EPISODE");
  EXPECT_EQ(Member(Member(data, "cycles"), "reason").items()[0].string(),
            "a, quoted \"reason\"");

  // A metrics.json that is not JSON.
  std::ofstream(dir / "metrics.json") << "{\"success\": ";
  EXPECT_THAT(ErrorOf(dir.string()), HasSubstr("metrics.json: JSON error"));
}

}  // namespace
}  // namespace mpteb
