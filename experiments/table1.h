#ifndef MPTEB_EXPERIMENTS_TABLE1_H_
#define MPTEB_EXPERIMENTS_TABLE1_H_

// The paper's Table 1 setting (Canh et al., ICCAS 2024): its four scenarios
// x dwa, teb, mpteb x 10 seeds, and our figures beside the paper's.

#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace mpteb {

struct Table1Options {
  int num_seeds = 10;     // seeds 1..num_seeds
  std::string predictor;  // empty: sgan when built with libtorch, else cv
  std::string perception = "sim";  // the paper's RGB-D pipeline
};

// The paper's predictor when the build has it: sgan with libtorch, else cv.
std::string DefaultTable1Predictor();

// The grid; scenarios from DefaultScenarioDirectory(), planner parameters
// from experiments/table1_params.yaml.
ExperimentSpec Table1Spec(const Table1Options& options);

// The paper's published means (len m, time s, min H-R m) for a scenario and
// planner; false when the paper has none.
bool PaperTable1(const std::string& scenario, const std::string& planner,
                 double* length, double* time, double* min_hr);

// table1.csv: one row per scenario and planner with the columns
//   scenario, planner, runs, success_rate, collisions, path_length_m_mean,
//   path_length_m_std, total_time_s_mean, total_time_s_std,
//   min_hr_center_m_mean, min_hr_surface_m_mean, min_hr_surface_m_std,
// then extra metrics (min_hr_center_m_std, timeout_rate, personal/intimate
// zone times, planning time, jerk, irregularity); collisions is the total
// over the runs, the rates are fractions, everything else means over all
// runs.  table1.md: the same with the paper's figures beside ours.
void WriteTable1(const RunTable& table, const std::string& directory);

// Prints table1.md's main table to stdout.
void PrintTable1(const RunTable& table);

// One figure per scenario, fig_<scenario>.png: the episodes of the first
// seed of every planner side by side (each run's episode.png, with the
// predictions it drew), like the paper's Figs. 3-6.  Returns the files
// written.
std::vector<std::string> ComposeTable1Figures(const RunTable& table,
                                              const std::string& runs_directory,
                                              const std::string& directory);

}  // namespace mpteb

#endif  // MPTEB_EXPERIMENTS_TABLE1_H_
