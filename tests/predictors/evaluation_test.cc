#include "predictors/evaluation.h"

#include <map>
#include <vector>

#include "framework/input_error.h"
#include "gtest/gtest.h"
#include "predictors/constant_velocity_predictor.h"

namespace mpteb {
namespace {

// A window of people walking in straight lines along +x, person p at
// y = p, speed 1 m/s; the ground truth continues the line shifted by
// `offsets[p]` metres in y (constant over the 12 steps).
TrajectoryWindow StraightWindow(const std::vector<double>& offsets,
                                int first_id) {
  TrajectoryWindow window;
  for (size_t p = 0; p < offsets.size(); ++p) {
    ObsTrack obs;
    PredTrack future;
    for (int t = 0; t < kObsLen; ++t) {
      obs.col(t) = Eigen::Vector2d(0.4 * t, static_cast<double>(p));
    }
    for (int t = 0; t < kPredLen; ++t) {
      future.col(t) = Eigen::Vector2d(0.4 * (kObsLen + t),
                                      static_cast<double>(p) + offsets[p]);
    }
    window.person_ids.push_back(first_id + static_cast<int>(p));
    window.observed.push_back(obs);
    window.future.push_back(future);
  }
  return window;
}

TEST(EvaluateAdeFdeTest, ConstantVelocityOnAHandMadeDataset) {
  // Window 0: errors 0 and 0.5 m at every step; window 1: 0.1, 0.2, 0.3.
  const TrajectoryDataset dataset(
      {StraightWindow({0.0, 0.5}, 0), StraightWindow({0.1, -0.2, 0.3}, 10)});
  EXPECT_EQ(dataset.num_persons(), 5);
  const EvaluationResult result =
      EvaluateAdeFde(ConstantVelocityPredictor(), dataset, {});
  // Sum over windows of the summed per-person errors: 12 * (0.5 + 0.6).
  EXPECT_NEAR(result.ade, 12 * 1.1 / (5 * 12), 1e-12);
  EXPECT_NEAR(result.fde, 1.1 / 5, 1e-12);
  EXPECT_EQ(result.num_windows, 2);
  EXPECT_EQ(result.num_persons, 5);
}

// Returns the ground truth plus, for sample k and person p, a y offset
// offsets[k][p] at every step (and twice it at the last step).
class OffsetPredictor : public Predictor {
 public:
  OffsetPredictor(const TrajectoryWindow& window,
                  std::vector<std::vector<double>> offsets)
      : window_(window), offsets_(std::move(offsets)) {}
  std::string Name() const override { return "offset"; }
  SceneFutures PredictScene(const ObservedScene& scene, int num_samples,
                            uint64_t /*seed*/) const override {
    SceneFutures futures(scene.size());
    for (int p = 0; p < scene.size(); ++p) {
      for (int k = 0; k < num_samples; ++k) {
        PredTrack track = window_.future[p];
        track.row(1).array() += offsets_[k][p];
        track(1, kPredLen - 1) += offsets_[k][p];
        futures[p].push_back(track);
      }
    }
    return futures;
  }

 private:
  TrajectoryWindow window_;
  std::vector<std::vector<double>> offsets_;
};

TEST(EvaluateAdeFdeTest, TakesTheMinimumOverSamplesOfTheWindowSum) {
  const TrajectoryWindow window = StraightWindow({0.0, 0.0}, 0);
  const TrajectoryDataset dataset({window});
  // Sample 0 is perfect for person 0 and 2 m off for person 1; sample 1 is
  // 1 m and 0.5 m off.  Per window and sample the sums per step are 2 and
  // 1.5: the minimum is sample 1.  (A minimum per person would give 0.5.)
  const OffsetPredictor predictor(window, {{0.0, 2.0}, {1.0, 0.5}});
  EvaluationOptions options;
  options.num_samples = 2;
  const EvaluationResult result = EvaluateAdeFde(predictor, dataset, options);
  // ADE: 11 steps at 1.5 plus the last at 3.0, over 2 persons * 12 steps.
  EXPECT_NEAR(result.ade, (11 * 1.5 + 3.0) / 24.0, 1e-12);
  EXPECT_NEAR(result.fde, 3.0 / 2.0, 1e-12);

  double ade_sum = 0.0, fde_sum = 0.0;
  WindowErrorSums(window, predictor.PredictScene(WindowScene(window), 2, 0),
                  &ade_sum, &fde_sum);
  EXPECT_NEAR(ade_sum, 11 * 1.5 + 3.0, 1e-12);
  EXPECT_NEAR(fde_sum, 3.0, 1e-12);
}

TEST(EvaluateAdeFdeTest, IsDeterministicAndIndependentOfThreads) {
  std::vector<TrajectoryWindow> windows;
  for (int w = 0; w < 40; ++w) {
    windows.push_back(StraightWindow({0.1 * w, -0.05 * w, 0.3}, 3 * w));
  }
  const TrajectoryDataset dataset(std::move(windows));
  ConstantVelocityPredictor::Options cv_options;
  cv_options.heading_noise_std = 0.3;
  const ConstantVelocityPredictor predictor(cv_options);
  EvaluationOptions options;
  options.seed = 11;
  options.num_threads = 1;
  const EvaluationResult one = EvaluateAdeFde(predictor, dataset, options);
  options.num_threads = 2;
  const EvaluationResult two = EvaluateAdeFde(predictor, dataset, options);
  EXPECT_EQ(one.ade, two.ade);
  EXPECT_EQ(one.fde, two.fde);
  options.seed = 12;
  const EvaluationResult other = EvaluateAdeFde(predictor, dataset, options);
  EXPECT_NE(one.ade, other.ade);
  options.num_samples = 0;
  EXPECT_THROW(EvaluateAdeFde(predictor, dataset, options), InputError);
  EXPECT_THROW(EvaluateAdeFde(predictor, TrajectoryDataset(), {}), InputError);
}

}  // namespace
}  // namespace mpteb
