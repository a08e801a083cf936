#ifndef MPTEB_SIM_TRACKER_H_
#define MPTEB_SIM_TRACKER_H_

// Multi-person tracking: constant-velocity Kalman filters, Mahalanobis and
// distance gating, optimal assignment (confirmed tracks first), track birth
// after a few hits and death after a time without any.  Every track gives
// its history sampled at a fixed period, as the predictors want it.

#include <vector>

#include "Eigen/Core"
#include "sim/detection.h"

namespace mpteb {
namespace sim {

struct Track {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // world, m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // world, m/s
  // Positions at stamp - (n - 1 - k) * period, k = 0..n-1, oldest first;
  // the last is `position`.  Shorter than the configured length while the
  // track is young.
  std::vector<Eigen::Vector2d> history;
  double stamp = 0.0;  // time of `position`
  double time_since_update = 0.0;  // s; > 0 while coasting
};

// Positions over time, sampled back from "now" at a fixed period by linear
// interpolation.
class HistoryBuffer {
 public:
  // Keeps what `span` seconds of history need.
  explicit HistoryBuffer(double span = 4.0) : span_(span) {}
  void Add(double t, const Eigen::Vector2d& p);
  // Samples at now - (length - 1 - k) * period, oldest first, that lie
  // within the buffer (the newest sample is at `now`, clamped to the last
  // entry).
  void Sample(double now, double period, int length,
              std::vector<Eigen::Vector2d>* out) const;
  bool empty() const { return times_.empty(); }

 private:
  double span_;
  std::vector<double> times_;
  std::vector<Eigen::Vector2d> positions_;
};

struct TrackerOptions {
  double process_noise = 2.0;       // white acceleration std, m/s^2
  double measurement_noise = 0.1;   // position std, m
  double initial_velocity_std = 1.0;  // m/s
  double gate = 9.21;               // chi-square, 2 dof (99 %)
  double max_distance = 1.0;        // m, Euclidean gate
  int confirm_hits = 3;             // updates before a track is output
  double max_coast_time = 1.0;      // s without update before death
  double tentative_coast_time = 0.3;  // s, for unconfirmed tracks
  double history_period = 0.4;      // s (the paper used 0.5)
  int history_length = 8;
};

class Tracker {
 public:
  explicit Tracker(const TrackerOptions& options);

  // Predicts every track to time t, associates the detections, updates,
  // creates and deletes tracks.  Call with increasing t (also with no
  // detections, so tracks coast and die).
  void Update(double t, const std::vector<Detection>& detections);

  // Confirmed tracks at the last update time.
  const std::vector<Track>& tracks() const { return output_; }
  const TrackerOptions& options() const { return options_; }

 private:
  struct State {
    int id;
    Eigen::Vector4d x;  // x, y, vx, vy
    Eigen::Matrix4d p;
    double last_update;
    int hits;
    bool confirmed;
    HistoryBuffer history;
  };
  void Associate(const std::vector<Detection>& detections, bool confirmed,
                 std::vector<char>* used, double t);

  TrackerOptions options_;
  std::vector<State> states_;
  std::vector<Track> output_;
  int next_id_ = 1;
  double last_time_ = 0.0;
  bool started_ = false;
  std::vector<double> cost_;
  std::vector<int> rows_;
  std::vector<int> cols_;
};

// Ground-truth "perception": tracks straight from the simulator's people,
// same type and history sampling.
class GroundTruthTracks {
 public:
  GroundTruthTracks(double history_period, int history_length);
  // ids, positions and velocities of the people to output at time t.
  void Update(double t, const std::vector<int>& ids,
              const std::vector<Eigen::Vector2d>& positions,
              const std::vector<Eigen::Vector2d>& velocities,
              const std::vector<char>& visible);
  const std::vector<Track>& tracks() const { return output_; }

 private:
  double period_;
  int length_;
  std::vector<int> ids_;
  std::vector<HistoryBuffer> histories_;
  std::vector<Track> output_;
};

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_TRACKER_H_
