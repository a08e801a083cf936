#ifndef MPTEB_PREDICTORS_LINEAR_PREDICTOR_H_
#define MPTEB_PREDICTORS_LINEAR_PREDICTOR_H_

#include <string>

#include "predictors/predictor.h"

namespace mpteb {

// The "Linear" baseline of the Social GAN paper: x(t) and y(t) are each
// fitted by least squares with a line a + b t over the observed steps
// t = 0..7, and the line is extrapolated to t = 8..19.  Note that the first
// predicted position lies on the fitted line, not necessarily at the last
// observation's displacement.  Deterministic; every sample is the same.
class LinearPredictor : public Predictor {
 public:
  std::string Name() const override { return "linear"; }
  bool IsDeterministic() const override { return true; }
  SceneFutures PredictScene(const ObservedScene& scene, int num_samples,
                            uint64_t seed) const override;
};

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_LINEAR_PREDICTOR_H_
