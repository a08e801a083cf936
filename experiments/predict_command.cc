// `mpteb predict eval`, `mpteb predict train` and `mpteb predict export`:
// the motion predictors on the ETH/UCY benchmark (see predictors/README.md).

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "experiments/command.h"
#include "framework/input_error.h"
#include "predictors/evaluation.h"
#include "predictors/json_reader.h"
#include "predictors/predictor_factory.h"
#include "predictors/sgan_model_file.h"
#include "predictors/sgan_trainer.h"
#include "predictors/trajectory_dataset.h"

namespace mpteb {
namespace {

struct EvalCommandOptions {
  std::string model;
  std::string scene;
  std::string split = "test";
  std::string data_root;
  int samples = 20;
  uint64_t seed = 0;
  double heading_noise_deg = 0.0;
  int threads = 0;
  bool json = false;
};

struct TrainCommandOptions {
  std::string scene;
  std::string out;
  std::string resume;
  std::string data_root;
  std::string pooling = "pool_net";
  int epochs = 200;
  int64_t max_iterations = -1;
  uint64_t seed = 0;
  int checkpoint_every = 300;
  int print_every = 100;
  int batch_size = 64;
  int best_k = 20;
  int max_train_windows = -1;
  int max_val_windows = -1;
  int threads = 1;
  double fake_target_max = 0.0;
  bool backward_all_samples = false;
  bool always_backward = false;
};

struct ExportCommandOptions {
  std::string model;
  std::string out;
};

std::string DataRoot(const std::string& option) {
  return option.empty() ? DefaultEthUcyRoot() : option;
}

int RunEval(const EvalCommandOptions& options) {
  const std::string directory = EthUcyDirectory(DataRoot(options.data_root),
                                                options.scene, options.split);
  const std::unique_ptr<Predictor> predictor =
      CreatePredictor(options.model, options.heading_noise_deg);
  const TrajectoryDataset dataset = TrajectoryDataset::LoadDirectory(directory);
  EvaluationOptions eval_options;
  eval_options.num_samples = options.samples;
  eval_options.seed = options.seed;
  eval_options.num_threads = options.threads;
  const EvaluationResult result =
      EvaluateAdeFde(*predictor, dataset, eval_options);
  std::printf(
      "model %s, scene %s (%s): %d windows, %d persons, %d samples, "
      "seed %llu, %.2f s\n",
      predictor->Name().c_str(), options.scene.c_str(), options.split.c_str(),
      result.num_windows, result.num_persons, result.num_samples,
      static_cast<unsigned long long>(options.seed), result.seconds);
  if (options.json) {
    std::string line = "{\"model\": ";
    AppendJsonString(predictor->Name(), &line);
    line += ", \"scene\": ";
    AppendJsonString(options.scene, &line);
    line += ", \"split\": ";
    AppendJsonString(options.split, &line);
    char numbers[512];
    std::snprintf(numbers, sizeof(numbers),
                  ", \"samples\": %d, \"seed\": %llu, \"windows\": %d, "
                  "\"persons\": %d, \"ade\": %.6f, \"fde\": %.6f, "
                  "\"seconds\": %.3f}",
                  result.num_samples,
                  static_cast<unsigned long long>(options.seed),
                  result.num_windows, result.num_persons, result.ade,
                  result.fde, result.seconds);
    line += numbers;
    std::printf("%s\n", line.c_str());
  }
  std::printf("ADE %.3f FDE %.3f\n", result.ade, result.fde);
  return 0;
}

int RunTrain(const TrainCommandOptions& options) {
  if (!HaveSocialGan()) {
    throw InputError(
        "predict train: this build has no libtorch (MPTEB_WITH_TORCH=OFF)");
  }
  const std::string root = DataRoot(options.data_root);
  TrajectoryDataset::Options train_load;
  train_load.max_windows = options.max_train_windows;
  TrajectoryDataset::Options val_load;
  val_load.max_windows = options.max_val_windows;
  const TrajectoryDataset train = TrajectoryDataset::LoadDirectory(
      EthUcyDirectory(root, options.scene, "train"), train_load);
  const TrajectoryDataset val = TrajectoryDataset::LoadDirectory(
      EthUcyDirectory(root, options.scene, "val"), val_load);
  SganTrainOptions train_options;
  train_options.config.pooling_type = options.pooling;
  train_options.config.batch_size = options.batch_size;
  train_options.config.best_k = options.best_k;
  train_options.config.num_epochs = options.epochs;
  train_options.config.checkpoint_every = options.checkpoint_every;
  train_options.scene = options.scene;
  train_options.out_path = options.out;
  train_options.resume_path = options.resume;
  train_options.epochs = options.epochs;
  train_options.max_iterations = options.max_iterations;
  train_options.seed = options.seed;
  train_options.checkpoint_every = options.checkpoint_every;
  train_options.print_every = options.print_every;
  train_options.fake_target_max = options.fake_target_max;
  train_options.backward_all_samples = options.backward_all_samples;
  train_options.always_backward = options.always_backward;
  train_options.torch_threads = options.threads;
  train_options.log = &std::cout;
  const SganTrainResult result = TrainSocialGan(train_options, train, val);
  std::printf(
      "trained %lld of %lld iterations in %.1f s; best validation "
      "ADE %.4f at iteration %lld; model file %s\n",
      static_cast<long long>(result.iterations),
      static_cast<long long>(result.num_iterations), result.seconds,
      result.best_val_ade, static_cast<long long>(result.best_iteration),
      options.out.c_str());
  std::printf(
      "discriminator scores all 0 (backward skipped): %lld discriminator "
      "steps, %lld generator steps\n",
      static_cast<long long>(result.zero_gradient_d_steps),
      static_cast<long long>(result.zero_gradient_g_steps));
  return 0;
}

int RunExport(const ExportCommandOptions& options) {
  const SganModelFile model = ExportSganGenerator(options.model, options.out);
  int64_t values = 0;
  for (const auto& entry : model.generator) values += entry.second.size();
  std::printf(
      "wrote %s: the generator of %s (%zu tensors, %lld values, "
      "pooling %s)\n",
      options.out.c_str(), options.model.c_str(), model.generator.size(),
      static_cast<long long>(values), model.config.pooling_type.c_str());
  if (model.training.has_value()) {
    const SganTrainingState& t = *model.training;
    std::printf(
        "trained on %s: best validation ADE %.4f at iteration %lld (trained "
        "%lld of %lld iterations)\n",
        t.scene.c_str(), t.best_val_ade,
        static_cast<long long>(t.best_iteration),
        static_cast<long long>(t.iteration),
        static_cast<long long>(t.num_iterations));
  }
  return 0;
}

}  // namespace

void AddPredictCommand(CLI::App& app, CommandAction* selected) {
  CLI::App* predict = app.add_subcommand(
      "predict", "Evaluate or train human motion predictors (ETH/UCY)");
  predict->require_subcommand(1);

  auto eval = std::make_shared<EvalCommandOptions>();
  CLI::App* eval_cmd = predict->add_subcommand(
      "eval",
      "Best-of-K ADE/FDE on an ETH/UCY split by Social GAN's rule; the last "
      "line printed is 'ADE <m> FDE <m>'");
  eval_cmd
      ->add_option("--model", eval->model,
                   "cv, linear, or a Social GAN model file (.json)")
      ->required();
  eval_cmd
      ->add_option("--scene", eval->scene, "eth, hotel, univ, zara1 or zara2")
      ->required();
  eval_cmd->add_option("--split", eval->split, "train, val or test")
      ->capture_default_str();
  eval_cmd->add_option("--data", eval->data_root,
                       "ETH/UCY root holding <scene>/<split>/ (default: the "
                       "source tree's data/eth_ucy)");
  eval_cmd->add_option("--samples", eval->samples, "samples per person (K)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  eval_cmd->add_option("--seed", eval->seed, "random seed")
      ->capture_default_str();
  eval_cmd
      ->add_option("--heading-noise", eval->heading_noise_deg,
                   "cv only: heading noise standard deviation, degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  eval_cmd
      ->add_option("--threads", eval->threads,
                   "worker threads over windows (0: all cores)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  eval_cmd->add_flag(
      "--json", eval->json,
      "also print the result as one JSON object (the line before the last)");
  eval_cmd->callback(
      [eval, selected] { *selected = [eval] { return RunEval(*eval); }; });

  auto train = std::make_shared<TrainCommandOptions>();
  CLI::App* train_cmd = predict->add_subcommand(
      "train",
      "Train Social GAN on <scene>/train, select on <scene>/val (as sgan's "
      "train.py)");
  train_cmd
      ->add_option("--scene", train->scene,
                   "leave-one-out scene: eth, hotel, univ, zara1 or zara2")
      ->required();
  train_cmd->add_option("--out", train->out, "model file to write (.json)")
      ->required();
  train_cmd->add_option("--resume", train->resume,
                        "continue the training saved in this model file");
  train_cmd->add_option("--data", train->data_root,
                        "ETH/UCY root (default: the source tree's)");
  train_cmd
      ->add_option("--epochs", train->epochs,
                   "sgan epochs: iterations = windows / batch * epochs")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  train_cmd
      ->add_option("--max-iterations", train->max_iterations,
                   "stop after this many iterations in total (-1: none)")
      ->check(CLI::Range(int64_t{-1}, int64_t{1} << 40));
  train_cmd->add_option("--seed", train->seed, "random seed")
      ->capture_default_str();
  train_cmd
      ->add_option("--pooling", train->pooling,
                   "pool_net (SGAN-20VP-20) or none (SGAN-20V-20)")
      ->check(CLI::IsMember({"pool_net", "none"}))
      ->capture_default_str();
  train_cmd
      ->add_option("--checkpoint-every", train->checkpoint_every,
                   "validate and write the file every N iterations")
      ->check(CLI::Range(1, 1 << 30))
      ->capture_default_str();
  train_cmd
      ->add_option("--print-every", train->print_every,
                   "progress line every N iterations")
      ->check(CLI::Range(1, 1 << 30))
      ->capture_default_str();
  train_cmd->add_option("--batch-size", train->batch_size, "windows per batch")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  train_cmd->add_option("--best-k", train->best_k, "variety loss samples")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  train_cmd
      ->add_option("--max-train-windows", train->max_train_windows,
                   "use only the first N training windows (-1: all)")
      ->check(CLI::Range(-1, 1 << 30));
  train_cmd
      ->add_option("--max-val-windows", train->max_val_windows,
                   "use only the first N validation windows (-1: all)")
      ->check(CLI::Range(-1, 1 << 30));
  train_cmd->add_option("--threads", train->threads, "torch threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  train_cmd
      ->add_option("--fake-target-max", train->fake_target_max,
                   "fake labels drawn in [0, X]; sgan's code gives 0")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  train_cmd->add_flag("--backward-all-samples", train->backward_all_samples,
                      "autograd through all best-k draws, as sgan (slower; "
                      "same gradients)");
  train_cmd->add_flag("--always-backward", train->always_backward,
                      "run every backward pass, also when all discriminator "
                      "scores are 0 and its gradients exactly 0 (slower; "
                      "same weights)");
  train_cmd->callback(
      [train, selected] { *selected = [train] { return RunTrain(*train); }; });

  auto export_options = std::make_shared<ExportCommandOptions>();
  CLI::App* export_cmd = predict->add_subcommand(
      "export",
      "Write a model file's generator alone (no discriminator, no training "
      "state): the file prediction needs");
  export_cmd
      ->add_option("--model", export_options->model,
                   "model file written by 'predict train' (or a released one)")
      ->required();
  export_cmd
      ->add_option("--out", export_options->out,
                   "generator file to write (.json)")
      ->required();
  export_cmd->callback([export_options, selected] {
    *selected = [export_options] { return RunExport(*export_options); };
  });
}

}  // namespace mpteb
