#include "framework/predicted_person.h"

#include <algorithm>

#include "glog/logging.h"

namespace mpteb {

namespace {

// Which piece of a prediction holds time t >= 0: 0 up to times[0], j for
// times[j - 1] < t <= times[j], times.size() beyond the last.  The same
// for every sample (they share the times), so a mean over the samples looks
// it up once.
int PieceOf(const std::vector<double>& times, double t) {
  const int n = static_cast<int>(times.size());
  if (t <= times[0]) return 0;
  for (int j = 1; j < n; ++j) {
    if (t <= times[j]) return j;
  }
  return n;
}

// Sample s at time t >= 0 in piece j = PieceOf(times, t).
Eigen::Vector2d SampleAt(const PredictedPerson& p,
                         const std::vector<Eigen::Vector2d>& s, double t,
                         int j) {
  const std::vector<double>& times = p.times;
  CHECK_EQ(s.size(), times.size());
  if (j == 0) {
    const double a = times[0] > 0.0 ? t / times[0] : 1.0;
    return p.position + a * (s[0] - p.position);
  }
  const int n = static_cast<int>(times.size());
  if (j < n) {
    const double a = (t - times[j - 1]) / (times[j] - times[j - 1]);
    return s[j - 1] + a * (s[j] - s[j - 1]);
  }
  // Beyond the horizon: the last step's velocity.
  const Eigen::Vector2d previous = n >= 2 ? s[n - 2] : p.position;
  const double previous_time = n >= 2 ? times[n - 2] : 0.0;
  const Eigen::Vector2d v =
      (s[n - 1] - previous) / std::max(times[n - 1] - previous_time, 1e-6);
  return s[n - 1] + v * (t - times[n - 1]);
}

}  // namespace

Eigen::Vector2d PredictedPerson::PositionAt(double t, int k) const {
  t = std::max(t, 0.0);
  if (samples.empty() || times.empty()) return position + velocity * t;
  CHECK_GE(k, 0);
  CHECK_LT(k, NumSamples());
  return SampleAt(*this, samples[k], t, PieceOf(times, t));
}

Eigen::Vector2d PredictedPerson::MeanPositionAt(double t, int count) const {
  if (NumSamples() == 0) return PositionAt(t);
  CHECK_GE(count, 1);
  CHECK_LE(count, NumSamples());
  CHECK_EQ(weights.size(), samples.size());
  // Each sample as PositionAt(t, k) gives it (constant velocity for
  // samples without times), with the piece looked up once.
  t = std::max(t, 0.0);
  const int piece = times.empty() ? -1 : PieceOf(times, t);
  auto at = [&](int k) {
    return piece < 0 ? PositionAt(t, k) : SampleAt(*this, samples[k], t, piece);
  };
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0.0;
  for (int k = 0; k < count; ++k) {
    sum += weights[k] * at(k);
    weight += weights[k];
  }
  if (weight <= 0.0) {
    sum.setZero();
    for (int k = 0; k < count; ++k) sum += at(k);
    return sum / count;
  }
  return sum / weight;
}

Eigen::Vector2d PredictedPerson::VelocityAt(double t, int k) const {
  constexpr double kDt = 0.05;
  const double t0 = std::max(t - kDt, 0.0);
  return (PositionAt(t0 + 2.0 * kDt, k) - PositionAt(t0, k)) / (2.0 * kDt);
}

Eigen::Vector2d PredictedPerson::MeanVelocityAt(double t, int count) const {
  constexpr double kDt = 0.05;
  const double t0 = std::max(t - kDt, 0.0);
  return (MeanPositionAt(t0 + 2.0 * kDt, count) - MeanPositionAt(t0, count)) /
         (2.0 * kDt);
}

}  // namespace mpteb
