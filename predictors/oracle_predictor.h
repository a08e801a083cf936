#ifndef MPTEB_PREDICTORS_ORACLE_PREDICTOR_H_
#define MPTEB_PREDICTORS_ORACLE_PREDICTOR_H_

#include <map>
#include <string>
#include <vector>

#include "predictors/constant_velocity_predictor.h"
#include "predictors/predictor.h"

namespace mpteb {

// Returns ground-truth futures that the caller supplies (for ablations: how
// well would the planner do with perfect prediction?).  It knows nothing of
// where the futures come from; a simulator, a log or a test sets them with
// SetFutures before each Predict.  Every sample is the supplied future.
//
// An agent without a supplied future (typically the robot, whose future is
// what the planner decides) is predicted at constant velocity when
// `missing_to_constant_velocity` is true, and is an InputError otherwise.
class OraclePredictor : public Predictor {
 public:
  struct Options {
    bool missing_to_constant_velocity = true;
  };

  OraclePredictor() : OraclePredictor(Options()) {}
  explicit OraclePredictor(const Options& options) : options_(options) {}

  // futures[id]: the next kPredLen positions of agent `id`, kPredictionStep
  // apart, the first one step after the agent's last observation.  Longer
  // vectors are cut; shorter ones or NaN values throw InputError.  Replaces
  // the previous futures.  Not thread-safe against concurrent Predict.
  void SetFutures(const std::map<int, std::vector<Eigen::Vector2d>>& futures);

  std::string Name() const override { return "oracle"; }
  bool IsDeterministic() const override { return true; }
  SceneFutures PredictScene(const ObservedScene& scene, int num_samples,
                            uint64_t seed) const override;

 private:
  Options options_;
  std::map<int, PredTrack> futures_;
  ConstantVelocityPredictor fallback_;
};

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_ORACLE_PREDICTOR_H_
