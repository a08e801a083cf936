#include "sim/tracker.h"

#include <algorithm>
#include <cmath>

#include "Eigen/Dense"
#include "glog/logging.h"
#include "sim/assignment.h"

namespace mpteb {
namespace sim {
namespace {

constexpr double kForbidden = 1e18;

}  // namespace

void HistoryBuffer::Add(double t, const Eigen::Vector2d& p) {
  if (!times_.empty() && t <= times_.back()) {
    // Same instant again: keep the latest value.
    if (t == times_.back()) positions_.back() = p;
    return;
  }
  times_.push_back(t);
  positions_.push_back(p);
  // Drop entries older than the span, keeping one before it to interpolate.
  size_t drop = 0;
  while (drop + 1 < times_.size() && times_[drop + 1] < t - span_) ++drop;
  if (drop > 0) {
    times_.erase(times_.begin(), times_.begin() + drop);
    positions_.erase(positions_.begin(), positions_.begin() + drop);
  }
}

void HistoryBuffer::Sample(double now, double period, int length,
                           std::vector<Eigen::Vector2d>* out) const {
  out->clear();
  if (times_.empty()) return;
  for (int k = length - 1; k >= 0; --k) {
    const double ts = now - k * period;
    if (ts < times_.front() - 1e-9) continue;
    if (ts >= times_.back()) {
      out->push_back(positions_.back());
      continue;
    }
    const auto it = std::upper_bound(times_.begin(), times_.end(), ts);
    const size_t j = static_cast<size_t>(it - times_.begin());
    if (j == 0) {
      out->push_back(positions_.front());
      continue;
    }
    const double t0 = times_[j - 1];
    const double t1 = times_[j];
    const double a = (ts - t0) / (t1 - t0);
    out->push_back((1.0 - a) * positions_[j - 1] + a * positions_[j]);
  }
}

Tracker::Tracker(const TrackerOptions& options) : options_(options) {
  CHECK_GT(options_.measurement_noise, 0.0);
  CHECK_GE(options_.process_noise, 0.0);
  CHECK_GT(options_.history_period, 0.0);
  CHECK_GE(options_.history_length, 1);
  CHECK_GE(options_.confirm_hits, 1);
}

void Tracker::Associate(const std::vector<Detection>& detections,
                        bool confirmed, std::vector<char>* used, double t) {
  rows_.clear();
  cols_.clear();
  for (size_t i = 0; i < states_.size(); ++i) {
    if (states_[i].confirmed == confirmed) rows_.push_back(static_cast<int>(i));
  }
  for (size_t j = 0; j < detections.size(); ++j) {
    if (!(*used)[j]) cols_.push_back(static_cast<int>(j));
  }
  if (rows_.empty() || cols_.empty()) return;
  const int n = static_cast<int>(rows_.size());
  const int m = static_cast<int>(cols_.size());
  const double r2 = options_.measurement_noise * options_.measurement_noise;
  cost_.assign(static_cast<size_t>(n) * m, kForbidden);
  for (int a = 0; a < n; ++a) {
    const State& s = states_[rows_[a]];
    const Eigen::Matrix2d cov =
        s.p.topLeftCorner<2, 2>() + r2 * Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d inv = cov.inverse();
    for (int b = 0; b < m; ++b) {
      const Eigen::Vector2d y = detections[cols_[b]].position - s.x.head<2>();
      const double d2 = y.dot(inv * y);
      if (d2 < options_.gate && y.norm() < options_.max_distance) {
        cost_[a * m + b] = d2;
      }
    }
  }
  const std::vector<int> match = SolveAssignment(cost_, n, m, kForbidden);
  for (int a = 0; a < n; ++a) {
    if (match[a] < 0) continue;
    State& s = states_[rows_[a]];
    const int j = cols_[match[a]];
    (*used)[j] = 1;
    const Eigen::Vector2d y = detections[j].position - s.x.head<2>();
    const Eigen::Matrix2d cov =
        s.p.topLeftCorner<2, 2>() + r2 * Eigen::Matrix2d::Identity();
    const Eigen::Matrix<double, 4, 2> gain = s.p.leftCols<2>() * cov.inverse();
    s.x += gain * y;
    // Joseph-free form is fine here: the gain is optimal.
    s.p -= gain * s.p.topRows<2>();
    s.p = 0.5 * (s.p + s.p.transpose()).eval();
    s.last_update = t;
    ++s.hits;
    if (s.hits >= options_.confirm_hits) s.confirmed = true;
  }
}

void Tracker::Update(double t, const std::vector<Detection>& detections) {
  const double dt = started_ ? t - last_time_ : 0.0;
  CHECK_GE(dt, -1e-9) << "tracker updates must not go back in time";
  started_ = true;
  last_time_ = t;
  if (dt > 0.0) {
    Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
    f(0, 2) = f(1, 3) = dt;
    const double q = options_.process_noise * options_.process_noise;
    Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
    const double a = q * dt * dt * dt * dt / 4.0;
    const double b = q * dt * dt * dt / 2.0;
    const double c = q * dt * dt;
    noise(0, 0) = noise(1, 1) = a;
    noise(0, 2) = noise(2, 0) = noise(1, 3) = noise(3, 1) = b;
    noise(2, 2) = noise(3, 3) = c;
    for (State& s : states_) {
      s.x = f * s.x;
      s.p = f * s.p * f.transpose() + noise;
    }
  }
  std::vector<char> used(detections.size(), 0);
  Associate(detections, true, &used, t);
  Associate(detections, false, &used, t);
  const double r2 = options_.measurement_noise * options_.measurement_noise;
  const double v2 = options_.initial_velocity_std * options_.initial_velocity_std;
  for (size_t j = 0; j < detections.size(); ++j) {
    if (used[j]) continue;
    State s{next_id_++, Eigen::Vector4d::Zero(), Eigen::Matrix4d::Zero(), t, 1,
            options_.confirm_hits <= 1,
            HistoryBuffer(options_.history_period * options_.history_length + 1.0)};
    s.x.head<2>() = detections[j].position;
    s.p.diagonal() << r2, r2, v2, v2;
    states_.push_back(std::move(s));
  }
  states_.erase(std::remove_if(states_.begin(), states_.end(),
                               [&](const State& s) {
                                 const double idle = t - s.last_update;
                                 return s.confirmed
                                            ? idle > options_.max_coast_time
                                            : idle > options_.tentative_coast_time;
                               }),
                states_.end());
  output_.resize(0);
  for (State& s : states_) {
    s.history.Add(t, s.x.head<2>());
    if (!s.confirmed) continue;
    Track track;
    track.id = s.id;
    track.position = s.x.head<2>();
    track.velocity = s.x.tail<2>();
    track.stamp = t;
    track.time_since_update = t - s.last_update;
    s.history.Sample(t, options_.history_period, options_.history_length,
                     &track.history);
    output_.push_back(std::move(track));
  }
}

GroundTruthTracks::GroundTruthTracks(double history_period, int history_length)
    : period_(history_period), length_(history_length) {
  CHECK_GT(period_, 0.0);
  CHECK_GE(length_, 1);
}

void GroundTruthTracks::Update(double t, const std::vector<int>& ids,
                               const std::vector<Eigen::Vector2d>& positions,
                               const std::vector<Eigen::Vector2d>& velocities,
                               const std::vector<char>& visible) {
  CHECK_EQ(ids.size(), positions.size());
  CHECK_EQ(ids.size(), velocities.size());
  CHECK_EQ(ids.size(), visible.size());
  output_.resize(0);
  for (size_t i = 0; i < ids.size(); ++i) {
    auto it = std::find(ids_.begin(), ids_.end(), ids[i]);
    size_t k = static_cast<size_t>(it - ids_.begin());
    if (it == ids_.end()) {
      ids_.push_back(ids[i]);
      histories_.emplace_back(period_ * length_ + 1.0);
      k = ids_.size() - 1;
    }
    histories_[k].Add(t, positions[i]);
    if (!visible[i]) continue;
    Track track;
    track.id = ids[i];
    track.position = positions[i];
    track.velocity = velocities[i];
    track.stamp = t;
    histories_[k].Sample(t, period_, length_, &track.history);
    output_.push_back(std::move(track));
  }
}

}  // namespace sim
}  // namespace mpteb
