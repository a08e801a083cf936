#include "predictors/linear_predictor.h"

#include "glog/logging.h"

namespace mpteb {

SceneFutures LinearPredictor::PredictScene(const ObservedScene& scene,
                                           int num_samples,
                                           uint64_t /*seed*/) const {
  CHECK_GE(num_samples, 1);
  // Closed-form least squares for equally spaced t = 0..n-1.
  constexpr double n = kObsLen;
  constexpr double t_mean = (n - 1.0) / 2.0;
  double t_var = 0.0;
  for (int t = 0; t < kObsLen; ++t) t_var += (t - t_mean) * (t - t_mean);
  SceneFutures futures(scene.size());
  for (int a = 0; a < scene.size(); ++a) {
    const ObsTrack& track = scene.tracks[a];
    const Eigen::Vector2d mean = track.rowwise().mean();
    Eigen::Vector2d slope = Eigen::Vector2d::Zero();
    for (int t = 0; t < kObsLen; ++t) {
      slope += (t - t_mean) * (track.col(t) - mean);
    }
    slope /= t_var;
    PredTrack future;
    for (int t = 0; t < kPredLen; ++t) {
      future.col(t) = mean + (kObsLen + t - t_mean) * slope;
    }
    futures[a].assign(num_samples, future);
  }
  return futures;
}

}  // namespace mpteb
