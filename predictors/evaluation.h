#ifndef MPTEB_PREDICTORS_EVALUATION_H_
#define MPTEB_PREDICTORS_EVALUATION_H_

#include <cstdint>
#include <string>

#include "predictors/predictor.h"
#include "predictors/trajectory_dataset.h"

namespace mpteb {

struct EvaluationOptions {
  int num_samples = 20;
  uint64_t seed = 0;
  // Worker threads over windows (TBB); <= 0: TBB's default.
  int num_threads = 0;
};

struct EvaluationResult {
  double ade = 0.0;  // m
  double fde = 0.0;  // m
  int num_windows = 0;
  int num_persons = 0;
  int num_samples = 0;
  double seconds = 0.0;  // wall time of the evaluation
};

// Best-of-K ADE/FDE by Social GAN's rule (scripts/evaluate_model.py): for
// every window and sample, the displacement errors are summed over the
// window's persons (ADE: over all kPredLen steps; FDE: last step only); the
// minimum over the K samples is taken per window, separately for ADE and
// FDE; then
//   ADE = sum over windows / (persons * kPredLen),
//   FDE = sum over windows / persons,
// persons counting person-windows.  Windows run in parallel, each with
// the seed MixSeed(seed, window index), so the result does not depend on
// the number of threads.  A deterministic predictor is asked for one sample.
EvaluationResult EvaluateAdeFde(const Predictor& predictor,
                                const TrajectoryDataset& dataset,
                                const EvaluationOptions& options);

// The same for one window: the per-window minimum sums (metres, not yet
// divided), for tests and for reporting.
void WindowErrorSums(const TrajectoryWindow& window,
                     const SceneFutures& futures, double* ade_sum,
                     double* fde_sum);

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_EVALUATION_H_
