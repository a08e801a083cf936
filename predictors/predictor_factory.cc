#include "predictors/predictor_factory.h"

#include <cmath>

#include "framework/input_error.h"
#include "predictors/constant_velocity_predictor.h"
#include "predictors/linear_predictor.h"
#include "predictors/sgan_trainer.h"
#ifdef MPTEB_HAVE_TORCH
#include "predictors/social_gan_predictor.h"
#endif

namespace mpteb {

bool HaveSocialGan() {
#ifdef MPTEB_HAVE_TORCH
  return true;
#else
  return false;
#endif
}

std::string DefaultSganModelDirectory() {
  return std::string(MPTEB_PREDICTORS_SOURCE_DIR) + "/models/sgan_official";
}

std::unique_ptr<Predictor> CreatePredictor(const std::string& spec,
                                           double heading_noise_std_deg) {
  if (spec == "cv") {
    ConstantVelocityPredictor::Options options;
    options.heading_noise_std = heading_noise_std_deg * M_PI / 180.0;
    return std::make_unique<ConstantVelocityPredictor>(options);
  }
  if (heading_noise_std_deg != 0.0) {
    throw InputError("heading noise applies to the 'cv' model only");
  }
  if (spec == "linear") return std::make_unique<LinearPredictor>();
#ifdef MPTEB_HAVE_TORCH
  return std::make_unique<SocialGanPredictor>(spec);
#else
  throw InputError(spec +
                   ": Social GAN model files need a build with libtorch "
                   "(MPTEB_WITH_TORCH=ON); this build has only 'cv' and "
                   "'linear'");
#endif
}

#ifndef MPTEB_HAVE_TORCH
// Without libtorch the trainer (sgan_trainer.cc) is not built; this keeps
// callers linking and fails at run time with a clear message.
SganTrainResult TrainSocialGan(const SganTrainOptions& /*options*/,
                               const TrajectoryDataset& /*train*/,
                               const TrajectoryDataset& /*val*/) {
  throw InputError(
      "Social GAN training needs a build with libtorch (MPTEB_WITH_TORCH=ON)");
}
#endif

}  // namespace mpteb
