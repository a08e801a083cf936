#ifndef MPTEB_PREDICTORS_CONSTANT_VELOCITY_PREDICTOR_H_
#define MPTEB_PREDICTORS_CONSTANT_VELOCITY_PREDICTOR_H_

#include <string>

#include "predictors/predictor.h"

namespace mpteb {

// Constant-velocity extrapolation of the last observed displacement:
//   p(t) = p_7 + (t + 1) * R(theta_k) (p_7 - p_6),  t = 0..11,
// with theta_k = 0 when heading_noise_std is 0 (all samples identical), and
// otherwise drawn for every sample and agent from N(0, heading_noise_std^2)
// (the sampled constant-velocity model of Schoeller et al., "What the
// constant velocity model can teach us about pedestrian motion prediction",
// RA-L 2020).  Deterministic for a given seed.
class ConstantVelocityPredictor : public Predictor {
 public:
  struct Options {
    double heading_noise_std = 0.0;  // rad, >= 0
  };

  ConstantVelocityPredictor() : ConstantVelocityPredictor(Options()) {}
  // Throws InputError for a negative or non-finite noise.
  explicit ConstantVelocityPredictor(const Options& options);

  std::string Name() const override;
  bool IsDeterministic() const override {
    return options_.heading_noise_std == 0.0;
  }
  SceneFutures PredictScene(const ObservedScene& scene, int num_samples,
                            uint64_t seed) const override;

 private:
  Options options_;
};

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_CONSTANT_VELOCITY_PREDICTOR_H_
