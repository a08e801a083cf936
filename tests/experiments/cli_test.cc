// The mpteb tool's contract: exit codes, one-line errors, real output.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

struct ToolRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

ToolRun RunTool(const std::string& args) {
  const std::string err_path = ::testing::TempDir() + "/mpteb_cli_stderr.txt";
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
  for (const char* args : {"", "--bogus", "plan --bogus", "plan --poses 1",
                           "plan --poses abc", "nosuchcommand"}) {
    const ToolRun run = RunTool(args);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_EQ(CountLines(run.err), 1) << args << ": " << run.err;
    EXPECT_THAT(run.err, HasSubstr("mpteb: error:")) << args;
  }
}

TEST(MptebTool, PlanPrintsARealResult) {
  const ToolRun run = RunTool("plan");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("status: converged"));
  EXPECT_THAT(run.out, HasSubstr("shortest_path"));
  EXPECT_THAT(run.out, HasSubstr("time_optimal"));
  EXPECT_THAT(run.out, HasSubstr("solve time:"));
}

}  // namespace
}  // namespace mpteb
