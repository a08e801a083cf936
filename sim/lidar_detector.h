#ifndef MPTEB_SIM_LIDAR_DETECTOR_H_
#define MPTEB_SIM_LIDAR_DETECTOR_H_

// People from a LiDAR cloud: points explained by the known static map are
// removed, the rest clustered with PCL's Euclidean cluster extraction and
// the clusters of a person's size kept.

#include <memory>
#include <vector>

#include "Eigen/Core"
#include "sim/detection.h"
#include "sim/lidar.h"
#include "sim/world.h"

namespace mpteb {
namespace sim {

struct LidarDetectorOptions {
  double cluster_tolerance = 0.2;  // m, neighbour distance in a cluster
  int min_points = 3;
  int max_points = 200;
  double min_width = 0.05;  // m, cluster extent
  double max_width = 1.2;   // m
  // The cluster centroid lies on the visible arc; the centre is
  // pi / 4 * radius further along the ray for a circle of this radius.
  double person_radius = 0.3;
  // Drop points within static_margin of the map's obstacles (the robot
  // knows the map and its pose).
  bool remove_static = true;
  double static_margin = 0.15;
  double max_range = 8.0;  // m
  // Clouds up to this size are searched by brute force, larger ones with a
  // k-d tree (the clusters are the same).
  int brute_force_below = 200;
};

class LidarDetector {
 public:
  explicit LidarDetector(const LidarDetectorOptions& options);
  ~LidarDetector();

  // `cloud` in the sensor frame, `sensor_pose` the sensor's world (x, y,
  // yaw); `world` (may be null) for static-point removal.  Appends to
  // *detections.
  void Detect(const pcl::PointCloud<pcl::PointXYZ>& cloud,
              const Eigen::Vector3d& sensor_pose, const World* world,
              std::vector<Detection>* detections);

  // Points left after static removal in the last Detect call.
  int last_dynamic_points() const;

 private:
  struct Impl;
  LidarDetectorOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_LIDAR_DETECTOR_H_
