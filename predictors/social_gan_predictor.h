#ifndef MPTEB_PREDICTORS_SOCIAL_GAN_PREDICTOR_H_
#define MPTEB_PREDICTORS_SOCIAL_GAN_PREDICTOR_H_

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "predictors/predictor.h"
#include "predictors/sgan_model_file.h"

namespace mpteb {

// Social GAN (Gupta et al., CVPR 2018) generator on libtorch, a port of
// sgan/models.py TrajectoryGenerator that reproduces the original's outputs
// for the released weights (see models/sgan_official).  All agents of a
// call form one scene (one sgan "sequence"): they are pooled together and,
// with global noise, share one noise vector per sample.  The K samples are
// one batched forward pass.
//
// Only available when built with libtorch (MPTEB_HAVE_TORCH defined); use
// CreatePredictor in predictor_factory.h for code that must build without.
class SocialGanPredictor : public Predictor {
 public:
  struct Options {
    // Torch intra-op threads (at::set_num_threads, process-wide) set on
    // construction when > 0.  One is fastest for these small tensors; the
    // evaluator parallelises over windows instead.
    int torch_threads = 1;
  };

  // Loads a model file (InputError for a bad one).
  explicit SocialGanPredictor(const std::string& model_path);
  SocialGanPredictor(const std::string& model_path, const Options& options);
  SocialGanPredictor(const SganModelFile& model, const std::string& name,
                     const Options& options);
  ~SocialGanPredictor() override;
  SocialGanPredictor(const SocialGanPredictor&) = delete;
  SocialGanPredictor& operator=(const SocialGanPredictor&) = delete;

  std::string Name() const override;
  SceneFutures PredictScene(const ObservedScene& scene, int num_samples,
                            uint64_t seed) const override;

  const SganConfig& config() const;

  // One forward pass with given inputs in sgan's layout, to check the port
  // against the original: obs_traj and obs_traj_rel are [8][N][2]
  // row-major, noise is [windows][noise_dim] (global) or [N][noise_dim].
  // Returns pred_traj_fake_rel [12][N][2].  `reference` selects the
  // op-for-op autograd network used in training instead of the fast
  // inference one.
  std::vector<float> ForwardWithNoise(
      const std::vector<float>& obs_traj,
      const std::vector<float>& obs_traj_rel,
      const std::vector<std::pair<int, int>>& seq_start_end,
      const std::vector<float>& noise, bool reference = false) const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_SOCIAL_GAN_PREDICTOR_H_
