#ifndef MPTEB_SIM_SIMULATOR_H_
#define MPTEB_SIM_SIMULATOR_H_

// One episode: the robot, the people, the sensors and the perception unit
// stepped at a fixed dt, with a control period for the commands, recording
// what the metrics and the renderer need.

#include <memory>
#include <vector>

#include "framework/obstacles.h"
#include "sim/camera.h"
#include "sim/lidar.h"
#include "sim/metrics.h"
#include "sim/people.h"
#include "sim/perception.h"
#include "sim/robot.h"
#include "sim/scenario.h"
#include "sim/tracker.h"
#include "sim/world.h"

namespace mpteb {
namespace sim {

// Seconds spent in each part, summed over the episode.
struct SimulatorTimings {
  double people = 0.0;
  double lidar = 0.0;   // ray casting and the point cloud
  double camera = 0.0;  // depth rendering and boxes
  double camera_detection = 0.0;
  double lidar_detection = 0.0;  // static removal and clustering
  double tracking = 0.0;
  double bookkeeping = 0.0;  // collisions, log
};

class Simulator {
 public:
  enum class End { kRunning, kGoal, kTimeout, kCollision };

  explicit Simulator(Scenario scenario);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Advances one control period with the command held (CHECKs !done()).
  // Sensors run at their rates; perception once at the period's end.
  void Step(double cmd_v, double cmd_omega);
  bool done() const { return end_ != End::kRunning; }
  End end() const { return end_; }
  double time() const { return time_; }

  const Scenario& scenario() const { return scenario_; }
  const World& world() const { return scenario_.world; }
  // Opens or closes a door during the episode (people re-plan); false when
  // no door has that name.
  bool SetDoorOpen(const std::string& name, bool open);

  const RobotState& robot() const { return robot_.state(); }
  const std::vector<Person>& people() const { return crowd_->people(); }
  const Crowd& crowd() const { return *crowd_; }

  // Perception output at time(): tracks (ground truth or simulated, per the
  // scenario), the last cycle's detections.
  const std::vector<Track>& tracks() const { return perception_->tracks(); }
  const std::vector<Detection>& detections() const {
    return perception_->detections();
  }
  // Tracks as the planners' dynamic obstacles (see TracksToObstacles).
  Obstacles TrackObstacles(double radius) const;

  // Last sensor outputs.
  const LidarScan& lidar_scan() const { return scan_; }
  const pcl::PointCloud<pcl::PointXYZ>& lidar_cloud() const;
  const CameraFrame& camera_frame() const { return frame_; }

  const EpisodeLog& log() const { return log_; }
  EpisodeMetrics Metrics() const;
  PerceptionQuality perception_quality() const {
    return perception_->quality();
  }
  SimulatorTimings timings() const;

 private:
  struct Clouds;
  void RunSensors(bool force);
  void RunPerception();
  void Record();
  void CheckCollisions();
  void UpdateBodies();
  void SaveVelocities();

  Scenario scenario_;
  Robot robot_;
  std::unique_ptr<Crowd> crowd_;
  std::unique_ptr<Lidar> lidar_;
  std::unique_ptr<RgbdCamera> camera_;
  std::unique_ptr<Perception> perception_;
  std::unique_ptr<Clouds> clouds_;
  std::mt19937_64 sensor_rng_;
  int steps_per_control_ = 2;
  long step_ = 0;
  double time_ = 0.0;
  double next_lidar_ = 0.0;
  double next_camera_ = 0.0;
  bool new_scan_ = false;
  bool new_frame_ = false;
  End end_ = End::kRunning;
  LidarScan scan_;
  CameraFrame frame_;
  std::vector<Body> bodies_;
  std::vector<TruthPerson> truth_;
  std::vector<char> in_contact_;  // per person
  std::vector<double> contact_end_;  // per person, s; -inf: never touched
  std::vector<Eigen::Vector2d> pre_step_velocities_;
  std::vector<char> pre_step_active_;  // per person
  Eigen::Vector2d pre_step_robot_velocity_ = Eigen::Vector2d::Zero();
  bool world_contact_ = false;
  EpisodeLog log_;
  SimulatorTimings timings_;
};

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_SIMULATOR_H_
