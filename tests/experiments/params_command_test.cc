// `mpteb params --list`: every key with its default, unit, range and help.

#include <sys/wait.h>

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
  std::string out;
};

// stdout and the exit code (stderr to /dev/null).
ToolRun RunTool(const std::string& args) {
  ToolRun run;
  FILE* pipe = popen(
      (std::string(MPTEB_TOOL) + " " + args + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) {
    run.out.append(buffer, n);
  }
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

TEST(ParamsCommand, ListsEveryKeyWithDefaultUnitRangeAndHelp) {
  const ToolRun run = RunTool("params --list");
  ASSERT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.out, MatchesRegex("key +default +unit +range +help\n.*"));
  EXPECT_THAT(run.out, MatchesRegex(".*\nmax_vel_x +0\\.4 +m/s +\\[0\\.001, "
                                    "100\\] +forward velocity limit\n.*"));
  EXPECT_THAT(run.out, MatchesRegex(".*\nmpteb\\.people\\.samples_per_person "
                                    "+3 +- +\\[1, 100\\] .*"));
  EXPECT_THAT(run.out,
              MatchesRegex(".*\nmpteb\\.predicted_human\\.weight +100 .*"));
  EXPECT_THAT(run.out, HasSubstr("\ndwa.sim_time "));
  EXPECT_THAT(run.out, HasSubstr("\nedges.<type>.enabled "));
  EXPECT_THAT(run.out, HasSubstr("\nmpteb.give_way.fixed_width.enabled "));
  EXPECT_THAT(run.out, Not(HasSubstr("weight_optimaltime_factor")));
  // The crowd baselines' sections.
  EXPECT_THAT(run.out, MatchesRegex(".*\norca\\.time_horizon +5 +s +"
                                    "\\[0\\.001, 1000\\] .*"));
  EXPECT_THAT(run.out, HasSubstr("\norca.people_reciprocal "));
  EXPECT_THAT(run.out, MatchesRegex(".*\nsf\\.tau +0\\.5 +s .*"));
  EXPECT_THAT(run.out, HasSubstr("\nsf.lookahead "));
}

TEST(ParamsCommand, FiltersByPlannerAndSection) {
  const ToolRun teb = RunTool("params --list --planner teb");
  ASSERT_EQ(teb.exit_code, 0);
  EXPECT_THAT(teb.out, Not(HasSubstr("\nmpteb.")));
  EXPECT_THAT(teb.out, Not(HasSubstr("\ndwa.")));
  const ToolRun give_way = RunTool("params --list --section mpteb.give_way");
  ASSERT_EQ(give_way.exit_code, 0);
  EXPECT_THAT(give_way.out, HasSubstr("\nmpteb.give_way.enabled "));
  EXPECT_THAT(give_way.out, Not(HasSubstr("\nmpteb.people")));
  const ToolRun orca = RunTool("params --list --planner orca");
  ASSERT_EQ(orca.exit_code, 0);
  EXPECT_THAT(orca.out, HasSubstr("\norca.neighbor_dist "));
  EXPECT_THAT(orca.out, HasSubstr("\nmax_vel_x "));  // the robot's limits
  EXPECT_THAT(orca.out, Not(HasSubstr("\nsf.")));
  EXPECT_THAT(orca.out, Not(HasSubstr("\nedges.")));
  EXPECT_THAT(orca.out, Not(HasSubstr("\nmpteb.")));
  const ToolRun sf = RunTool("params --list --section sf");
  ASSERT_EQ(sf.exit_code, 0);
  EXPECT_THAT(sf.out, HasSubstr("\nsf.slow_for_bodies "));
  EXPECT_THAT(sf.out, Not(HasSubstr("\norca.")));
  EXPECT_EQ(RunTool("params --list --section mpteb.nothing").exit_code, 2);
  EXPECT_EQ(RunTool("params --list --planner nothing").exit_code, 2);
  EXPECT_EQ(RunTool("params").exit_code, 2);
}

}  // namespace
}  // namespace mpteb
