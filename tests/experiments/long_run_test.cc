// A process that runs many episodes must not grow with their number:
// 300 hteb episodes of reverse_direction under table1_params (the setting
// in which oneTBB's never-freed arenas, one per planning call, had grown a
// 300-episode run by ~300 MB; planners/task_arena_pool.h).

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "gtest/gtest.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {
namespace {

// Resident set size in MB (/proc/self/statm's second field is in pages).
double ResidentMegabytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0;
  long resident = 0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

TEST(LongRunTest, ResidentSetStaysBoundedOver300HtebEpisodes) {
  const std::string experiments =
      std::string(MPTEB_SOURCE_DIR) + "/experiments";
  const ExperimentSpec spec = ParseExperiment(
      YAML::Load("{scenarios: [reverse_direction], planners: [hteb], "
                 "seeds: {first: 1, count: 300}, "
                 "params: table1_params.yaml}"),
      "long_run", experiments);
  const std::vector<RunSpec> runs = ExpandGrid(spec);
  ASSERT_EQ(runs.size(), 300u);
  double at_50 = 0.0;
  double at_300 = 0.0;
  RunExperiment(runs, spec.num_samples, /*jobs=*/2, /*runs_directory=*/"",
                [&](int done, int) {
                  if (done == 50) at_50 = ResidentMegabytes();
                  if (done == 300) at_300 = ResidentMegabytes();
                });
  std::printf("resident set: %.1f MB after 50 episodes, %.1f MB after 300\n",
              at_50, at_300);
  ASSERT_GT(at_50, 0.0);
  // Measured growth from episode 50 to 300 (see
  // paper/notes/performance.md): ~240 MB with an arena per planning call, a few MB
  // with the pooled arenas (allocator noise).  30 MB is far from both.
  EXPECT_LT(at_300 - at_50, 30.0);
}

}  // namespace
}  // namespace mpteb
