#ifndef MPTEB_SIM_LIDAR_H_
#define MPTEB_SIM_LIDAR_H_

// A planar LiDAR ray-cast against the world's obstacles and people (as
// circles), with Gaussian range noise.

#include <random>
#include <vector>

#include "Eigen/Core"
#include "sim/body.h"
#include "sim/world.h"

// PCL is only included where clouds are filled or clustered.
namespace pcl {
struct PointXYZ;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace mpteb {
namespace sim {

struct LidarOptions {
  bool enabled = true;
  // Sensor pose on the robot: x, y (m), yaw (rad).
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  int beams = 360;
  double fov_deg = 360.0;
  double range_min = 0.12;  // m
  double range_max = 8.0;   // m (the paper's set-up)
  double noise_std = 0.01;  // m, Gaussian range noise
  double rate = 10.0;       // Hz
};

struct LidarScan {
  // Hit ids: a person's id (>= 0), the world or nothing.
  static constexpr int kWorld = -1;
  static constexpr int kNothing = -2;

  double stamp = 0.0;
  double angle_min = 0.0;        // rad, first beam, sensor frame
  double angle_increment = 0.0;  // rad
  std::vector<float> ranges;     // m; +infinity: no return
  std::vector<int> hit_ids;      // per beam
};

class Lidar {
 public:
  explicit Lidar(const LidarOptions& options);

  const LidarOptions& options() const { return options_; }

  // One scan from the sensor at `sensor_pose` (world x, y, yaw).  Noise is
  // drawn from *rng; rng == nullptr: none.
  void Scan(const World& world, const std::vector<Body>& bodies,
            const Eigen::Vector3d& sensor_pose, double stamp,
            std::mt19937_64* rng, LidarScan* scan);

  // The returns (finite ranges) as points in the sensor frame (z = 0);
  // point_ids, when given, receives each point's hit id.
  static void ToCloud(const LidarScan& scan,
                      pcl::PointCloud<pcl::PointXYZ>* cloud,
                      std::vector<int>* point_ids = nullptr);

 private:
  LidarOptions options_;
  std::vector<double> cos_;
  std::vector<double> sin_;
  double angle_min_ = 0.0;
  double angle_increment_ = 0.0;
  // Per-scan scratch: edges and discs within range, relative to the sensor.
  struct RelEdge {
    Eigen::Vector2d w;  // a - origin
    Eigen::Vector2d e;  // b - a
    double w_cross_e;
  };
  struct RelDisc {
    Eigen::Vector2d w;  // centre - origin
    double c;           // |w|^2 - r^2
    int id;
  };
  std::vector<RelEdge> edges_;
  std::vector<RelDisc> discs_;
};

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_LIDAR_H_
