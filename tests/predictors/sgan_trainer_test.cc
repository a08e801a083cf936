// A tiny Social GAN training run end to end (a few iterations on a small
// slice of the data; full training is a command a user runs).

#ifdef MPTEB_HAVE_TORCH

#include "predictors/sgan_trainer.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "predictors/evaluation.h"
#include "predictors/social_gan_predictor.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

const std::string kDataRoot = std::string(MPTEB_SOURCE_DIR) + "/data/eth_ucy";

class SganTrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("mpteb_trainer_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    TrajectoryDataset::Options slice;
    slice.max_windows = 12;
    train_ = TrajectoryDataset::LoadDirectory(
        EthUcyDirectory(kDataRoot, "zara1", "train"), slice);
    slice.max_windows = 6;
    val_ = TrajectoryDataset::LoadDirectory(
        EthUcyDirectory(kDataRoot, "zara1", "val"), slice);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Path(const std::string& name) const {
    return (dir_ / name).string();
  }

  SganTrainOptions TinyOptions(const std::string& out) const {
    SganTrainOptions options;
    options.config.batch_size = 4;  // 12 windows: 3 batches per pass
    options.scene = "zara1";
    options.out_path = out;
    options.epochs = 200;
    options.max_iterations = 4;
    options.checkpoint_every = 2;
    options.print_every = 1;
    options.seed = 5;
    options.torch_threads = 1;
    return options;
  }

  std::filesystem::path dir_;
  TrajectoryDataset train_;
  TrajectoryDataset val_;
};

TEST_F(SganTrainerTest, TrainsWritesAndLoadsBack) {
  ASSERT_EQ(train_.num_windows(), 12);
  std::ostringstream log;
  SganTrainOptions options = TinyOptions(Path("tiny.json"));
  options.log = &log;
  const SganTrainResult result = TrainSocialGan(options, train_, val_);
  EXPECT_EQ(result.iterations, 4);
  EXPECT_EQ(result.num_iterations, 12 / 4 * 200);
  ASSERT_EQ(result.history.size(), 2u);  // validated at 2 and 4
  EXPECT_TRUE(std::isfinite(result.last_d_loss));
  EXPECT_TRUE(std::isfinite(result.last_g_l2_loss));
  EXPECT_TRUE(std::isfinite(result.last_g_adv_loss));
  EXPECT_GT(result.last_g_l2_loss, 0.0);
  EXPECT_GT(result.best_val_ade, 0.0);
  EXPECT_TRUE(std::isfinite(result.best_val_ade));
  EXPECT_THAT(log.str(), HasSubstr("iter 4/4"));
  EXPECT_THAT(log.str(), HasSubstr("validation at iter 2: ADE"));

  // The file loads back as a model and as a training state.
  const SganModelFile file = LoadSganModelFile(Path("tiny.json"));
  ASSERT_TRUE(file.training.has_value());
  EXPECT_EQ(file.training->iteration, 4);
  EXPECT_EQ(file.config.dataset_name, "zara1");
  EXPECT_FALSE(file.discriminator.empty());
  EXPECT_EQ(file.training->g_adam.step, 4);
  EXPECT_EQ(file.training->best_iteration, result.best_iteration);
  const SocialGanPredictor predictor(Path("tiny.json"));
  EvaluationOptions eval;
  eval.num_samples = 1;
  const EvaluationResult ade = EvaluateAdeFde(predictor, val_, eval);
  EXPECT_TRUE(std::isfinite(ade.ade));
  EXPECT_GT(ade.ade, 0.0);
}

TEST_F(SganTrainerTest, ResumingContinuesExactly) {
  SganTrainOptions straight = TinyOptions(Path("straight.json"));
  TrainSocialGan(straight, train_, val_);

  SganTrainOptions first = TinyOptions(Path("half.json"));
  first.max_iterations = 2;
  EXPECT_EQ(TrainSocialGan(first, train_, val_).iterations, 2);
  SganTrainOptions second = TinyOptions(Path("resumed.json"));
  second.resume_path = Path("half.json");
  second.max_iterations = 4;
  std::ostringstream log;
  second.log = &log;
  EXPECT_EQ(TrainSocialGan(second, train_, val_).iterations, 4);
  EXPECT_THAT(log.str(), HasSubstr("resuming"));

  const SganModelFile a = LoadSganModelFile(Path("straight.json"));
  const SganModelFile b = LoadSganModelFile(Path("resumed.json"));
  ASSERT_TRUE(a.training.has_value() && b.training.has_value());
  // Iteration 4 crosses into a second pass over the data (3 batches of 4,
  // two per iteration): the batch order is restored too.
  EXPECT_EQ(a.training->epoch, b.training->epoch);
  for (const auto& [name, tensor] : a.training->generator) {
    const TensorData& other = b.training->generator.at(name);
    ASSERT_EQ(tensor.values.size(), other.values.size());
    for (size_t i = 0; i < tensor.values.size(); ++i) {
      ASSERT_NEAR(tensor.values[i], other.values[i], 1e-6) << name << " " << i;
    }
  }
  EXPECT_EQ(a.training->history.size(), b.training->history.size());
  EXPECT_NEAR(a.training->best_val_ade, b.training->best_val_ade, 1e-6);
  // Training changes the weights at all.
  SganTrainOptions zero = TinyOptions(Path("zero.json"));
  zero.max_iterations = 1;
  TrainSocialGan(zero, train_, val_);
  const SganModelFile z = LoadSganModelFile(Path("zero.json"));
  EXPECT_NE(z.training->generator.at("decoder.hidden2pos.weight").values,
            a.training->generator.at("decoder.hidden2pos.weight").values);
}

TEST_F(SganTrainerTest, DecodingOnlyTheSelectedDrawsGivesTheSameTraining) {
  // The default decodes the best_k draws without autograd and only each
  // window's best draw and the last draw with it; autograd through every
  // draw (sgan's way) must give the same losses and weights to rounding.
  SganTrainOptions all = TinyOptions(Path("all.json"));
  all.backward_all_samples = true;
  const SganTrainResult reference = TrainSocialGan(all, train_, val_);
  SganTrainOptions selected = TinyOptions(Path("selected.json"));
  const SganTrainResult result = TrainSocialGan(selected, train_, val_);
  ASSERT_EQ(reference.history.size(), result.history.size());
  for (size_t i = 0; i < result.history.size(); ++i) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(result.history[i][j], reference.history[i][j],
                  1e-5 * (1.0 + std::abs(reference.history[i][j])))
          << "check " << i << " column " << j;
    }
  }
  const SganModelFile a = LoadSganModelFile(Path("all.json"));
  const SganModelFile b = LoadSganModelFile(Path("selected.json"));
  double max_difference = 0.0;
  for (const auto& [name, tensor] : a.training->generator) {
    const TensorData& other = b.training->generator.at(name);
    ASSERT_EQ(tensor.values.size(), other.values.size()) << name;
    for (size_t i = 0; i < tensor.values.size(); ++i) {
      max_difference = std::max(
          max_difference,
          static_cast<double>(std::abs(tensor.values[i] - other.values[i])));
    }
  }
  // Four Adam steps of 1e-4 each move weights by up to 4e-4; the two ways
  // agree far closer than that.
  EXPECT_LT(max_difference, 1e-6);
}

// Every latest weight and Adam moment of two trained files, compared
// bitwise; returns the number of differing values.
int64_t CountDifferences(const SganModelFile& a, const SganModelFile& b) {
  int64_t differences = 0;
  auto compare = [&](const TensorMap& x, const TensorMap& y) {
    for (const auto& [name, tensor] : x) {
      const std::vector<float>& other = y.at(name).values;
      EXPECT_EQ(tensor.values.size(), other.size()) << name;
      for (size_t i = 0; i < std::min(tensor.values.size(), other.size());
           ++i) {
        differences += tensor.values[i] != other[i];
      }
    }
  };
  compare(a.training->generator, b.training->generator);
  compare(a.training->discriminator, b.training->discriminator);
  compare(a.training->g_adam.exp_avg, b.training->g_adam.exp_avg);
  compare(a.training->d_adam.exp_avg, b.training->d_adam.exp_avg);
  compare(a.training->d_adam.exp_avg_sq, b.training->d_adam.exp_avg_sq);
  return differences;
}

TEST_F(SganTrainerTest, SkippingZeroGradientsGivesTheSameWeights) {
  // Two iterations with a live discriminator (so that its Adam moments are
  // not zero), then the discriminator is killed (a last bias of -1e3: every
  // score is ReLU(negative) = 0) and training resumes with and without
  // skipping the backward passes whose gradients are all zero.
  SganTrainOptions first = TinyOptions(Path("alive.json"));
  first.max_iterations = 2;
  const SganTrainResult alive = TrainSocialGan(first, train_, val_);
  ASSERT_EQ(alive.zero_gradient_d_steps, 0)
      << "the discriminator must start alive";
  SganModelFile file = LoadSganModelFile(Path("alive.json"));
  file.training->discriminator.at("real_classifier.2.bias").values[0] = -1e3f;
  SaveSganModelFile(file, Path("dead.json"));

  SganTrainOptions full = TinyOptions(Path("full.json"));
  full.resume_path = Path("dead.json");
  full.max_iterations = 5;
  full.always_backward = true;
  const SganTrainResult reference = TrainSocialGan(full, train_, val_);
  EXPECT_EQ(reference.zero_gradient_d_steps, 0);
  EXPECT_EQ(reference.zero_gradient_g_steps, 0);
  SganTrainOptions skip = TinyOptions(Path("skip.json"));
  skip.resume_path = Path("dead.json");
  skip.max_iterations = 5;
  const SganTrainResult result = TrainSocialGan(skip, train_, val_);
  // Three iterations; a pass of 3 batches ends with a discriminator step
  // alone (sgan's loop), so there are more discriminator steps.
  EXPECT_GE(result.zero_gradient_d_steps, 3);
  EXPECT_EQ(result.zero_gradient_g_steps, 3);
  EXPECT_EQ(result.history, reference.history);
  const SganModelFile a = LoadSganModelFile(Path("full.json"));
  const SganModelFile b = LoadSganModelFile(Path("skip.json"));
  EXPECT_EQ(CountDifferences(a, b), 0);
  // The dead discriminator still moves: Adam steps it with zero gradients.
  EXPECT_GT(CountDifferences(file, b), 0);
  EXPECT_NE(file.training->discriminator.at("real_classifier.0.weight").values,
            b.training->discriminator.at("real_classifier.0.weight").values);
}

TEST_F(SganTrainerTest, RejectsBadRuns) {
  SganTrainOptions options = TinyOptions(Path("bad.json"));
  options.config.batch_size = 64;  // 12 windows: one batch only
  EXPECT_THROW(TrainSocialGan(options, train_, val_), InputError);
  options = TinyOptions(Path("bad.json"));
  options.resume_path = std::string(MPTEB_SOURCE_DIR) +
                        "/models/sgan_official/sgan-20v-20_zara1_12_model.json";
  try {
    TrainSocialGan(options, train_, val_);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'training': missing"));
  }
}

}  // namespace
}  // namespace mpteb

#endif  // MPTEB_HAVE_TORCH
