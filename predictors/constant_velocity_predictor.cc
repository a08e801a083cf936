#include "predictors/constant_velocity_predictor.h"

#include <cmath>
#include <random>
#include <sstream>

#include "framework/input_error.h"
#include "glog/logging.h"

namespace mpteb {

ConstantVelocityPredictor::ConstantVelocityPredictor(const Options& options)
    : options_(options) {
  if (!std::isfinite(options_.heading_noise_std) ||
      options_.heading_noise_std < 0.0) {
    throw InputError(
        "constant-velocity predictor: heading noise must be a finite angle "
        ">= 0 (rad), got " +
        std::to_string(options_.heading_noise_std));
  }
}

std::string ConstantVelocityPredictor::Name() const {
  if (options_.heading_noise_std == 0.0) return "cv";
  std::ostringstream out;
  out << "cv(heading_noise_std=" << options_.heading_noise_std << ")";
  return out.str();
}

SceneFutures ConstantVelocityPredictor::PredictScene(const ObservedScene& scene,
                                                     int num_samples,
                                                     uint64_t seed) const {
  CHECK_GE(num_samples, 1);
  SceneFutures futures(scene.size());
  std::mt19937 rng(static_cast<uint32_t>(MixSeed(seed, 0)));
  std::normal_distribution<double> heading(0.0, 1.0);
  for (int a = 0; a < scene.size(); ++a) {
    const ObsTrack& track = scene.tracks[a];
    const Eigen::Vector2d last = track.col(kObsLen - 1);
    const Eigen::Vector2d velocity = last - track.col(kObsLen - 2);
    futures[a].resize(num_samples);
    for (int k = 0; k < num_samples; ++k) {
      Eigen::Vector2d step = velocity;
      if (options_.heading_noise_std > 0.0) {
        const double theta = options_.heading_noise_std * heading(rng);
        const double c = std::cos(theta);
        const double s = std::sin(theta);
        step = Eigen::Vector2d(c * velocity.x() - s * velocity.y(),
                               s * velocity.x() + c * velocity.y());
      }
      PredTrack& future = futures[a][k];
      for (int t = 0; t < kPredLen; ++t) {
        future.col(t) = last + (t + 1) * step;
      }
    }
  }
  return futures;
}

}  // namespace mpteb
