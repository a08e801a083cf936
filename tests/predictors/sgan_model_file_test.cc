#include "predictors/sgan_model_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

const std::string kModels =
    std::string(MPTEB_SOURCE_DIR) + "/models/sgan_official/";

class SganModelFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("mpteb_model_file_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const {
    return (dir_ / name).string();
  }
  static std::string Read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  }
  // The message of the InputError that loading `path` throws.
  static std::string LoadError(const std::string& path) {
    try {
      LoadSganModelFile(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  }

  std::filesystem::path dir_;
};

TEST_F(SganModelFileTest, ReadsTheReleasedFiles) {
  const SganModelFile p =
      LoadSganModelFile(kModels + "sgan-20vp-20_zara1_12_model.json");
  EXPECT_EQ(p.config.pooling_type, "pool_net");
  EXPECT_EQ(p.config.noise_dim, 8);
  EXPECT_EQ(p.config.noise_mix_type, "global");
  EXPECT_EQ(p.config.dataset_name, "zara1");
  EXPECT_EQ(p.generator.size(), 24u);
  EXPECT_TRUE(p.discriminator.empty());
  EXPECT_FALSE(p.training.has_value());
  // The first value of the file, read exactly.
  EXPECT_EQ(p.generator.at("encoder.encoder.weight_ih_l0").values[0],
            static_cast<float>(-0.08480965346097946));
  EXPECT_EQ(p.generator.at("pool_net.mlp_pre_pool.0.weight").shape,
            (std::vector<int>{512, 48}));

  const SganModelFile v =
      LoadSganModelFile(kModels + "sgan-20v-20_eth_12_model.json");
  EXPECT_EQ(v.config.pooling_type, "none");
  EXPECT_EQ(v.generator.size(), 18u);
  EXPECT_EQ(v.generator.at("mlp_decoder_context.0.weight").shape,
            (std::vector<int>{64, 32}));
}

// A released model with a discriminator and a training state, as the
// trainer writes them (random discriminator and optimiser values).
SganModelFile TrainedLikeModel(const SganTrainingState& base) {
  SganModelFile model =
      LoadSganModelFile(kModels + "sgan-20v-20_hotel_12_model.json");
  SganTrainingState state = base;
  state.generator = model.generator;
  std::mt19937 rng(3);
  for (const auto& [name, shape] : DiscriminatorShapes(model.config)) {
    TensorData t;
    t.shape = shape;
    for (int64_t i = 0; i < t.size(); ++i) {
      t.values.push_back(std::uniform_real_distribution<float>(-1, 1)(rng));
    }
    state.discriminator[name] = t;
  }
  state.g_adam.exp_avg = model.generator;
  state.g_adam.exp_avg_sq = model.generator;
  state.d_adam.exp_avg = state.discriminator;
  state.d_adam.exp_avg_sq = state.discriminator;
  model.discriminator = state.discriminator;
  model.training = state;
  return model;
}

TEST_F(SganModelFileTest, RoundTripsExactly) {
  SganTrainingState state;
  state.scene = "hotel";
  state.seed = 18446744073709551615ULL;  // survives as a string
  state.iteration = 12;
  state.best_iteration = 10;
  state.best_val_ade = 0.5;
  state.g_adam.step = 12;
  state.history.push_back({10, 1.0, 2.0, 3.0, 0.5, 1.25});
  const SganModelFile model = TrainedLikeModel(state);
  SaveSganModelFile(model, Path("round.json"));
  const SganModelFile back = LoadSganModelFile(Path("round.json"));
  EXPECT_EQ(back.generator.at("decoder.hidden2pos.weight").values,
            model.generator.at("decoder.hidden2pos.weight").values);
  EXPECT_EQ(back.discriminator.at("pool_net.mlp_pre_pool.0.weight").values,
            model.discriminator.at("pool_net.mlp_pre_pool.0.weight").values);
  ASSERT_TRUE(back.training.has_value());
  EXPECT_EQ(back.training->seed, state.seed);
  EXPECT_EQ(back.training->iteration, 12);
  EXPECT_EQ(back.training->g_adam.step, 12);
  EXPECT_EQ(back.training->history, state.history);
  EXPECT_EQ(back.config.pooling_type, "none");
  EXPECT_EQ(back.config.dataset_name, model.config.dataset_name);
  EXPECT_FALSE(std::filesystem::exists(Path("round.json.tmp")));
}

TEST_F(SganModelFileTest, ExportKeepsOnlyTheGenerator) {
  SganTrainingState state;
  state.scene = "hotel";
  state.iteration = 30;
  state.best_iteration = 20;
  SganModelFile model = TrainedLikeModel(state);
  // The latest weights differ from the best ones ("tensors"): the export
  // must take the best.
  model.training->generator.at("decoder.hidden2pos.bias").values[0] += 1.0f;
  SaveSganModelFile(model, Path("trained.json"));
  const SganModelFile read =
      ExportSganGenerator(Path("trained.json"), Path("generator.json"));
  EXPECT_EQ(read.training->best_iteration, 20);
  const SganModelFile exported = LoadSganModelFile(Path("generator.json"));
  EXPECT_TRUE(exported.discriminator.empty());
  EXPECT_FALSE(exported.training.has_value());
  ASSERT_EQ(exported.generator.size(), model.generator.size());
  for (const auto& [name, tensor] : model.generator) {
    EXPECT_EQ(exported.generator.at(name).shape, tensor.shape) << name;
    EXPECT_EQ(exported.generator.at(name).values, tensor.values) << name;
  }
  EXPECT_EQ(exported.config.pooling_type, model.config.pooling_type);
  EXPECT_EQ(exported.config.noise_mix_type, model.config.noise_mix_type);
  EXPECT_LT(std::filesystem::file_size(Path("generator.json")),
            std::filesystem::file_size(Path("trained.json")) / 3);
  // Exporting onto the input is refused, and leaves the input intact.
  EXPECT_THROW(
      ExportSganGenerator(Path("trained.json"), Path("./trained.json")),
      InputError);
  EXPECT_TRUE(LoadSganModelFile(Path("trained.json")).training.has_value());
}

TEST_F(SganModelFileTest, NamesAWronglyShapedTensor) {
  SganModelFile model =
      LoadSganModelFile(kModels + "sgan-20vp-20_zara1_12_model.json");
  TensorData& t = model.generator.at("mlp_decoder_context.0.weight");
  t.shape = {64, 32};  // a no-pooling context MLP in a pooling model
  t.values.resize(64 * 32);
  SaveSganModelFile(model, Path("shape.json"));
  const std::string error = LoadError(Path("shape.json"));
  EXPECT_THAT(error, HasSubstr("shape.json"));
  EXPECT_THAT(error, HasSubstr("tensor 'mlp_decoder_context.0.weight' has "
                               "shape [64, 32], expected [64, 40]"));
}

TEST_F(SganModelFileTest, NamesAMissingTensor) {
  SganModelFile model =
      LoadSganModelFile(kModels + "sgan-20v-20_zara1_12_model.json");
  model.generator.erase("decoder.decoder.bias_hh_l0");
  SaveSganModelFile(model, Path("missing.json"));
  const std::string error = LoadError(Path("missing.json"));
  EXPECT_THAT(error, HasSubstr("missing.json"));
  EXPECT_THAT(error, HasSubstr("missing tensor 'decoder.decoder.bias_hh_l0'"));
}

TEST_F(SganModelFileTest, NamesTheTensorWhereAFileIsTruncated) {
  const std::string text = Read(kModels + "sgan-20v-20_zara1_12_model.json");
  // Cut in the middle of the data of some tensor.
  const size_t at = text.find("\"decoder.spatial_embedding.weight\"");
  ASSERT_NE(at, std::string::npos);
  std::ofstream(Path("cut.json"), std::ios::binary) << text.substr(0, at + 80);
  const std::string error = LoadError(Path("cut.json"));
  EXPECT_THAT(error, HasSubstr("cut.json"));
  EXPECT_THAT(error, HasSubstr("tensors.decoder.spatial_embedding.weight"));
  EXPECT_THAT(error, HasSubstr("truncated"));
}

TEST_F(SganModelFileTest, NamesAShortDataArray) {
  std::string text = Read(kModels + "sgan-20v-20_zara1_12_model.json");
  // Drop the first value of hidden2pos.bias ([2] -> 1 value).
  const size_t at = text.find("\"decoder.hidden2pos.bias\"");
  ASSERT_NE(at, std::string::npos);
  const size_t data = text.find("\"data\": [", at) + 9;
  const size_t comma = text.find(", ", data);
  text.erase(data, comma + 2 - data);
  std::ofstream(Path("short.json"), std::ios::binary) << text;
  const std::string error = LoadError(Path("short.json"));
  EXPECT_THAT(error, HasSubstr("short.json"));
  EXPECT_THAT(error, HasSubstr("tensor 'decoder.hidden2pos.bias': 1 values"));
}

TEST_F(SganModelFileTest, RejectsUnsupportedArguments) {
  std::string text = Read(kModels + "sgan-20v-20_zara1_12_model.json");
  const std::string key = "\"pool_every_timestep\": false";
  const size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "\"pool_every_timestep\": true");
  std::ofstream(Path("args.json"), std::ios::binary) << text;
  EXPECT_THAT(LoadError(Path("args.json")),
              HasSubstr("key 'args.pool_every_timestep': only false"));
  EXPECT_THAT(LoadError(Path("nothing.json")), HasSubstr("cannot open"));
  std::ofstream(Path("empty.json")) << "{\"tensors\": {}}";
  EXPECT_THAT(LoadError(Path("empty.json")), HasSubstr("key 'args': missing"));
}

}  // namespace
}  // namespace mpteb
