#ifndef MPTEB_PREDICTORS_PREDICTOR_FACTORY_H_
#define MPTEB_PREDICTORS_PREDICTOR_FACTORY_H_

#include <memory>
#include <string>

#include "predictors/predictor.h"

namespace mpteb {

// Whether this build has Social GAN (libtorch).
bool HaveSocialGan();

// models/sgan_official of the source tree this library was built from (a
// compile-time path, like DefaultEthUcyRoot).
std::string DefaultSganModelDirectory();

// A predictor from a short specification, as the command line gives it:
//   "cv"      ConstantVelocityPredictor (heading_noise_std_deg applies);
//   "linear"  LinearPredictor;
//   a path    a Social GAN model file (SocialGanPredictor; InputError when
//             built without libtorch or when the file is bad).
std::unique_ptr<Predictor> CreatePredictor(const std::string& spec,
                                           double heading_noise_std_deg = 0.0);

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_PREDICTOR_FACTORY_H_
