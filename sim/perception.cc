#include "sim/perception.h"

#include <chrono>

#include "glog/logging.h"

namespace mpteb {
namespace sim {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since)
      .count();
}

}  // namespace

Perception::Perception(const PerceptionOptions& options,
                       const CameraOptions& camera, const World* world)
    : options_(options), camera_(camera), world_(world),
      camera_detector_(options.camera),
      lidar_detector_(std::make_unique<LidarDetector>(options.lidar)),
      tracker_(options.tracker),
      ground_truth_(options.tracker.history_period,
                    options.tracker.history_length),
      evaluator_(options.match_distance) {}

Perception::~Perception() = default;

const std::vector<Track>& Perception::tracks() const {
  return options_.mode == PerceptionOptions::Mode::kGroundTruth
             ? ground_truth_.tracks()
             : tracker_.tracks();
}

void Perception::Update(const PerceptionInput& input,
                        const std::vector<TruthPerson>& truth) {
  using Clock = std::chrono::steady_clock;
  detections_.clear();
  if (options_.mode == PerceptionOptions::Mode::kGroundTruth) {
    ids_.clear();
    positions_.clear();
    velocities_.clear();
    visible_.clear();
    for (const TruthPerson& p : truth) {
      ids_.push_back(p.id);
      positions_.push_back(p.position);
      velocities_.push_back(p.velocity);
      visible_.push_back((p.position - input.robot_position).norm() <=
                         options_.ground_truth_range);
    }
    ground_truth_.Update(input.stamp, ids_, positions_, velocities_, visible_);
    evaluator_.AddTracks(ground_truth_.tracks(), truth);
    return;
  }
  const bool use_camera = options_.detector != PerceptionOptions::Detector::kLidar;
  const bool use_lidar = options_.detector != PerceptionOptions::Detector::kCamera;
  camera_detections_.clear();
  lidar_detections_.clear();
  if (use_camera && input.camera != nullptr) {
    const auto start = Clock::now();
    camera_detector_.Detect(*input.camera, camera_, &camera_detections_);
    timings_.camera_detection += Seconds(start);
  }
  if (use_lidar && input.cloud != nullptr) {
    const auto start = Clock::now();
    lidar_detector_->Detect(*input.cloud, input.lidar_pose, world_,
                            &lidar_detections_);
    timings_.lidar_detection += Seconds(start);
  }
  if (options_.detector == PerceptionOptions::Detector::kFusion &&
      input.camera != nullptr && input.cloud != nullptr) {
    FuseDetections(camera_detections_, lidar_detections_, camera_,
                   input.camera->pose, options_.fusion, &detections_);
  } else {
    detections_ = camera_detections_;
    detections_.insert(detections_.end(), lidar_detections_.begin(),
                       lidar_detections_.end());
  }
  const auto start = Clock::now();
  tracker_.Update(input.stamp, detections_);
  timings_.tracking += Seconds(start);
  if (input.camera != nullptr || input.cloud != nullptr) {
    evaluator_.AddDetections(detections_, truth);
  }
  evaluator_.AddTracks(tracker_.tracks(), truth);
}

Obstacles TracksToObstacles(const std::vector<Track>& tracks, double radius) {
  CHECK_GT(radius, 0.0);
  Obstacles obstacles;
  obstacles.reserve(tracks.size());
  for (const Track& t : tracks) {
    Obstacle o = Obstacle::Circle(t.position.x(), t.position.y(), radius);
    o.velocity = t.velocity;
    o.id = t.id;
    obstacles.push_back(std::move(o));
  }
  return obstacles;
}

}  // namespace sim
}  // namespace mpteb
