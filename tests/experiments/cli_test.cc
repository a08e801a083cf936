// The mpteb tool's contract: exit codes, one-line errors, real output.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;

struct ToolRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

ToolRun RunTool(const std::string& args) {
  // ctest runs tests in parallel processes: one stderr file per process and
  // call.
  static int calls = 0;
  const std::string err_path = ::testing::TempDir() + "/mpteb_cli_stderr_" +
                               std::to_string(getpid()) + "_" +
                               std::to_string(calls++) + ".txt";
  const std::string command =
      std::string(MPTEB_TOOL) + " " + args + " 2>" + err_path;
  ToolRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    run.out.append(buffer.data(), n);
  }
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* f = fopen(err_path.c_str(), "r")) {
    while ((n = fread(buffer.data(), 1, buffer.size(), f)) > 0) {
      run.err.append(buffer.data(), n);
    }
    fclose(f);
  }
  std::remove(err_path.c_str());
  return run;
}

int CountLines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

TEST(MptebTool, HelpAndVersion) {
  const ToolRun help = RunTool("--help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* sub : {"plan", "run", "experiment", "table", "predict"}) {
    EXPECT_THAT(help.out, HasSubstr(sub));
  }
  const ToolRun version = RunTool("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_THAT(version.out, MatchesRegex("mpteb [0-9]+\\.[0-9]+\\.[0-9]+\n"));
}

TEST(MptebTool, WrongArgumentsAreOneLineAndExitCodeTwo) {
  for (const char* args : {"", "--bogus", "plan --bogus", "plan --planner x",
                           "plan --scene", "nosuchcommand"}) {
    const ToolRun run = RunTool(args);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_EQ(CountLines(run.err), 1) << args << ": " << run.err;
    EXPECT_THAT(run.err, HasSubstr("mpteb: error:")) << args;
  }
}

TEST(MptebTool, PlanPrintsARealResultAndWritesFiles) {
  const std::string out = ::testing::TempDir() + "/mpteb_plan_" +
                          std::to_string(getpid());
  const ToolRun run = RunTool("plan --out " + out);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("status: ok"));
  EXPECT_THAT(run.out, MatchesRegex("(.|\n)*poses: [0-9]+\n(.|\n)*"));
  EXPECT_THAT(run.out, HasSubstr("band duration:"));
  EXPECT_THAT(run.out, HasSubstr("velocity"));
  EXPECT_THAT(run.out, HasSubstr("time_optimal"));
  EXPECT_THAT(run.out, HasSubstr("solve time:"));
  FILE* csv = fopen((out + "/trajectory.csv").c_str(), "r");
  ASSERT_NE(csv, nullptr);
  char header[64] = {0};
  ASSERT_NE(fgets(header, sizeof(header), csv), nullptr);
  fclose(csv);
  EXPECT_STREQ(header, "t,x,y,theta,v,omega\n");
  FILE* png = fopen((out + "/plan.png").c_str(), "rb");
  ASSERT_NE(png, nullptr);
  unsigned char magic[4] = {0};
  ASSERT_EQ(fread(magic, 1, 4, png), 4u);
  fclose(png);
  EXPECT_EQ(magic[1], 'P');
  EXPECT_EQ(magic[2], 'N');
  EXPECT_EQ(magic[3], 'G');
}

TEST(MptebTool, PredictEvalEndsWithTheAdeFdeLine) {
  const ToolRun run = RunTool("predict eval --model linear --scene eth --json");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("\"scene\": \"eth\""));
  EXPECT_THAT(run.out, MatchesRegex("(.|\n)*\nADE [0-9]+\\.[0-9]{3} FDE "
                                    "[0-9]+\\.[0-9]{3}\n"));
  const ToolRun bad = RunTool("predict eval --model linear --scene mars");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(CountLines(bad.err), 1) << bad.err;
  EXPECT_THAT(bad.err, HasSubstr("mars"));
}

TEST(MptebTool, PredictExportWritesTheGeneratorAlone) {
  const std::string out = ::testing::TempDir() + "/mpteb_export_" +
                          std::to_string(getpid()) + ".json";
  const ToolRun run = RunTool(
      "predict export --model " + std::string(MPTEB_SOURCE_DIR) +
      "/models/sgan_official/sgan-20v-20_eth_12_model.json --out " + out);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("18 tensors"));
  EXPECT_THAT(run.out, HasSubstr("pooling none"));
  FILE* f = fopen(out.c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::string text;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), f)) > 0) {
    text.append(buffer.data(), n);
  }
  fclose(f);
  std::remove(out.c_str());
  EXPECT_THAT(text, HasSubstr("\"decoder.hidden2pos.weight\""));
  EXPECT_THAT(text, Not(HasSubstr("\"training\"")));
  const ToolRun missing =
      RunTool("predict export --model /nonexistent.json --out " + out);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(CountLines(missing.err), 1) << missing.err;
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent.json"));
}

TEST(MptebTool, BadSceneFileIsExitCodeOne) {
  const std::string path = ::testing::TempDir() + "/bad_scene_" +
                           std::to_string(getpid()) + ".yaml";
  FILE* f = fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  fputs("{start: [0, 0, 0], goal: [5, 0, 0], robot: {max_vel_x: -1}}\n", f);
  fclose(f);
  const ToolRun run = RunTool("plan --scene " + path + " --out " +
                              ::testing::TempDir());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(CountLines(run.err), 1) << run.err;
  EXPECT_THAT(run.err, HasSubstr("key 'robot.max_vel_x'"));
  const ToolRun missing = RunTool("plan --scene /nonexistent.yaml");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent.yaml: cannot open file"));
}

}  // namespace
}  // namespace mpteb

// `mpteb run` (appended; the same helpers).
namespace mpteb {
namespace {

std::string RunFixture(const std::string& name) {
  return std::string(MPTEB_SOURCE_DIR) + "/tests/experiments/fixtures/" + name;
}

TEST(MptebTool, RunWritesMetricsAndExitsZero) {
  const std::string out = ::testing::TempDir() + "/mpteb_run_" +
                          std::to_string(getpid());
  const ToolRun run = RunTool("run --scenario " +
                              RunFixture("empty_world.yaml") +
                              " --planner dwa --seed 3 --out " + out);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("outcome: reached the goal at "));
  EXPECT_THAT(run.out, HasSubstr("; success,"));
  EXPECT_THAT(run.out, HasSubstr("path_length_m"));
  FILE* json = fopen((out + "/metrics.json").c_str(), "r");
  ASSERT_NE(json, nullptr);
  fclose(json);
  FILE* csv = fopen((out + "/trajectory.csv").c_str(), "r");
  ASSERT_NE(csv, nullptr);
  char header[64] = {0};
  ASSERT_NE(fgets(header, sizeof(header), csv), nullptr);
  fclose(csv);
  EXPECT_STREQ(header, "t,x,y,theta,v,omega\n");
}

// The new user: reverse_direction with MP-TEB and no parameters
// plans with the scenario's robot (1 m/s, 0.5 rad/s), not teb's 0.4 m/s
// and 0.3 rad/s, prints it, and without --seed runs the file's seed.
TEST(MptebTool, RunWithoutParamsDrivesTheScenariosRobot) {
  const std::string out =
      ::testing::TempDir() + "/mpteb_run_robot_" + std::to_string(getpid());
  const ToolRun run =
      RunTool("run --scenario " + std::string(MPTEB_SOURCE_DIR) +
              "/experiments/scenarios/reverse_direction.yaml "
              "--planner mpteb --out " +
              out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("seed 1,"));  // the file's
  EXPECT_THAT(run.out,
              HasSubstr("robot limits: max_vel_x 1 m/s (robot.max_v), "
                        "max_vel_x_backwards 0.2 m/s (robot.min_v), "
                        "max_vel_theta 0.5 rad/s (robot.max_omega), "));
  EXPECT_EQ(run.err, "");  // nothing disagrees
  FILE* csv = fopen((out + "/trajectory.csv").c_str(), "r");
  ASSERT_NE(csv, nullptr);
  char line[4096];
  ASSERT_NE(fgets(line, sizeof(line), csv), nullptr);  // t,x,y,theta,v,...
  double top = 0.0;
  while (fgets(line, sizeof(line), csv) != nullptr) {
    double t, x, y, theta, v;
    if (sscanf(line, "%lf,%lf,%lf,%lf,%lf", &t, &x, &y, &theta, &v) == 5) {
      top = std::max(top, v);
    }
  }
  fclose(csv);
  EXPECT_GT(top, 0.6);
}

TEST(MptebTool, RunWrongArgumentsAreExitCodeTwo) {
  const std::string scenario = RunFixture("empty_world.yaml");
  for (const std::string& args :
       {std::string("run"), "run --scenario " + scenario,
        "run --scenario " + scenario + " --out /tmp/x --planner nosuch",
        "run --scenario " + scenario + " --out /tmp/x --perception lidar",
        "run --scenario " + scenario + " --out /tmp/x --seed -1"}) {
    const ToolRun run = RunTool(args);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_EQ(CountLines(run.err), 1) << args << ": " << run.err;
    EXPECT_THAT(run.err, HasSubstr("mpteb: error:")) << args;
  }
}

TEST(MptebTool, RunBadScenarioFileIsExitCodeOne) {
  const std::string path = ::testing::TempDir() + "/bad_scenario_" +
                           std::to_string(getpid()) + ".yaml";
  FILE* f = fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  fputs("robot: {start: [0, 0, 0], goal: [3, 0], max_vel: 1}\n", f);
  fclose(f);
  const ToolRun run = RunTool("run --scenario " + path + " --out " +
                              ::testing::TempDir() + "/mpteb_run_bad");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(CountLines(run.err), 1) << run.err;
  EXPECT_THAT(run.err, HasSubstr("key 'robot.max_vel'"));
  const ToolRun missing =
      RunTool("run --scenario /nonexistent.yaml --out /tmp/x");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent.yaml: cannot open file"));
  const ToolRun params = RunTool(
      "run --scenario " + RunFixture("empty_world.yaml") +
      " --out /tmp/x --params /nonexistent_params.yaml");
  EXPECT_EQ(params.exit_code, 1);
}

}  // namespace
}  // namespace mpteb
