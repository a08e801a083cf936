#ifndef MPTEB_FRAMEWORK_PREDICTED_PERSON_H_
#define MPTEB_FRAMEWORK_PREDICTED_PERSON_H_

#include <vector>

#include "Eigen/Core"

namespace mpteb {

// A person near the robot with predicted futures, as a tracker and a
// predictor give them (the planner does not know which ones).  Times are
// seconds from the request, increasing and > 0; samples[k][j] is the
// person's position at times[j] in the k-th sampled future (or mode), with
// weight weights[k] (the weights sum to 1).  Without samples a person is
// predicted at constant velocity.
struct PredictedPerson {
  int id = -1;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // now, m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // now, m/s
  double radius = 0.3;                                 // m
  std::vector<double> times;
  std::vector<std::vector<Eigen::Vector2d>> samples;
  std::vector<double> weights;

  int NumSamples() const { return static_cast<int>(samples.size()); }
  // Position at time t >= 0 in sample k: linear between `position` (t = 0)
  // and the predicted positions, extrapolated beyond the last one with the
  // last step's velocity; constant velocity when there are no samples (k is
  // then ignored).
  Eigen::Vector2d PositionAt(double t, int k = 0) const;
  // Weighted mean of PositionAt(t, k) over the first `count` samples (the
  // plain mean when their weights sum to 0; constant velocity without
  // samples).  CHECKs 1 <= count <= NumSamples() when there are samples.
  Eigen::Vector2d MeanPositionAt(double t, int count) const;
  // Velocity of sample k at time t (finite differences of PositionAt).
  Eigen::Vector2d VelocityAt(double t, int k = 0) const;
  // Velocity of the mean over the first `count` samples at time t (finite
  // differences of MeanPositionAt over 0.1 s).
  Eigen::Vector2d MeanVelocityAt(double t, int count) const;
};
}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_PREDICTED_PERSON_H_
