// Predictor timings: one prediction call for a scene of 10 people with 20
// samples, as the planner makes every control cycle.

#include <cmath>
#include <string>

#include "benchmark/benchmark.h"
#include "predictors/constant_velocity_predictor.h"
#include "predictors/predictor.h"
#include "predictors/predictor_factory.h"
#ifdef MPTEB_HAVE_TORCH
#include "predictors/social_gan_predictor.h"
#endif

namespace mpteb {
namespace {

constexpr int kPeople = 10;
constexpr int kSamples = 20;

// Ten people on crossing straight lines, 8 positions 0.4 s apart.
PredictorInput TenPeople() {
  PredictorInput input;
  for (int p = 0; p < kPeople; ++p) {
    AgentHistory person;
    person.id = p;
    const double angle = 0.6 * p;
    const Eigen::Vector2d velocity(1.2 * std::cos(angle),
                                   1.2 * std::sin(angle));
    const Eigen::Vector2d start(0.7 * p, -0.4 * p);
    for (int t = 0; t < kObsLen; ++t) {
      person.positions.push_back(start + velocity * (kPredictionStep * t));
      person.stamps.push_back(kPredictionStep * t);
    }
    input.people.push_back(person);
  }
  return input;
}

void BM_ConstantVelocity(benchmark::State& state) {
  const PredictorInput input = TenPeople();
  ConstantVelocityPredictor::Options options;
  options.heading_noise_std = 0.4;
  const ConstantVelocityPredictor predictor(options);
  uint64_t seed = 0;
  for (auto _ : state) {
    PredictorOutput out = predictor.Predict(input, kSamples, ++seed);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_ConstantVelocity)->Unit(benchmark::kMicrosecond);

#ifdef MPTEB_HAVE_TORCH
void BM_SganInference(benchmark::State& state) {
  const PredictorInput input = TenPeople();
  const SocialGanPredictor predictor(DefaultSganModelDirectory() +
                                     "/sgan-20vp-20_zara1_12_model.json");
  uint64_t seed = 0;
  for (auto _ : state) {
    PredictorOutput out = predictor.Predict(input, kSamples, ++seed);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_SganInference)->Unit(benchmark::kMillisecond);
#endif

}  // namespace
}  // namespace mpteb
