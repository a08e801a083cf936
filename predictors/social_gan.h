#ifndef MPTEB_PREDICTORS_SOCIAL_GAN_H_
#define MPTEB_PREDICTORS_SOCIAL_GAN_H_

// Internal to mpteb_predictors: the Social GAN networks on libtorch.  This
// header pulls in torch and is included only by social_gan.cc and
// sgan_trainer.cc (each torch include costs ~30 s and ~1 GB to compile);
// everything public goes through social_gan_predictor.h and sgan_trainer.h.

#include <map>
#include <mutex>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "predictors/sgan_model_file.h"
#include "predictors/trajectory_dataset.h"
#include "torch/torch.h"

namespace mpteb {
namespace sgan {

// Tensors by PyTorch state-dict name.
using Params = std::map<std::string, torch::Tensor>;

// Windows of a batch: [start, end) person index ranges (sgan's
// seq_start_end).
using SeqStartEnd = std::vector<std::pair<int, int>>;

Params ToTorch(const TensorMap& data, bool requires_grad);
TensorMap FromTorch(const Params& params);
// A fresh network by sgan's initialisation (train.py init_weights and
// PyTorch's defaults): Linear weights Kaiming-normal (std sqrt(2/fan_in)),
// Linear biases U(-1/sqrt(fan_in), 1/sqrt(fan_in)), LSTM weights and biases
// U(-1/sqrt(hidden), 1/sqrt(hidden)); all drawn from `rng`.
Params InitParams(const std::map<std::string, std::vector<int>>& shapes,
                  std::mt19937* rng);

// Index structure for the pooling module: persons grouped by the size of
// their window so that every group is one batched tensor operation with no
// padding (the result is that of sgan's loop over windows).
struct PoolGroups {
  struct Group {
    torch::Tensor persons;  // [M] long: person indices of the group
    torch::Tensor members;  // [M, n] long: the persons of each one's window
  };
  std::vector<Group> groups;
  bool identity = false;  // one group whose persons are 0..B-1 in order
};
PoolGroups MakePoolGroups(const SeqStartEnd& seq_start_end);

// One batch of windows in sgan's layout: [time, person, xy], float32.
struct Batch {
  torch::Tensor obs;       // [8, B, 2]
  torch::Tensor obs_rel;   // [8, B, 2], obs_rel[0] = 0
  torch::Tensor pred;      // [12, B, 2] (empty when not known)
  torch::Tensor pred_rel;  // [12, B, 2], pred_rel[0] = pred[0] - obs[7]
  SeqStartEnd seq_start_end;
  PoolGroups groups;
  int num_persons() const { return static_cast<int>(obs.size(1)); }
};
Batch MakeBatch(const std::vector<const TrajectoryWindow*>& windows);
Batch MakeSceneBatch(const ObservedScene& scene);

// Gaussian N(0, 1) or uniform U(-1, 1) noise, [rows, noise_dim], from rng.
torch::Tensor SampleNoise(const SganConfig& config, int rows,
                          std::mt19937* rng);

// The reference (autograd) networks, written op for op after sgan/models.py.
// pool_net: sgan's PoolHiddenNet for person i: max over j of
// MLP([spatial_embedding(P_j - P_i); h_j]).
torch::Tensor PoolHidden(const Params& params, const std::string& prefix,
                         const torch::Tensor& hidden,
                         const torch::Tensor& end_pos,
                         const PoolGroups& groups);
// Encoder: spatial_embedding then a one-layer LSTM from a zero state; the
// final hidden state [B, H].
torch::Tensor Encode(const Params& params, const std::string& prefix,
                     const torch::Tensor& traj_rel);
// Generator: encoder, pool_net, context MLP, noise, decoder; pred_rel
// [12, B, 2].  `noise` is [windows, noise_dim] for global noise and
// [B, noise_dim] for per-person noise (ignored when noise_dim is 0).
torch::Tensor GeneratorForward(const SganConfig& config, const Params& params,
                               const Batch& batch, const torch::Tensor& noise);
// The same for `samples` independent noise draws at once, the batch
// repeated in the batch dimension: result [12, samples * B, 2], sample-major.
// noise: [samples * windows, noise_dim] (global) or [samples * B, noise_dim].
torch::Tensor GeneratorForwardSamples(const SganConfig& config,
                                      const Params& params, const Batch& batch,
                                      int samples, const torch::Tensor& noise);
// The pieces of GeneratorForwardSamples, for a trainer that decodes only
// some rows with gradients.  The deterministic part per person (encoder,
// pool_net, context MLP): [B, decoder_h_dim - noise_dim].
torch::Tensor GeneratorContext(const SganConfig& config, const Params& params,
                               const Batch& batch);
// The decoder's initial hidden state [R, decoder_h_dim]: context rows with
// their noise rows (NoisePerPerson) appended (none when noise_dim is 0).
torch::Tensor DecoderInitialHidden(const SganConfig& config,
                                   const torch::Tensor& context,
                                   const torch::Tensor& noise_rows);
// 12 decoder steps from hidden state h [R, H] (cell 0) and the last observed
// displacement rel [R, 2]: pred_rel [12, R, 2].
torch::Tensor DecodeFrom(const Params& params, torch::Tensor h,
                         torch::Tensor rel);
// Discriminator scores [B, 1] of whole trajectories [20, B, 2].
torch::Tensor DiscriminatorScores(const SganConfig& config,
                                  const Params& params,
                                  const torch::Tensor& traj,
                                  const torch::Tensor& traj_rel,
                                  const PoolGroups& groups);
// sgan's relative_to_abs: cumulative sum from start_pos [B, 2].
torch::Tensor RelativeToAbsolute(const torch::Tensor& rel,
                                 const torch::Tensor& start_pos);

// Inference-only generator with the same results, restructured for speed:
// the embedding Linear layers folded into the LSTM input matrices, the
// decoder's feedback (hidden2pos then embedding) folded into one recurrent
// matrix, the LSTM's tanh gate computed as 2 sigmoid(2x) - 1 so that one
// sigmoid serves all four gates, pool_net's first layer split into per-person
// terms, and the deterministic part (encoder, pool, context) run once for
// all samples.  Must be used under at::InferenceMode or NoGradGuard.
class FastGenerator {
 public:
  FastGenerator(const SganConfig& config, const Params& params);

  // Context vectors [B, decoder_h_dim - noise_dim].
  torch::Tensor Context(const Batch& batch) const;
  // pred_rel [12, samples * B, 2] for `samples` noise draws.
  torch::Tensor Decode(const Batch& batch, const torch::Tensor& context,
                       int samples, const torch::Tensor& noise) const;

 private:
  torch::Tensor RunLstmEncoder(const torch::Tensor& obs_rel) const;

  SganConfig config_;
  // Encoder.
  torch::Tensor enc_in_t_;  // [2, 4H] input matrix (transposed)
  torch::Tensor enc_bias_;  // [4H]
  torch::Tensor enc_hh_t_;  // [H, 4H]
  // Pool net.
  torch::Tensor pool_pos_t_;  // [2, 512]
  torch::Tensor pool_h_t_;    // [H, 512]
  torch::Tensor pool_bias_;   // [512]
  torch::Tensor pool_w2_t_;   // [512, bottleneck]
  torch::Tensor pool_b2_;
  // Context MLP.
  torch::Tensor ctx_w1_t_, ctx_b1_, ctx_w2_t_, ctx_b2_;
  // Decoder.
  torch::Tensor dec_in_t_;    // [2, 4H] first-step input matrix
  torch::Tensor dec_bias0_;   // [4H] first-step bias
  torch::Tensor dec_hh_t_;    // [H, 4H] first-step recurrent matrix
  torch::Tensor dec_loop_t_;  // [H, 4H] recurrent matrix of later steps
  torch::Tensor dec_bias_;    // [4H] bias of later steps
  torch::Tensor pos_w_t_;     // [H, 2] hidden2pos
  torch::Tensor pos_b_;       // [2]
};

// Expands global noise [windows, d] to the persons [B, d] (per-person
// noise is returned as it is).
torch::Tensor NoisePerPerson(const SganConfig& config,
                             const SeqStartEnd& seq_start_end, int num_persons,
                             int samples, const torch::Tensor& noise);

// Held around every torch computation of the predictors and the trainer
// when the BLAS library that torch calls is not safe to call from two
// threads at once; otherwise an empty lock.  Debian's serial OpenBLAS
// (libopenblas0-serial, which scripts/install_deps.sh installs, the fastest
// here) behaves as built without USE_LOCKING: two threads in sgemm_ at once
// share its work buffers and get wrong products (measured with 0.3.21: 5-9 of
// 20000 concurrent 200x64 by 64x128 products differed, and two Social GAN
// predictors in two threads put people up to 4 m off).  Detected as an
// OpenBLAS whose openblas_get_parallel() is 0 (sequential build); the
// pthread and OpenMP builds, ATLAS and the reference BLAS run unlocked.
std::unique_lock<std::mutex> LockBlasIfUnsafe();

}  // namespace sgan
}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_SOCIAL_GAN_H_
