#include "predictors/predictor.h"

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "predictors/constant_velocity_predictor.h"
#include "predictors/linear_predictor.h"
#include "predictors/oracle_predictor.h"
#include "predictors/predictor_factory.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

// A person walking in a straight line: p(t) = origin + velocity * 0.4 t.
AgentHistory StraightLine(int id, const Eigen::Vector2d& origin,
                          const Eigen::Vector2d& velocity, int count = 8,
                          double t0 = 10.0) {
  AgentHistory history;
  history.id = id;
  for (int t = 0; t < count; ++t) {
    history.positions.push_back(origin + velocity * (kPredictionStep * t));
    history.stamps.push_back(t0 + kPredictionStep * t);
  }
  return history;
}

template <typename F>
std::string InputErrorMessage(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(ConstantVelocityPredictorTest, ExtrapolatesAStraightLine) {
  PredictorInput input;
  input.people.push_back(
      StraightLine(3, Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(0.5, -0.25)));
  const ConstantVelocityPredictor predictor;
  const PredictorOutput out = predictor.Predict(input, 3, 0);
  ASSERT_EQ(out.people.size(), 1u);
  const AgentForecast& f = out.people[0];
  EXPECT_EQ(f.id, 3);
  ASSERT_EQ(f.samples.size(), 3u);
  ASSERT_EQ(f.stamps.size(), 12u);
  // Last observation at t = 7 * 0.4 = 2.8 s after the origin: (2.4, 1.3);
  // each step adds (0.2, -0.1).
  EXPECT_NEAR(f.samples[0](0, 0), 2.6, 1e-12);
  EXPECT_NEAR(f.samples[0](1, 0), 1.2, 1e-12);
  EXPECT_NEAR(f.samples[2](0, 11), 1.0 + 0.2 * 19, 1e-12);
  EXPECT_NEAR(f.samples[2](1, 11), 2.0 - 0.1 * 19, 1e-12);
  EXPECT_NEAR(f.stamps[0], 10.0 + 0.4 * 8, 1e-12);
  EXPECT_NEAR(f.stamps[11], 10.0 + 0.4 * 19, 1e-12);
  EXPECT_FALSE(out.robot.has_value());
}

TEST(ConstantVelocityPredictorTest, UsesTheLastDisplacement) {
  // Standing, then one step of (0.3, 0): the prediction keeps that step.
  AgentHistory history =
      StraightLine(1, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0));
  history.positions[7] = Eigen::Vector2d(0.3, 0.0);
  PredictorInput input;
  input.people.push_back(history);
  const PredictorOutput out = ConstantVelocityPredictor().Predict(input, 1, 0);
  EXPECT_NEAR(out.people[0].samples[0](0, 0), 0.6, 1e-12);
  EXPECT_NEAR(out.people[0].samples[0](0, 11), 0.3 * 13, 1e-12);
}

TEST(ConstantVelocityPredictorTest, HeadingNoiseIsSeeded) {
  PredictorInput input;
  input.people.push_back(
      StraightLine(1, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 0.0)));
  input.people.push_back(
      StraightLine(2, Eigen::Vector2d(0, 5), Eigen::Vector2d(0.0, -1.2)));
  ConstantVelocityPredictor::Options options;
  options.heading_noise_std = 25.0 * M_PI / 180.0;
  const ConstantVelocityPredictor predictor(options);
  EXPECT_FALSE(predictor.IsDeterministic());
  const PredictorOutput a = predictor.Predict(input, 20, 42);
  const PredictorOutput b = predictor.Predict(input, 20, 42);
  const PredictorOutput c = predictor.Predict(input, 20, 43);
  for (int p = 0; p < 2; ++p) {
    for (int k = 0; k < 20; ++k) {
      EXPECT_EQ(a.people[p].samples[k], b.people[p].samples[k]);
    }
  }
  EXPECT_GT((a.people[0].samples[0] - c.people[0].samples[0]).norm(), 1e-6);
  EXPECT_GT((a.people[0].samples[0] - a.people[0].samples[1]).norm(), 1e-6);
  // Only the heading is perturbed: the speed (step length) stays 0.4 m.
  for (int k = 0; k < 20; ++k) {
    const PredTrack& s = a.people[0].samples[k];
    EXPECT_NEAR((s.col(11) - s.col(10)).norm(), 0.4, 1e-12);
    EXPECT_NEAR((s.col(0) - Eigen::Vector2d(2.8, 0.0)).norm(), 0.4, 1e-12);
  }
}

TEST(ConstantVelocityPredictorTest, RejectsNegativeNoise) {
  ConstantVelocityPredictor::Options options;
  options.heading_noise_std = -0.1;
  EXPECT_THROW(ConstantVelocityPredictor{options}, InputError);
}

TEST(LinearPredictorTest, ExtrapolatesAStraightLine) {
  PredictorInput input;
  input.people.push_back(
      StraightLine(5, Eigen::Vector2d(-1.0, 0.5), Eigen::Vector2d(0.25, 1.0)));
  const PredictorOutput out = LinearPredictor().Predict(input, 2, 0);
  const PredTrack& s = out.people[0].samples[1];
  for (int t = 0; t < 12; ++t) {
    EXPECT_NEAR(s(0, t), -1.0 + 0.1 * (8 + t), 1e-12);
    EXPECT_NEAR(s(1, t), 0.5 + 0.4 * (8 + t), 1e-12);
  }
}

TEST(LinearPredictorTest, FitsNoisyPointsByLeastSquares) {
  // x alternates +-0.1 around x = 0 (slope 0); y = 0.2 t with a kink at the
  // end.  Closed form: mean of t is 3.5, sum (t - 3.5)^2 = 42.
  AgentHistory h =
      StraightLine(1, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0));
  for (int t = 0; t < 8; ++t) {
    h.positions[t] = Eigen::Vector2d(t % 2 == 0 ? 0.1 : -0.1, 0.2 * t);
  }
  h.positions[7].y() = 2.0;  // instead of 1.4
  PredictorInput input;
  input.people.push_back(h);
  const PredTrack s =
      LinearPredictor().Predict(input, 1, 0).people[0].samples[0];
  double sx = 0.0, sy = 0.0, my = 0.0;
  for (int t = 0; t < 8; ++t) my += h.positions[t].y() / 8.0;
  for (int t = 0; t < 8; ++t) {
    sx += (t - 3.5) * h.positions[t].x();
    sy += (t - 3.5) * (h.positions[t].y() - my);
  }
  sx /= 42.0;
  sy /= 42.0;
  EXPECT_NEAR(sx, -0.4 / 42.0, 1e-12);
  EXPECT_NEAR(s(0, 0), 0.0 + sx * (8 - 3.5), 1e-12);
  EXPECT_NEAR(s(1, 11), my + sy * (19 - 3.5), 1e-12);
  EXPECT_NEAR(sy, (0.2 * 42.0 + 3.5 * 0.6) / 42.0, 1e-12);
}

TEST(NormalizeHistoryTest, PadsShortHistoriesAtConstantVelocity) {
  const AgentHistory h =
      StraightLine(1, Eigen::Vector2d(1, 1), Eigen::Vector2d(1.0, 0.5), 3);
  double last_stamp = 0.0;
  const ObsTrack track = NormalizeHistory(h, "person 1", &last_stamp);
  EXPECT_NEAR(last_stamp, 10.8, 1e-12);
  // The three given positions end the track; the five before continue the
  // line backwards.
  for (int t = 0; t < 8; ++t) {
    const double tau = (t - 5) * 0.4;
    EXPECT_NEAR(track(0, t), 1.0 + 1.0 * tau, 1e-12) << t;
    EXPECT_NEAR(track(1, t), 1.0 + 0.5 * tau, 1e-12) << t;
  }
}

TEST(NormalizeHistoryTest, RepeatsASinglePositionAndKeepsTheLastEight) {
  const AgentHistory one =
      StraightLine(1, Eigen::Vector2d(3, 4), Eigen::Vector2d(1.0, 0.0), 1);
  const ObsTrack standing = NormalizeHistory(one, "p", nullptr);
  for (int t = 0; t < 8; ++t) {
    EXPECT_EQ(standing.col(t), Eigen::Vector2d(3, 4));
  }
  const AgentHistory long_history =
      StraightLine(1, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 0.0), 12);
  const ObsTrack last8 = NormalizeHistory(long_history, "p", nullptr);
  EXPECT_NEAR(last8(0, 0), 4 * 0.4, 1e-12);
  EXPECT_NEAR(last8(0, 7), 11 * 0.4, 1e-12);
  // A short history still predicts: CV continues the padded line.
  PredictorInput input;
  input.people.push_back(one);
  input.people.push_back(
      StraightLine(2, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 0.0), 2));
  const PredictorOutput out = ConstantVelocityPredictor().Predict(input, 1, 0);
  EXPECT_EQ(out.people[0].samples[0].col(11), Eigen::Vector2d(3, 4));
  EXPECT_NEAR(out.people[1].samples[0](0, 0), 0.8, 1e-12);
}

TEST(NormalizeHistoryTest, RejectsBadHistories) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  AgentHistory h =
      StraightLine(7, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 0.0));
  h.positions[4].y() = nan;
  PredictorInput input;
  input.people.push_back(h);
  const ConstantVelocityPredictor cv;
  EXPECT_THAT(InputErrorMessage([&] { cv.Predict(input, 1, 0); }),
              HasSubstr("person 7: position 4 is NaN"));

  input.people[0] =
      StraightLine(7, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 0.0));
  input.people[0].stamps[2] = nan;
  EXPECT_THAT(InputErrorMessage([&] { cv.Predict(input, 1, 0); }),
              HasSubstr("stamp 2 is NaN"));

  input.people[0] = AgentHistory{};
  input.people[0].id = 9;
  EXPECT_THAT(InputErrorMessage([&] { cv.Predict(input, 1, 0); }),
              HasSubstr("person 9: empty history"));

  input.people[0] =
      StraightLine(7, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 0.0));
  input.people[0].stamps.pop_back();
  EXPECT_THAT(InputErrorMessage([&] { cv.Predict(input, 1, 0); }),
              HasSubstr("8 positions but 7 stamps"));

  // 0.5 s tracks must be resampled first.
  input.people[0] =
      StraightLine(7, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 0.0));
  for (int t = 0; t < 8; ++t) input.people[0].stamps[t] = 0.5 * t;
  EXPECT_THAT(InputErrorMessage([&] { cv.Predict(input, 1, 0); }),
              HasSubstr("0.4 s apart"));

  input.people[0] =
      StraightLine(7, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 0.0));
  input.people.push_back(input.people[0]);
  EXPECT_THAT(InputErrorMessage([&] { cv.Predict(input, 1, 0); }),
              HasSubstr("id 7 is used by another agent"));

  input.people.pop_back();
  EXPECT_THROW(cv.Predict(input, 0, 0), InputError);
}

TEST(ResampleHistoryTest, InterpolatesToThePredictionStep) {
  // A 0.5 s track of x = t (1 m/s) from t = 0 to 3.5 s.
  AgentHistory h;
  h.id = 4;
  for (int i = 0; i < 8; ++i) {
    h.positions.emplace_back(0.5 * i, 2.0);
    h.stamps.push_back(0.5 * i);
  }
  const AgentHistory r = ResampleHistory(h);
  ASSERT_EQ(r.positions.size(), 8u);  // 3.5 - 7 * 0.4 = 0.7 >= 0
  EXPECT_EQ(r.id, 4);
  for (int i = 0; i < 8; ++i) {
    const double t = 3.5 - (7 - i) * 0.4;
    EXPECT_NEAR(r.stamps[i], t, 1e-12);
    EXPECT_NEAR(r.positions[i].x(), t, 1e-12);
    EXPECT_NEAR(r.positions[i].y(), 2.0, 1e-12);
  }
  // A short track gives fewer positions, never invented ones.
  h.positions.resize(3);
  h.stamps.resize(3);
  const AgentHistory s = ResampleHistory(h);
  ASSERT_EQ(s.positions.size(), 3u);  // 1.0, 0.6, 0.2
  EXPECT_NEAR(s.positions[0].x(), 0.2, 1e-12);
  // And the result is accepted by the predictors.
  PredictorInput input;
  input.people.push_back(r);
  EXPECT_NO_THROW(ConstantVelocityPredictor().Predict(input, 1, 0));
}

TEST(OraclePredictorTest, ReturnsTheSuppliedFutures) {
  PredictorInput input;
  input.people.push_back(
      StraightLine(1, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 0.0)));
  input.people.push_back(
      StraightLine(2, Eigen::Vector2d(0, 3), Eigen::Vector2d(0.0, 1.0)));
  input.robot =
      StraightLine(-1, Eigen::Vector2d(5, 5), Eigen::Vector2d(-0.5, 0.0));
  std::vector<Eigen::Vector2d> future;
  for (int t = 0; t < 14; ++t) future.emplace_back(7.0 + t, -1.0);
  OraclePredictor oracle;
  oracle.SetFutures({{1, future}, {2, future}});
  const PredictorOutput out = oracle.Predict(input, 4, 0);
  ASSERT_EQ(out.people.size(), 2u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(out.people[1].samples[k](0, 11), 18.0);
    EXPECT_EQ(out.people[0].samples[k](1, 0), -1.0);
  }
  // The robot has no oracle future: constant velocity.
  ASSERT_TRUE(out.robot.has_value());
  EXPECT_NEAR(out.robot->samples[0](0, 0), 5.0 - 0.2 * 8, 1e-12);

  OraclePredictor::Options strict;
  strict.missing_to_constant_velocity = false;
  OraclePredictor strict_oracle(strict);
  strict_oracle.SetFutures({{1, future}});
  input.robot.reset();
  EXPECT_THAT(InputErrorMessage([&] { strict_oracle.Predict(input, 1, 0); }),
              HasSubstr("no future was set for agent 2"));
  future.resize(5);
  EXPECT_THAT(InputErrorMessage([&] {
                oracle.SetFutures({{3, future}});
              }),
              HasSubstr("agent 3: 5 positions, need 12"));
}

TEST(PredictorFactoryTest, MakesTheBuiltInPredictors) {
  EXPECT_EQ(CreatePredictor("cv")->Name(), "cv");
  EXPECT_EQ(CreatePredictor("linear")->Name(), "linear");
  EXPECT_FALSE(CreatePredictor("cv", 10.0)->IsDeterministic());
  EXPECT_THROW(CreatePredictor("linear", 10.0), InputError);
  EXPECT_THROW(CreatePredictor("/no/such/model.json"), InputError);
}

TEST(MixSeedTest, SpreadsSeeds) {
  EXPECT_NE(MixSeed(0, 0), MixSeed(0, 1));
  EXPECT_NE(MixSeed(0, 1), MixSeed(1, 0));
  EXPECT_EQ(MixSeed(5, 9), MixSeed(5, 9));
}

}  // namespace
}  // namespace mpteb
