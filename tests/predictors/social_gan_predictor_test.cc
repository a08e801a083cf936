// Social GAN port against the original implementation's own outputs.

#ifdef MPTEB_HAVE_TORCH

#include "predictors/social_gan_predictor.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "gtest/gtest.h"
#include "predictors/evaluation.h"
#include "predictors/json_reader.h"
#include "predictors/trajectory_dataset.h"

namespace mpteb {
namespace {

const std::string kSourceDir = MPTEB_SOURCE_DIR;

std::string ModelPath(const std::string& name) {
  return kSourceDir + "/models/sgan_official/" + name + ".json";
}

std::vector<float> Floats(const JsonValue& fixture, const std::string& key,
                          std::vector<int>* shape) {
  std::vector<double> values;
  std::vector<int> local_shape;
  FlattenJsonNumbers(*fixture.Find(key), "golden_forward.json", key,
                     shape != nullptr ? shape : &local_shape, &values);
  return std::vector<float>(values.begin(), values.end());
}

class GoldenForwardTest : public ::testing::TestWithParam<std::string> {
 protected:
  static const JsonValue& Golden() {
    static const JsonValue golden = LoadJsonFile(
        kSourceDir + "/tests/predictors/fixtures/golden_forward.json");
    return golden;
  }
};

// Runs the fixture's inputs and noise through the port and compares with
// the original's pred_traj_fake_rel and pred_traj_fake.
void CheckGolden(const JsonValue& fixture, const SocialGanPredictor& predictor,
                 bool reference) {
  std::vector<int> obs_shape;
  const std::vector<float> obs = Floats(fixture, "obs_traj", &obs_shape);
  const std::vector<float> obs_rel = Floats(fixture, "obs_traj_rel", nullptr);
  const std::vector<float> noise = Floats(fixture, "user_noise", nullptr);
  std::vector<int> out_shape;
  const std::vector<float> expected_rel =
      Floats(fixture, "pred_traj_fake_rel", &out_shape);
  const std::vector<float> expected_abs =
      Floats(fixture, "pred_traj_fake", nullptr);
  std::vector<int> sse_shape;
  const std::vector<float> sse = Floats(fixture, "seq_start_end", &sse_shape);
  std::vector<std::pair<int, int>> seq_start_end;
  for (size_t i = 0; i + 1 < sse.size(); i += 2) {
    seq_start_end.emplace_back(static_cast<int>(sse[i]),
                               static_cast<int>(sse[i + 1]));
  }
  ASSERT_EQ(obs_shape.size(), 3u);
  const int n = obs_shape[1];
  ASSERT_EQ(out_shape, (std::vector<int>{12, n, 2}));
  ASSERT_EQ(seq_start_end.back().second, n);

  const std::vector<float> rel =
      predictor.ForwardWithNoise(obs, obs_rel, seq_start_end, noise, reference);
  ASSERT_EQ(rel.size(), expected_rel.size());
  double max_rel_error = 0.0;
  double max_abs_error = 0.0;
  double max_displacement = 0.0;
  for (int p = 0; p < n; ++p) {
    double x = obs[(7 * n + p) * 2 + 0];
    double y = obs[(7 * n + p) * 2 + 1];
    for (int t = 0; t < 12; ++t) {
      const int i = (t * n + p) * 2;
      max_rel_error =
          std::max({max_rel_error, double{std::abs(rel[i] - expected_rel[i])},
                    double{std::abs(rel[i + 1] - expected_rel[i + 1])}});
      x += rel[i];
      y += rel[i + 1];
      max_abs_error =
          std::max(max_abs_error,
                   std::hypot(x - expected_abs[i], y - expected_abs[i + 1]));
      max_displacement = std::max(
          max_displacement,
          std::hypot(double{expected_rel[i]}, double{expected_rel[i + 1]}));
    }
  }
  EXPECT_LT(max_rel_error, 1e-4);
  EXPECT_LT(max_abs_error, 1e-4);
  // The fixture is not trivial: people move by centimetres per step.
  EXPECT_GT(max_displacement, 0.05);
}

TEST_P(GoldenForwardTest, FastPathMatchesOriginal) {
  const JsonValue* fixture = Golden().Find(GetParam());
  ASSERT_NE(fixture, nullptr);
  const SocialGanPredictor predictor(ModelPath(GetParam()));
  CheckGolden(*fixture, predictor, /*reference=*/false);
}

TEST_P(GoldenForwardTest, ReferencePathMatchesOriginal) {
  const JsonValue* fixture = Golden().Find(GetParam());
  ASSERT_NE(fixture, nullptr);
  const SocialGanPredictor predictor(ModelPath(GetParam()));
  CheckGolden(*fixture, predictor, /*reference=*/true);
}

INSTANTIATE_TEST_SUITE_P(AllFixtureModels, GoldenForwardTest,
                         ::testing::Values("sgan-20vp-20_zara1_12_model",
                                           "sgan-20v-20_zara1_12_model",
                                           "sgan-20vp-20_hotel_12_model"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

// Per-person noise ("ped") equal to each person's window noise gives the
// global-noise result.
TEST(SocialGanPredictorTest, PerPersonNoiseMatchesGlobalWhenEqual) {
  const std::string name = "sgan-20vp-20_zara1_12_model";
  const JsonValue golden = LoadJsonFile(
      kSourceDir + "/tests/predictors/fixtures/golden_forward.json");
  const JsonValue& fixture = *golden.Find(name);
  SganModelFile model = LoadSganModelFile(ModelPath(name));
  model.config.noise_mix_type = "ped";
  const SocialGanPredictor per_person(model, "ped", {});
  const std::vector<float> obs = Floats(fixture, "obs_traj", nullptr);
  const std::vector<float> obs_rel = Floats(fixture, "obs_traj_rel", nullptr);
  const std::vector<float> noise = Floats(fixture, "user_noise", nullptr);
  const std::vector<float> expected =
      Floats(fixture, "pred_traj_fake_rel", nullptr);
  const std::vector<float> sse = Floats(fixture, "seq_start_end", nullptr);
  std::vector<std::pair<int, int>> seq_start_end;
  std::vector<float> person_noise;
  for (size_t w = 0; 2 * w + 1 < sse.size(); ++w) {
    seq_start_end.emplace_back(static_cast<int>(sse[2 * w]),
                               static_cast<int>(sse[2 * w + 1]));
    for (int p = seq_start_end.back().first; p < seq_start_end.back().second;
         ++p) {
      person_noise.insert(person_noise.end(), noise.begin() + 8 * w,
                          noise.begin() + 8 * (w + 1));
    }
  }
  for (bool reference : {false, true}) {
    const std::vector<float> rel = per_person.ForwardWithNoise(
        obs, obs_rel, seq_start_end, person_noise, reference);
    ASSERT_EQ(rel.size(), expected.size());
    for (size_t i = 0; i < rel.size(); ++i) {
      ASSERT_NEAR(rel[i], expected[i], 1e-4) << i;
    }
  }
  // Different noise per person changes the prediction.
  person_noise[0] += 1.0f;
  const std::vector<float> changed =
      per_person.ForwardWithNoise(obs, obs_rel, seq_start_end, person_noise);
  EXPECT_GT(
      std::abs(changed[0] - expected[0]) + std::abs(changed[1] - expected[1]),
      1e-4);
}

PredictorInput WalkingPeople() {
  PredictorInput input;
  for (int id = 0; id < 4; ++id) {
    AgentHistory person;
    person.id = 10 + id;
    for (int t = 0; t < 8; ++t) {
      person.positions.emplace_back(0.5 * t * 0.4 * (id % 2 == 0 ? 1 : -1),
                                    1.5 * id);
      person.stamps.push_back(100.0 + 0.4 * t);
    }
    input.people.push_back(person);
  }
  return input;
}

TEST(SocialGanPredictorTest, SamplesAreSeededAndDiffer) {
  const SocialGanPredictor predictor(ModelPath("sgan-20vp-20_zara1_12_model"));
  const PredictorInput input = WalkingPeople();
  const PredictorOutput a = predictor.Predict(input, 20, 7);
  const PredictorOutput b = predictor.Predict(input, 20, 7);
  const PredictorOutput c = predictor.Predict(input, 20, 8);
  ASSERT_EQ(a.people.size(), 4u);
  ASSERT_EQ(a.people[0].samples.size(), 20u);
  EXPECT_EQ(a.people[2].id, 12);
  EXPECT_NEAR(a.people[0].stamps[0], 100.0 + 0.4 * 8, 1e-9);
  EXPECT_NEAR(a.people[0].stamps[11], 100.0 + 0.4 * 19, 1e-9);
  EXPECT_TRUE(a.people[1].samples[3].isApprox(b.people[1].samples[3], 0.0));
  EXPECT_GT((a.people[1].samples[3] - c.people[1].samples[3]).norm(), 1e-3);
  EXPECT_GT((a.people[1].samples[0] - a.people[1].samples[1]).norm(), 1e-3);
  // Person 10 walks along +x at 0.5 m/s; the samples continue roughly so.
  double mean_end_x = 0.0;
  for (const PredTrack& sample : a.people[0].samples) {
    mean_end_x += sample(0, 11) / 20.0;
  }
  EXPECT_GT(mean_end_x, a.people[0].samples[0](0, 0));
}

TEST(SocialGanPredictorTest, PredictsTheRobotAsAnAgent) {
  const SocialGanPredictor predictor(ModelPath("sgan-20v-20_zara1_12_model"));
  PredictorInput input = WalkingPeople();
  AgentHistory robot;
  robot.id = -1;
  for (int t = 0; t < 3; ++t) {  // a short history is padded
    robot.positions.emplace_back(2.0, 0.3 * t);
    robot.stamps.push_back(101.6 + 0.4 * t);
  }
  input.robot = robot;
  const PredictorOutput out = predictor.Predict(input, 5, 1);
  ASSERT_TRUE(out.robot.has_value());
  EXPECT_EQ(out.robot->id, -1);
  EXPECT_EQ(out.robot->samples.size(), 5u);
  EXPECT_EQ(out.people.size(), 4u);
  EXPECT_TRUE(out.robot->samples[0].allFinite());
}

// Episodes run in parallel (`mpteb experiment --jobs`), each with its own
// predictor: the futures must not depend on what the other threads do.
TEST(SocialGanPredictorTest, ConcurrentPredictorsGiveTheSameFutures) {
  const PredictorInput input = WalkingPeople();
  constexpr int kCalls = 300;
  std::vector<PredictorOutput> expected;
  {
    const SocialGanPredictor predictor(
        ModelPath("sgan-20vp-20_zara1_12_model"));
    for (int call = 0; call < kCalls; ++call) {
      expected.push_back(predictor.Predict(input, 20, call));
    }
  }
  std::vector<int> mismatches(2, 0);
  std::vector<double> max_difference(2, 0.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      const SocialGanPredictor predictor(
          ModelPath("sgan-20vp-20_zara1_12_model"));
      for (int call = 0; call < kCalls; ++call) {
        const PredictorOutput out = predictor.Predict(input, 20, call);
        for (size_t a = 0; a < out.people.size(); ++a) {
          for (size_t k = 0; k < out.people[a].samples.size(); ++k) {
            if (out.people[a].samples[k] !=
                expected[call].people[a].samples[k]) {
              ++mismatches[t];
              max_difference[t] = std::max(max_difference[t],
                                           (out.people[a].samples[k] -
                                            expected[call].people[a].samples[k])
                                               .cwiseAbs()
                                               .maxCoeff());
            }
          }
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(mismatches[0], 0)
      << "largest difference " << max_difference[0] << " m";
  EXPECT_EQ(mismatches[1], 0)
      << "largest difference " << max_difference[1] << " m";
}

// A predictor built while another predicts: building one folds the weights
// with BLAS products (FastGenerator), which must not run beside the other's
// inference (serial OpenBLAS).  Both the running predictor's futures and
// the new predictors' must be the single-threaded ones.  (Added after one
// non-finite robot prediction in one `mpteb table --jobs 2` episode, not
// reproduced since; this test passed 30 times before the constructor took
// the lock too, so it does not show that event's cause.)
TEST(SocialGanPredictorTest,
     BuildingAPredictorBesideAPredictingOneChangesNothing) {
  const PredictorInput input = WalkingPeople();
  const SganModelFile model =
      LoadSganModelFile(ModelPath("sgan-20vp-20_zara1_12_model"));
  constexpr int kCalls = 400;
  constexpr int kBuilds = 150;
  std::vector<PredictorOutput> expected;
  {
    const SocialGanPredictor predictor(model, "zara1", {});
    for (int call = 0; call < kCalls; ++call) {
      expected.push_back(predictor.Predict(input, 20, call));
    }
  }
  auto differs = [&](const PredictorOutput& out, int call) {
    for (size_t a = 0; a < out.people.size(); ++a) {
      for (size_t k = 0; k < out.people[a].samples.size(); ++k) {
        if (out.people[a].samples[k] != expected[call].people[a].samples[k]) {
          return true;
        }
      }
    }
    return false;
  };
  int running_mismatches = 0;
  int built_mismatches = 0;
  std::thread running([&] {
    const SocialGanPredictor predictor(model, "zara1", {});
    for (int call = 0; call < kCalls; ++call) {
      running_mismatches += differs(predictor.Predict(input, 20, call), call);
    }
  });
  std::thread building([&] {
    for (int b = 0; b < kBuilds; ++b) {
      const SocialGanPredictor predictor(model, "zara1", {});
      built_mismatches += differs(predictor.Predict(input, 20, b), b);
    }
  });
  running.join();
  building.join();
  EXPECT_EQ(running_mismatches, 0) << "of " << kCalls << " calls";
  EXPECT_EQ(built_mismatches, 0) << "of " << kBuilds << " new predictors";
}

// The five leave-one-out SGAN-20VP-20 models trained by this project
// (models/sgan/) load as generators, and hotel's gives the test figures of
// models/sgan/README.md (the smallest of the scenes that are not eth;
// ~1.5 s).
TEST(TrainedModelsTest, LoadAndHotelGivesItsReadmeFigures) {
  for (const std::string scene : {"eth", "hotel", "univ", "zara1", "zara2"}) {
    const SocialGanPredictor predictor(kSourceDir + "/models/sgan/" + scene +
                                       "_12.json");
    EXPECT_EQ(predictor.Name(), scene + "_12");
  }
  const SocialGanPredictor hotel(kSourceDir + "/models/sgan/hotel_12.json");
  const TrajectoryDataset dataset =
      TrajectoryDataset::LoadDirectory(kSourceDir + "/data/eth_ucy/hotel/test");
  const EvaluationResult result = EvaluateAdeFde(hotel, dataset, {});
  EXPECT_EQ(result.num_persons, 1053);
  EXPECT_NEAR(result.ade, 0.582, 0.0005);
  EXPECT_NEAR(result.fde, 1.175, 0.0005);
}

}  // namespace
}  // namespace mpteb

#endif  // MPTEB_HAVE_TORCH
