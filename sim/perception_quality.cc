#include "sim/perception_quality.h"

#include <cmath>
#include <sstream>

#include "sim/assignment.h"

namespace mpteb {
namespace sim {
namespace {

constexpr double kForbidden = 1e18;

}  // namespace

std::string PerceptionQuality::ToString() const {
  std::ostringstream out;
  out << "frames " << frames << ", truths " << truths << ", matches "
      << matches << ", misses " << misses << ", false tracks " << false_tracks
      << ", id switches " << id_switches << ", MOTA " << mota
      << ", position RMSE " << position_rmse << " m, velocity RMSE "
      << velocity_rmse << " m/s; detections " << detections << " (true "
      << true_detections << ", false " << false_detections << ", missed "
      << missed_detections << ", RMSE " << detection_rmse << " m)";
  return out.str();
}

void QualityEvaluator::AddTracks(const std::vector<Track>& tracks,
                                 const std::vector<TruthPerson>& truth) {
  ++q_.frames;
  const int n = static_cast<int>(truth.size());
  const int m = static_cast<int>(tracks.size());
  std::vector<int> match(n, -1);
  std::vector<char> track_used(m, 0);
  // Keep last frame's pairs while they are within the distance.
  for (int i = 0; i < n; ++i) {
    const auto it = last_track_of_.find(truth[i].id);
    if (it == last_track_of_.end()) continue;
    for (int j = 0; j < m; ++j) {
      if (tracks[j].id == it->second && !track_used[j] &&
          (tracks[j].position - truth[i].position).norm() <= match_distance_) {
        match[i] = j;
        track_used[j] = 1;
      }
    }
  }
  std::vector<int> rows;
  std::vector<int> cols;
  for (int i = 0; i < n; ++i) {
    if (match[i] < 0) rows.push_back(i);
  }
  for (int j = 0; j < m; ++j) {
    if (!track_used[j]) cols.push_back(j);
  }
  cost_.assign(rows.size() * cols.size(), kForbidden);
  for (size_t a = 0; a < rows.size(); ++a) {
    for (size_t b = 0; b < cols.size(); ++b) {
      const double d = (tracks[cols[b]].position - truth[rows[a]].position).norm();
      if (d <= match_distance_) cost_[a * cols.size() + b] = d;
    }
  }
  const std::vector<int> extra =
      SolveAssignment(cost_, static_cast<int>(rows.size()),
                      static_cast<int>(cols.size()), kForbidden);
  for (size_t a = 0; a < rows.size(); ++a) {
    if (extra[a] < 0) continue;
    match[rows[a]] = cols[extra[a]];
    track_used[cols[extra[a]]] = 1;
  }
  for (int i = 0; i < n; ++i) {
    if (match[i] < 0) {
      if (truth[i].observable) {
        ++q_.truths;
        ++q_.misses;
      }
      continue;
    }
    const Track& track = tracks[match[i]];
    ++q_.truths;
    ++q_.matches;
    position_sq_ += (track.position - truth[i].position).squaredNorm();
    velocity_sq_ += (track.velocity - truth[i].velocity).squaredNorm();
    auto it = last_track_of_.find(truth[i].id);
    if (it != last_track_of_.end() && it->second != track.id) ++q_.id_switches;
    last_track_of_[truth[i].id] = track.id;
  }
  for (int j = 0; j < m; ++j) {
    if (!track_used[j]) ++q_.false_tracks;
  }
}

void QualityEvaluator::AddDetections(const std::vector<Detection>& detections,
                                     const std::vector<TruthPerson>& truth) {
  const int n = static_cast<int>(truth.size());
  const int m = static_cast<int>(detections.size());
  cost_.assign(static_cast<size_t>(n) * m, kForbidden);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const double d = (detections[j].position - truth[i].position).norm();
      if (d <= match_distance_) cost_[i * m + j] = d;
    }
  }
  const std::vector<int> match = SolveAssignment(cost_, n, m, kForbidden);
  q_.detections += m;
  long matched = 0;
  for (int i = 0; i < n; ++i) {
    if (match[i] >= 0) {
      ++matched;
      detection_sq_ +=
          (detections[match[i]].position - truth[i].position).squaredNorm();
    } else if (truth[i].observable) {
      ++q_.missed_detections;
    }
  }
  q_.true_detections += matched;
  q_.false_detections += m - matched;
}

PerceptionQuality QualityEvaluator::Result() const {
  PerceptionQuality q = q_;
  if (q.matches > 0) {
    q.position_rmse = std::sqrt(position_sq_ / q.matches);
    q.velocity_rmse = std::sqrt(velocity_sq_ / q.matches);
  }
  if (q.true_detections > 0) {
    q.detection_rmse = std::sqrt(detection_sq_ / q.true_detections);
  }
  q.mota = q.truths > 0 ? 1.0 - static_cast<double>(q.misses + q.false_tracks +
                                                    q.id_switches) /
                                    q.truths
                        : 1.0;
  return q;
}

}  // namespace sim
}  // namespace mpteb
