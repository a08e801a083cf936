#ifndef MPTEB_SIM_PERCEPTION_QUALITY_H_
#define MPTEB_SIM_PERCEPTION_QUALITY_H_

// Perception quality against the simulator's ground truth, CLEAR-MOT style:
// per frame, truths and outputs are matched within a distance (keeping last
// frame's pairs while they hold); misses count only people a sensor could
// observe, false outputs are those matching nobody.

#include <map>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "sim/detection.h"
#include "sim/tracker.h"

namespace mpteb {
namespace sim {

struct PerceptionQuality {
  int frames = 0;
  // Tracks.
  long truths = 0;        // person-frames counted (observable or matched)
  long matches = 0;
  long misses = 0;        // observable people with no track
  long false_tracks = 0;  // tracks matching no person
  long id_switches = 0;   // a person's matched track id changed
  double position_rmse = 0.0;  // m, over matches
  double velocity_rmse = 0.0;  // m/s, over matches
  double mota = 1.0;      // 1 - (misses + false + switches) / truths
  // Detections (no ids).
  long detections = 0;
  long true_detections = 0;
  long false_detections = 0;
  long missed_detections = 0;  // observable people with no detection
  double detection_rmse = 0.0;  // m

  std::string ToString() const;
};

struct TruthPerson {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  bool observable = false;  // some enabled sensor sees the person
};

class QualityEvaluator {
 public:
  explicit QualityEvaluator(double match_distance = 0.5)
      : match_distance_(match_distance) {}

  void AddTracks(const std::vector<Track>& tracks,
                 const std::vector<TruthPerson>& truth);
  void AddDetections(const std::vector<Detection>& detections,
                     const std::vector<TruthPerson>& truth);
  PerceptionQuality Result() const;

 private:
  double match_distance_;
  PerceptionQuality q_;
  double position_sq_ = 0.0;
  double velocity_sq_ = 0.0;
  double detection_sq_ = 0.0;
  std::map<int, int> last_track_of_;  // person id -> track id
  std::vector<double> cost_;
};

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_PERCEPTION_QUALITY_H_
