#ifndef MPTEB_PREDICTORS_SGAN_TRAINER_H_
#define MPTEB_PREDICTORS_SGAN_TRAINER_H_

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "predictors/sgan_model_file.h"
#include "predictors/trajectory_dataset.h"

namespace mpteb {

// Social GAN training as sgan's scripts/train.py does it with the released
// models' arguments (SganConfig's defaults):
//  - every iteration is one discriminator step on one batch of 64 windows
//    followed by one generator step on the next batch (d_steps = g_steps =
//    1); batches come from a reshuffled pass over the windows ("epoch" of
//    the data loader); when a pass has an odd number of batches, its last
//    batch gets a discriminator step only, as in sgan's loop;
//  - the number of iterations is int(windows / batch_size * epochs), sgan's
//    formula (with two batches per iteration this is two passes over the
//    data per "epoch"), capped by max_iterations;
//  - D loss: BCE(D(real), y_real) + BCE(D(fake), y_fake) with y_real drawn
//    once per step from U(0.7, 1.2), y_fake from U(0, fake_target_max);
//    D = encoder LSTM over the 20 steps, pool_net at the start positions,
//    real_classifier (d_type global), Adam lr 1e-3, no clipping;
//  - G loss: variety loss + BCE(D(fake), U(0.7, 1.2)); the variety loss runs
//    best_k = 20 noise draws, sums the squared displacement error over
//    each window's persons and steps, takes the minimum over the draws and
//    divides by persons * pred_len, summed over windows; the adversarial
//    term uses the last draw; Adam lr 1e-4; gradient norm clipped to 2.0;
//  - every checkpoint_every iterations (and after the last one) the
//    generator is validated (one sample, ADE over all validation persons, as
//    sgan's check_accuracy) and the model file is written; its "tensors" are
//    the generator with the lowest validation ADE so far.
// Everything is drawn from std::mt19937 streams derived from the seed and
// the iteration number, so a run resumed from its file continues exactly as
// if it had not stopped.
struct SganTrainOptions {
  SganConfig config;  // architecture and optimiser settings
  std::string scene;  // recorded in the file (args.dataset_name)
  std::string out_path;
  std::string resume_path;  // empty: start from scratch
  int epochs = 200;
  int64_t max_iterations = -1;  // < 0: no cap
  uint64_t seed = 0;
  int checkpoint_every = 300;  // iterations
  int print_every = 100;       // iterations
  // sgan's gan_d_loss writes the fake target as zeros_like(x) *
  // uniform(0, 0.3), which is always 0; 0 reproduces that, 0.3 gives the
  // smoothed targets the code seems to intend.
  double fake_target_max = 0.0;
  // at::set_num_threads (process-wide) when > 0.  One by default: on a
  // shared 2-core machine extra torch threads spin and slow training down.
  int torch_threads = 1;
  // The variety loss min_k over best_k draws sends gradients into one draw
  // per window (and the adversarial term into the last draw), so by default
  // the draws are decoded without autograd, and only those rows are decoded
  // again with it: the same loss and gradients (to rounding) for a fraction
  // of the backward pass.  true: autograd through every draw, as sgan does
  // (the reference the tests compare with).
  bool backward_all_samples = false;
  // The discriminator's scores pass through a final ReLU (sgan's make_mlp).
  // When every score of a step is 0 (a "dead" discriminator, the usual
  // state after the first iterations, see predictors/README.md), every
  // gradient through the scores is exactly 0: the discriminator step then
  // skips its backward pass (Adam still steps, with zero gradients, as
  // sgan's optimizer does), and the generator step back-propagates the
  // variety loss alone.  The weights are bitwise those of the full backward
  // passes.  true: always run the full backward passes.
  bool always_backward = false;
  std::ostream* log = nullptr;  // progress lines; nullptr: none
};

struct SganTrainResult {
  int64_t iterations = 0;      // total done, including resumed ones
  int64_t num_iterations = 0;  // planned total
  int64_t best_iteration = -1;
  double best_val_ade = 0.0;
  double last_val_ade = 0.0;
  double last_val_fde = 0.0;
  double last_d_loss = 0.0;
  double last_g_l2_loss = 0.0;
  double last_g_adv_loss = 0.0;
  double seconds = 0.0;
  // Steps of this run (not counting resumed ones) whose discriminator
  // scores were all 0, so that the backward pass through the discriminator
  // was skipped (see always_backward).
  int64_t zero_gradient_d_steps = 0;
  int64_t zero_gradient_g_steps = 0;
  // iteration, d_loss, g_l2_loss, g_adv_loss, val_ade, val_fde per check
  std::vector<std::array<double, 6>> history;
};

// Trains on `train`, validates on `val`, writes options.out_path.  Only
// available with libtorch (MPTEB_HAVE_TORCH).  InputError for bad options
// or a resume file that does not fit (other architecture or data).
SganTrainResult TrainSocialGan(const SganTrainOptions& options,
                               const TrajectoryDataset& train,
                               const TrajectoryDataset& val);

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_SGAN_TRAINER_H_
