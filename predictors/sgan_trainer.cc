#include "predictors/sgan_trainer.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <numeric>
#include <ostream>
#include <sstream>

#include "framework/input_error.h"
#include "glog/logging.h"
#include "predictors/predictor.h"
#include "predictors/social_gan.h"

namespace mpteb {
namespace {

using sgan::Params;

// Stream numbers for MixSeed, so that each use of randomness has its own.
constexpr uint64_t kInitStream = 1;
constexpr uint64_t kShuffleStream = 2;
constexpr uint64_t kIterationStream = 3;
constexpr uint64_t kValidationStream = 4;
constexpr uint64_t kLeftoverStream = 5;

// PyTorch's Adam (torch/optim/adam.py, single-tensor path, no weight
// decay, no amsgrad), with its state kept as plain tensors for the file.
class Adam {
 public:
  Adam(double lr, const Params& params) : lr_(lr) {
    for (const auto& [name, p] : params) {
      exp_avg_[name] = torch::zeros_like(p).detach();
      exp_avg_sq_[name] = torch::zeros_like(p).detach();
    }
  }

  void Step(const Params& params) {
    torch::NoGradGuard no_grad;
    ++step_;
    const double bias_correction1 = 1.0 - std::pow(kBeta1, step_);
    const double bias_correction2_sqrt =
        std::sqrt(1.0 - std::pow(kBeta2, step_));
    const double step_size = lr_ / bias_correction1;
    for (const auto& [name, p] : params) {
      const torch::Tensor& grad = p.grad();
      if (!grad.defined()) continue;
      torch::Tensor& m = exp_avg_.at(name);
      torch::Tensor& v = exp_avg_sq_.at(name);
      m.mul_(kBeta1).add_(grad, 1.0 - kBeta1);
      v.mul_(kBeta2).addcmul_(grad, grad, 1.0 - kBeta2);
      const torch::Tensor denom = (v.sqrt() / bias_correction2_sqrt).add_(kEps);
      p.addcdiv_(m, denom, -step_size);
    }
  }

  AdamStateData Save() const {
    AdamStateData data;
    data.step = step_;
    data.exp_avg = sgan::FromTorch(exp_avg_);
    data.exp_avg_sq = sgan::FromTorch(exp_avg_sq_);
    return data;
  }

  void Load(const AdamStateData& data) {
    step_ = data.step;
    exp_avg_ = sgan::ToTorch(data.exp_avg, false);
    exp_avg_sq_ = sgan::ToTorch(data.exp_avg_sq, false);
  }

 private:
  static constexpr double kBeta1 = 0.9;
  static constexpr double kBeta2 = 0.999;
  static constexpr double kEps = 1e-8;

  double lr_;
  int64_t step_ = 0;
  Params exp_avg_;
  Params exp_avg_sq_;
};

// sgan's bce_loss: numerically stable binary cross-entropy on logits, mean.
torch::Tensor BceLoss(const torch::Tensor& input, double target) {
  return (input.clamp_min(0) - input * target +
          torch::log1p(torch::exp(-input.abs())))
      .mean();
}

void ZeroGrad(const Params& params) {
  for (const auto& [name, p] : params) {
    if (p.grad().defined()) p.mutable_grad().zero_();
  }
}

// Gives every parameter without a gradient a zero one: what a backward
// pass whose gradients are all zero leaves (so that Adam steps them).
void DefineZeroGrad(const Params& params) {
  for (const auto& [name, p] : params) {
    if (!p.grad().defined()) {
      p.mutable_grad() = torch::zeros_like(p).detach();
    }
  }
}

// True when every discriminator score is exactly 0: they come out of a
// ReLU, whose backward pass gives 0 wherever its output is 0 (PyTorch's
// threshold_backward), so no gradient flows through any of them.
bool AllZero(const torch::Tensor& scores) {
  return (scores == 0).all().item<bool>();
}

// Turns off requires_grad on a set of parameters for its lifetime.
class FrozenParams {
 public:
  explicit FrozenParams(Params* params) : params_(params) {
    for (auto& [name, p] : *params_) p.requires_grad_(false);
  }
  ~FrozenParams() {
    for (auto& [name, p] : *params_) p.requires_grad_(true);
  }
  FrozenParams(const FrozenParams&) = delete;
  FrozenParams& operator=(const FrozenParams&) = delete;

 private:
  Params* params_;
};

std::vector<torch::Tensor> ParamList(const Params& params) {
  std::vector<torch::Tensor> list;
  for (const auto& [name, p] : params) list.push_back(p);
  return list;
}

Params CloneParams(const Params& params) {
  Params out;
  for (const auto& [name, p] : params) out[name] = p.detach().clone();
  return out;
}

std::string FormatDuration(double seconds) {
  const int64_t s = static_cast<int64_t>(std::max(0.0, seconds));
  std::ostringstream out;
  if (s >= 3600) out << s / 3600 << "h";
  if (s >= 60)
    out << std::setw(s >= 3600 ? 2 : 1) << std::setfill('0') << (s / 60) % 60
        << "m";
  out << std::setw(s >= 60 ? 2 : 1) << std::setfill('0') << s % 60 << "s";
  return out.str();
}

struct Trajectories {
  torch::Tensor traj;
  torch::Tensor traj_rel;
};

Trajectories Concat(const sgan::Batch& batch, const torch::Tensor& future,
                    const torch::Tensor& future_rel) {
  return {torch::cat({batch.obs, future}, 0),
          torch::cat({batch.obs_rel, future_rel}, 0)};
}

class Trainer {
 public:
  Trainer(const SganTrainOptions& options, const TrajectoryDataset& train,
          const TrajectoryDataset& val)
      : options_(options), train_(train), val_(val) {}

  SganTrainResult Run();

 private:
  void Log(const std::string& line) {
    if (options_.log != nullptr) *options_.log << line << std::endl;
  }
  std::vector<const TrajectoryWindow*> BatchWindows(int64_t batch_index);
  void DiscriminatorStep(const sgan::Batch& batch, std::mt19937* rng);
  void GeneratorStep(const sgan::Batch& batch, std::mt19937* rng);
  void Validate(double* ade, double* fde);
  void Save(const std::string& path);

  const SganTrainOptions& options_;
  const TrajectoryDataset& train_;
  const TrajectoryDataset& val_;

  SganConfig config_;
  SganTrainingState state_;
  Params g_, d_;
  Params best_g_, best_d_;
  std::unique_ptr<Adam> g_adam_, d_adam_;
  std::vector<int> permutation_;
  int64_t permutation_epoch_ = -1;
  int num_batches_ = 0;
  double d_loss_ = 0.0, g_l2_loss_ = 0.0, g_adv_loss_ = 0.0;
  int64_t zero_gradient_d_steps_ = 0, zero_gradient_g_steps_ = 0;
  bool d_scores_were_zero_ = false, g_scores_were_zero_ = false;
};

std::vector<const TrajectoryWindow*> Trainer::BatchWindows(
    int64_t batch_index) {
  if (permutation_epoch_ != state_.epoch) {
    // sgan's DataLoader(shuffle=True): a new order for every pass.
    permutation_.resize(train_.num_windows());
    std::iota(permutation_.begin(), permutation_.end(), 0);
    std::mt19937 rng(static_cast<uint32_t>(
        MixSeed(MixSeed(state_.seed, kShuffleStream), state_.epoch)));
    std::shuffle(permutation_.begin(), permutation_.end(), rng);
    permutation_epoch_ = state_.epoch;
  }
  const int bs = config_.batch_size;
  std::vector<const TrajectoryWindow*> windows;
  const int begin = static_cast<int>(batch_index) * bs;
  const int end = std::min(begin + bs, train_.num_windows());
  for (int i = begin; i < end; ++i) {
    windows.push_back(&train_.windows()[permutation_[i]]);
  }
  return windows;
}

void Trainer::DiscriminatorStep(const sgan::Batch& batch, std::mt19937* rng) {
  torch::Tensor fake_rel;
  {
    // The generator's gradients from this step are never used (sgan zeroes
    // them before the generator step), so it runs without autograd.
    torch::NoGradGuard no_grad;
    const int rows = config_.noise_mix_type == "global"
                         ? static_cast<int>(batch.seq_start_end.size())
                         : batch.num_persons();
    const torch::Tensor noise = config_.noise_dim > 0
                                    ? sgan::SampleNoise(config_, rows, rng)
                                    : torch::Tensor();
    fake_rel = sgan::GeneratorForward(config_, g_, batch, noise);
  }
  const torch::Tensor fake =
      sgan::RelativeToAbsolute(fake_rel, batch.obs[kObsLen - 1]);
  const Trajectories real_traj = Concat(batch, batch.pred, batch.pred_rel);
  const Trajectories fake_traj = Concat(batch, fake, fake_rel);
  torch::Tensor scores_fake, scores_real;
  auto score = [&] {
    scores_fake = sgan::DiscriminatorScores(config_, d_, fake_traj.traj,
                                            fake_traj.traj_rel, batch.groups);
    scores_real = sgan::DiscriminatorScores(config_, d_, real_traj.traj,
                                            real_traj.traj_rel, batch.groups);
    return !options_.always_backward && AllZero(scores_real) &&
           AllZero(scores_fake);
  };
  // While the discriminator is dead (its last step's scores all 0), score
  // without autograd first: the same numbers, without recording a graph
  // that no backward pass would use.
  bool zero = false;
  if (d_scores_were_zero_) {
    torch::NoGradGuard no_grad;
    zero = score();
  }
  if (!zero) zero = score();
  d_scores_were_zero_ = zero;
  std::uniform_real_distribution<double> real_target(0.7, 1.2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double y_real = real_target(*rng);
  const double y_fake = unit(*rng) * options_.fake_target_max;
  const torch::Tensor loss =
      BceLoss(scores_real, y_real) + BceLoss(scores_fake, y_fake);
  ZeroGrad(d_);
  if (zero) {
    DefineZeroGrad(d_);
    ++zero_gradient_d_steps_;
  } else {
    loss.backward();
  }
  d_adam_->Step(d_);
  d_loss_ = loss.item<double>();
}

void Trainer::GeneratorStep(const sgan::Batch& batch, std::mt19937* rng) {
  const int k = config_.best_k;
  const int b = batch.num_persons();
  const int windows = static_cast<int>(batch.seq_start_end.size());
  const int rows = config_.noise_mix_type == "global" ? k * windows : k * b;
  const torch::Tensor noise = config_.noise_dim > 0
                                  ? sgan::SampleNoise(config_, rows, rng)
                                  : torch::Tensor();
  const bool l2 = config_.l2_loss_weight > 0;
  // Per window: its persons (indicator [B, windows]) and its count of
  // (person, step) pairs, for sgan's l2_loss(mode='raw') summed per window.
  torch::Tensor member = torch::zeros({b, windows}, torch::kFloat32);
  torch::Tensor count = torch::empty({windows}, torch::kFloat32);
  torch::Tensor window_of = torch::empty({b}, torch::kLong);
  for (int w = 0; w < windows; ++w) {
    const auto [start, end] = batch.seq_start_end[w];
    member.narrow(0, start, end - start).select(1, w).fill_(1.0f);
    window_of.narrow(0, start, end - start).fill_(w);
    count[w] = static_cast<float>((end - start) * kPredLen);
  }
  // Squared error per (draw, person) summed over steps and coordinates,
  // then per window: [draws, windows].
  auto window_errors = [&](const torch::Tensor& pred_rel, int draws) {
    const torch::Tensor error =
        (pred_rel - batch.pred_rel.repeat({1, draws, 1}))
            .pow(2)
            .sum(torch::IntArrayRef({0, 2}));
    return error.view({draws, b}).mm(member);
  };

  torch::Tensor loss = torch::zeros({}, torch::kFloat32);
  torch::Tensor l2_total;
  torch::Tensor last_rel;  // the last draw, which the discriminator scores
  if (options_.backward_all_samples) {
    // All best_k draws in one pass with autograd: [12, k * B, 2].
    const torch::Tensor pred_rel =
        sgan::GeneratorForwardSamples(config_, g_, batch, k, noise);
    if (l2) {
      const torch::Tensor best = std::get<0>(window_errors(pred_rel, k).min(0));
      l2_total = (best / count).sum() * config_.l2_loss_weight;
    }
    last_rel = pred_rel.narrow(1, (k - 1) * b, b);
  } else {
    const torch::Tensor context = sgan::GeneratorContext(config_, g_, batch);
    const torch::Tensor noise_rows =
        config_.noise_dim > 0
            ? sgan::NoisePerPerson(config_, batch.seq_start_end, b, k, noise)
            : torch::Tensor();
    const torch::Tensor last_obs_rel = batch.obs_rel[kObsLen - 1];
    // Rows (draw * B + person) decoded again with autograd: each window's
    // best draw (torch's min picks the first of equal values, as the
    // reference's min does), then the last draw.
    const torch::Tensor persons = torch::arange(b, torch::kLong);
    torch::Tensor selected = persons + static_cast<int64_t>(k - 1) * b;
    if (l2) {
      torch::Tensor best_draw;
      {
        // The inference path (same numbers to ~1e-7, fused and faster);
        // only the choice of draws is taken from it.
        torch::NoGradGuard no_grad;
        const sgan::FastGenerator fast(config_, g_);
        const torch::Tensor all =
            fast.Decode(batch, context.detach(), k, noise);
        best_draw = std::get<1>(window_errors(all, k).min(0));  // [windows]
      }
      selected = torch::cat(
          {best_draw.index_select(0, window_of) * b + persons, selected});
    }
    const int copies = l2 ? 2 : 1;
    const torch::Tensor pred_rel = sgan::DecodeFrom(
        g_,
        sgan::DecoderInitialHidden(config_, context.repeat({copies, 1}),
                                   noise_rows.defined()
                                       ? noise_rows.index_select(0, selected)
                                       : torch::Tensor()),
        last_obs_rel.repeat({copies, 1}));
    if (l2) {
      const torch::Tensor best = window_errors(pred_rel.narrow(1, 0, b), 1);
      l2_total = (best.view({windows}) / count).sum() * config_.l2_loss_weight;
    }
    last_rel = pred_rel.narrow(1, (copies - 1) * b, b);
  }
  if (l2_total.defined()) loss = loss + l2_total;
  // The discriminator's own gradients from this step are never used (its
  // step zeroes them first, as sgan's optimizer_d.zero_grad()), so the
  // backward pass skips them; the generator's gradients are unchanged.
  FrozenParams frozen_d(&d_);
  const torch::Tensor last =
      sgan::RelativeToAbsolute(last_rel, batch.obs[kObsLen - 1]);
  const Trajectories fake_traj = Concat(batch, last, last_rel);
  torch::Tensor scores_fake;
  auto score = [&] {
    scores_fake = sgan::DiscriminatorScores(config_, d_, fake_traj.traj,
                                            fake_traj.traj_rel, batch.groups);
    return !options_.always_backward && AllZero(scores_fake);
  };
  bool zero = false;
  if (g_scores_were_zero_) {
    torch::NoGradGuard no_grad;  // as in the discriminator step
    zero = score();
  }
  if (!zero) zero = score();
  g_scores_were_zero_ = zero;
  std::uniform_real_distribution<double> real_target(0.7, 1.2);
  const torch::Tensor adv = BceLoss(scores_fake, real_target(*rng));
  loss = loss + adv;
  ZeroGrad(g_);
  if (zero) {
    // The adversarial term adds exact zeros to the gradients: back-propagate
    // the variety loss alone (not through the discriminator and the last
    // draw).
    if (l2_total.defined()) l2_total.backward();
    DefineZeroGrad(g_);
    ++zero_gradient_g_steps_;
  } else {
    loss.backward();
  }
  if (config_.clipping_threshold_g > 0) {
    torch::nn::utils::clip_grad_norm_(ParamList(g_),
                                      config_.clipping_threshold_g);
  }
  g_adam_->Step(g_);
  g_l2_loss_ = l2_total.defined() ? l2_total.item<double>() : 0.0;
  g_adv_loss_ = adv.item<double>();
}

void Trainer::Validate(double* ade, double* fde) {
  // sgan's check_accuracy: one sample per window, errors summed over every
  // validation person.
  torch::NoGradGuard no_grad;
  const sgan::FastGenerator fast(config_, g_);
  std::mt19937 rng(static_cast<uint32_t>(
      MixSeed(MixSeed(state_.seed, kValidationStream), state_.iteration)));
  double ade_sum = 0.0, fde_sum = 0.0;
  int64_t persons = 0;
  const int bs = config_.batch_size;
  for (int begin = 0; begin < val_.num_windows(); begin += bs) {
    std::vector<const TrajectoryWindow*> windows;
    for (int i = begin; i < std::min(begin + bs, val_.num_windows()); ++i) {
      windows.push_back(&val_.windows()[i]);
    }
    const sgan::Batch batch = sgan::MakeBatch(windows);
    const int rows = config_.noise_mix_type == "global"
                         ? static_cast<int>(windows.size())
                         : batch.num_persons();
    const torch::Tensor noise = config_.noise_dim > 0
                                    ? sgan::SampleNoise(config_, rows, &rng)
                                    : torch::Tensor();
    const torch::Tensor rel = fast.Decode(batch, fast.Context(batch), 1, noise);
    const torch::Tensor pred =
        sgan::RelativeToAbsolute(rel, batch.obs[kObsLen - 1]);
    const torch::Tensor dist = (pred - batch.pred).pow(2).sum(2).sqrt();
    ade_sum += dist.sum().item<double>();
    fde_sum += dist[kPredLen - 1].sum().item<double>();
    persons += batch.num_persons();
  }
  *ade = ade_sum / (static_cast<double>(persons) * kPredLen);
  *fde = fde_sum / static_cast<double>(persons);
}

void Trainer::Save(const std::string& path) {
  SganModelFile file;
  file.config = config_;
  file.config.dataset_name = state_.scene;
  file.generator = sgan::FromTorch(best_g_);
  file.discriminator = sgan::FromTorch(best_d_);
  SganTrainingState state = state_;
  state.generator = sgan::FromTorch(g_);
  state.discriminator = sgan::FromTorch(d_);
  state.g_adam = g_adam_->Save();
  state.d_adam = d_adam_->Save();
  file.training = std::move(state);
  SaveSganModelFile(file, path);
}

SganTrainResult Trainer::Run() {
  const auto start_time = std::chrono::steady_clock::now();
  if (options_.out_path.empty()) {
    throw InputError("training: an output file is needed (--out)");
  }
  if (options_.checkpoint_every < 1 || options_.print_every < 1) {
    throw InputError(
        "training: checkpoint and print intervals must be >= 1 iteration");
  }
  if (options_.epochs < 0) {
    throw InputError("training: epochs must be >= 0");
  }
  if (!(options_.fake_target_max >= 0.0 && options_.fake_target_max <= 1.0)) {
    throw InputError("training: fake target maximum must be in [0, 1]");
  }
  if (val_.num_windows() == 0) {
    throw InputError("training: the validation data has no windows");
  }
  if (options_.torch_threads > 0) at::set_num_threads(options_.torch_threads);
  // The discriminator's output ReLU often stops all its gradients (see
  // predictors/README.md), and Adam's first moments then decay into
  // denormal floats, which are slow on x86; flushing them to zero changes
  // nothing else.
  at::globalContext().setFlushDenormal(true);
#ifdef __GLIBC__
  // Every step allocates and frees tensors of several megabytes; with
  // glibc's defaults each comes from a fresh mmap and its pages fault in
  // again (a fifth of the run time).  Keeping freed memory in the heap
  // makes iterations ~40% faster.  Process-wide, harmless for the rest.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 256 << 20);
#endif

  if (!options_.resume_path.empty()) {
    SganModelFile file = LoadSganModelFile(options_.resume_path);
    if (!file.training.has_value()) {
      throw InputError(options_.resume_path +
                       ": key 'training': missing; only files written by "
                       "'mpteb predict train' can be resumed (the released "
                       "files hold no discriminator or optimiser state)");
    }
    if (!options_.scene.empty() && !file.training->scene.empty() &&
        file.training->scene != options_.scene) {
      throw InputError(options_.resume_path + ": was trained on scene '" +
                       file.training->scene + "', not '" + options_.scene +
                       "'");
    }
    config_ = file.config;
    state_ = std::move(*file.training);
    g_ = sgan::ToTorch(state_.generator, true);
    d_ = sgan::ToTorch(state_.discriminator, true);
    best_g_ = sgan::ToTorch(file.generator, false);
    best_d_ = sgan::ToTorch(file.discriminator, false);
    g_adam_ = std::make_unique<Adam>(config_.g_learning_rate, g_);
    d_adam_ = std::make_unique<Adam>(config_.d_learning_rate, d_);
    g_adam_->Load(state_.g_adam);
    d_adam_->Load(state_.d_adam);
    state_.generator.clear();
    state_.discriminator.clear();
    Log("resuming " + options_.resume_path + " at iteration " +
        std::to_string(state_.iteration) + " of " +
        std::to_string(state_.num_iterations));
  } else {
    config_ = options_.config;
    if (config_.batch_size < 1 || config_.best_k < 1) {
      throw InputError("training: batch size and best_k must be >= 1");
    }
    state_.scene = options_.scene;
    state_.seed = options_.seed;
    std::mt19937 init_rng(
        static_cast<uint32_t>(MixSeed(options_.seed, kInitStream)));
    g_ = sgan::InitParams(GeneratorShapes(config_), &init_rng);
    d_ = sgan::InitParams(DiscriminatorShapes(config_), &init_rng);
    best_g_ = CloneParams(g_);
    best_d_ = CloneParams(d_);
    g_adam_ = std::make_unique<Adam>(config_.g_learning_rate, g_);
    d_adam_ = std::make_unique<Adam>(config_.d_learning_rate, d_);
    state_.num_iterations =
        static_cast<int64_t>(static_cast<double>(train_.num_windows()) /
                             config_.batch_size * options_.epochs);
    state_.best_iteration = -1;
  }
  num_batches_ =
      (train_.num_windows() + config_.batch_size - 1) / config_.batch_size;
  if (num_batches_ < 2) {
    throw InputError(
        "training: the training data must fill at least 2 batches (one "
        "discriminator and one generator step per iteration); it has " +
        std::to_string(train_.num_windows()) + " windows for batches of " +
        std::to_string(config_.batch_size));
  }
  int64_t stop = state_.num_iterations;
  if (options_.max_iterations >= 0) {
    stop = std::min(stop, options_.max_iterations);
  }
  {
    std::ostringstream out;
    out << "training Social GAN (" << config_.pooling_type << ", best_k "
        << config_.best_k << ") on " << train_.num_windows()
        << " windows, validating on " << val_.num_windows() << "; "
        << num_batches_ << " batches of " << config_.batch_size
        << " per pass; iterations " << state_.iteration << " -> " << stop
        << " (planned " << state_.num_iterations << ")";
    Log(out.str());
  }

  SganTrainResult result;
  double step_seconds = 0.0;
  int64_t steps_timed = 0;
  while (state_.iteration < stop) {
    const auto t0 = std::chrono::steady_clock::now();
    if (state_.epoch == 0 || state_.batch_cursor + 2 > num_batches_) {
      if (state_.epoch > 0 && state_.batch_cursor < num_batches_) {
        // An odd batch left at the end of a pass: sgan's loop still runs
        // the discriminator step on it, then starts the next pass without
        // counting an iteration.
        std::mt19937 rng(static_cast<uint32_t>(
            MixSeed(MixSeed(state_.seed, kLeftoverStream), state_.epoch)));
        const std::unique_lock<std::mutex> blas = sgan::LockBlasIfUnsafe();
        DiscriminatorStep(sgan::MakeBatch(BatchWindows(state_.batch_cursor)),
                          &rng);
      }
      ++state_.epoch;
      state_.batch_cursor = 0;
    }
    std::mt19937 rng(static_cast<uint32_t>(
        MixSeed(MixSeed(state_.seed, kIterationStream), state_.iteration)));
    {
      // Not for the trainer itself (one thread), for predictors that other
      // threads of the process may run meanwhile.
      const std::unique_lock<std::mutex> blas = sgan::LockBlasIfUnsafe();
      DiscriminatorStep(sgan::MakeBatch(BatchWindows(state_.batch_cursor)),
                        &rng);
      GeneratorStep(sgan::MakeBatch(BatchWindows(state_.batch_cursor + 1)),
                    &rng);
    }
    state_.batch_cursor += 2;
    ++state_.iteration;
    step_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
            .count();
    ++steps_timed;
    if (!std::isfinite(d_loss_) || !std::isfinite(g_l2_loss_) ||
        !std::isfinite(g_adv_loss_)) {
      throw InputError("training diverged at iteration " +
                       std::to_string(state_.iteration) +
                       ": a loss is not finite");
    }
    const double per_iteration = step_seconds / steps_timed;
    if (state_.iteration % options_.print_every == 0 ||
        state_.iteration == stop) {
      std::ostringstream out;
      out << std::fixed << std::setprecision(4) << "iter " << state_.iteration
          << "/" << stop << " epoch " << state_.epoch << "  D " << d_loss_
          << "  G_l2 " << g_l2_loss_ << "  G_adv " << g_adv_loss_
          << std::setprecision(3) << "  " << per_iteration << " s/iter  left "
          << FormatDuration(per_iteration * (stop - state_.iteration));
      Log(out.str());
    }
    if (state_.iteration % options_.checkpoint_every == 0 ||
        state_.iteration == stop) {
      double ade = 0.0, fde = 0.0;
      {
        const std::unique_lock<std::mutex> blas = sgan::LockBlasIfUnsafe();
        Validate(&ade, &fde);
      }
      state_.history.push_back({static_cast<double>(state_.iteration), d_loss_,
                                g_l2_loss_, g_adv_loss_, ade, fde});
      // sgan keeps a new best on ties too.
      if (state_.best_iteration < 0 || ade <= state_.best_val_ade) {
        state_.best_val_ade = ade;
        state_.best_iteration = state_.iteration;
        best_g_ = CloneParams(g_);
        best_d_ = CloneParams(d_);
      }
      Save(options_.out_path);
      std::ostringstream out;
      out << std::fixed << std::setprecision(4) << "validation at iter "
          << state_.iteration << ": ADE " << ade << " FDE " << fde
          << " (best ADE " << state_.best_val_ade << " at iter "
          << state_.best_iteration << "); wrote " << options_.out_path;
      Log(out.str());
      result.last_val_ade = ade;
      result.last_val_fde = fde;
    }
  }
  result.iterations = state_.iteration;
  result.num_iterations = state_.num_iterations;
  result.best_iteration = state_.best_iteration;
  result.best_val_ade = state_.best_val_ade;
  result.last_d_loss = d_loss_;
  result.last_g_l2_loss = g_l2_loss_;
  result.last_g_adv_loss = g_adv_loss_;
  result.history = state_.history;
  result.zero_gradient_d_steps = zero_gradient_d_steps_;
  result.zero_gradient_g_steps = zero_gradient_g_steps_;
  result.seconds = std::chrono::duration<double>(
                       std::chrono::steady_clock::now() - start_time)
                       .count();
  return result;
}

}  // namespace

SganTrainResult TrainSocialGan(const SganTrainOptions& options,
                               const TrajectoryDataset& train,
                               const TrajectoryDataset& val) {
  Trainer trainer(options, train, val);
  return trainer.Run();
}

}  // namespace mpteb
