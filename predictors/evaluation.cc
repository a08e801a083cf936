#include "predictors/evaluation.h"

#include <chrono>
#include <limits>
#include <vector>

#include "framework/input_error.h"
#include "glog/logging.h"
#include "tbb/blocked_range.h"
#include "tbb/global_control.h"
#include "tbb/parallel_for.h"

namespace mpteb {

void WindowErrorSums(const TrajectoryWindow& window,
                     const SceneFutures& futures, double* ade_sum,
                     double* fde_sum) {
  CHECK_EQ(static_cast<int>(futures.size()), window.size());
  CHECK_GT(window.size(), 0);
  const int num_samples = static_cast<int>(futures[0].size());
  double best_ade = std::numeric_limits<double>::infinity();
  double best_fde = std::numeric_limits<double>::infinity();
  for (int k = 0; k < num_samples; ++k) {
    double ade = 0.0;
    double fde = 0.0;
    for (int p = 0; p < window.size(); ++p) {
      CHECK_EQ(static_cast<int>(futures[p].size()), num_samples);
      const PredTrack error = futures[p][k] - window.future[p];
      ade += error.colwise().norm().sum();
      fde += error.col(kPredLen - 1).norm();
    }
    best_ade = std::min(best_ade, ade);
    best_fde = std::min(best_fde, fde);
  }
  *ade_sum = best_ade;
  *fde_sum = best_fde;
}

EvaluationResult EvaluateAdeFde(const Predictor& predictor,
                                const TrajectoryDataset& dataset,
                                const EvaluationOptions& options) {
  if (options.num_samples < 1) {
    throw InputError("evaluation: number of samples must be >= 1, got " +
                     std::to_string(options.num_samples));
  }
  if (dataset.num_windows() == 0) {
    throw InputError("evaluation: the dataset has no windows");
  }
  const auto start = std::chrono::steady_clock::now();
  const int samples = predictor.IsDeterministic() ? 1 : options.num_samples;
  const int n = dataset.num_windows();
  std::vector<double> ade(n), fde(n);
  auto run = [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, n),
                      [&](const tbb::blocked_range<int>& range) {
                        for (int w = range.begin(); w < range.end(); ++w) {
                          const TrajectoryWindow& window = dataset.windows()[w];
                          const SceneFutures futures = predictor.PredictScene(
                              WindowScene(window), samples,
                              MixSeed(options.seed, w));
                          WindowErrorSums(window, futures, &ade[w], &fde[w]);
                        }
                      });
  };
  if (options.num_threads > 0) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              options.num_threads);
    run();
  } else {
    run();
  }
  // Summed in window order so that the result is the same for any thread
  // count.
  double ade_total = 0.0;
  double fde_total = 0.0;
  for (int w = 0; w < n; ++w) {
    ade_total += ade[w];
    fde_total += fde[w];
  }
  EvaluationResult result;
  result.num_windows = n;
  result.num_persons = dataset.num_persons();
  result.num_samples = options.num_samples;
  result.ade = ade_total / (static_cast<double>(result.num_persons) * kPredLen);
  result.fde = fde_total / result.num_persons;
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return result;
}

}  // namespace mpteb
