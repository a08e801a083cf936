#ifndef MPTEB_SIM_PERCEPTION_H_
#define MPTEB_SIM_PERCEPTION_H_

// The "socially aware" unit of the paper's pipeline: detections from the
// camera and/or the LiDAR, tracking, and the tracks' histories for the
// predictors; or, for ablations, ground-truth tracks of the same type.

#include <limits>
#include <memory>
#include <vector>

#include "Eigen/Core"
#include "framework/obstacles.h"
#include "sim/camera.h"
#include "sim/detection.h"
#include "sim/lidar.h"
#include "sim/lidar_detector.h"
#include "sim/perception_quality.h"
#include "sim/tracker.h"
#include "sim/world.h"

namespace mpteb {
namespace sim {

struct PerceptionOptions {
  enum class Mode { kGroundTruth, kSimulated };
  enum class Detector { kCamera, kLidar, kFusion };
  Mode mode = Mode::kSimulated;
  Detector detector = Detector::kFusion;
  // Ground-truth mode outputs the people within this distance of the robot.
  double ground_truth_range = std::numeric_limits<double>::infinity();
  double match_distance = 0.5;  // m, for the quality figures
  CameraDetectorOptions camera;
  LidarDetectorOptions lidar;
  FusionOptions fusion;
  TrackerOptions tracker;
};

struct PerceptionInput {
  double stamp = 0.0;
  Eigen::Vector2d robot_position = Eigen::Vector2d::Zero();
  // New data since the last update, or null.
  const CameraFrame* camera = nullptr;
  const pcl::PointCloud<pcl::PointXYZ>* cloud = nullptr;
  Eigen::Vector3d lidar_pose = Eigen::Vector3d::Zero();  // world, of `cloud`
};

struct PerceptionTimings {
  double camera_detection = 0.0;  // s, summed
  double lidar_detection = 0.0;
  double tracking = 0.0;
};

class Perception {
 public:
  // `world` (the known map, for LiDAR static removal) must outlive this.
  Perception(const PerceptionOptions& options, const CameraOptions& camera,
             const World* world);
  ~Perception();

  // One perception cycle.  `truth`: every person with whether a sensor
  // observes them, for the quality figures (and the ground-truth mode).
  void Update(const PerceptionInput& input,
              const std::vector<TruthPerson>& truth);

  const std::vector<Track>& tracks() const;
  const std::vector<Detection>& detections() const { return detections_; }
  PerceptionQuality quality() const { return evaluator_.Result(); }
  const PerceptionTimings& timings() const { return timings_; }
  const PerceptionOptions& options() const { return options_; }

 private:
  PerceptionOptions options_;
  CameraOptions camera_;
  const World* world_;
  CameraDetector camera_detector_;
  std::unique_ptr<LidarDetector> lidar_detector_;
  Tracker tracker_;
  GroundTruthTracks ground_truth_;
  QualityEvaluator evaluator_;
  std::vector<Detection> camera_detections_;
  std::vector<Detection> lidar_detections_;
  std::vector<Detection> detections_;
  PerceptionTimings timings_;
  // Ground-truth scratch.
  std::vector<int> ids_;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<Eigen::Vector2d> velocities_;
  std::vector<char> visible_;
};

// Tracks as the planners' dynamic obstacles: circles of `radius` moving at
// the track's velocity, id = track id.
Obstacles TracksToObstacles(const std::vector<Track>& tracks, double radius);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_PERCEPTION_H_
