#include "sim/lidar.h"

#include <cmath>
#include <limits>

#include "framework/geometry.h"
#include "glog/logging.h"
#include "pcl/point_cloud.h"
#include "pcl/point_types.h"

namespace mpteb {
namespace sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

Lidar::Lidar(const LidarOptions& options) : options_(options) {
  CHECK_GT(options_.beams, 0);
  CHECK_GT(options_.range_max, options_.range_min);
  const double fov = options_.fov_deg * M_PI / 180.0;
  const bool full_circle = options_.fov_deg >= 360.0 - 1e-9;
  angle_min_ = -0.5 * fov;
  angle_increment_ = full_circle || options_.beams == 1
                         ? fov / options_.beams
                         : fov / (options_.beams - 1);
  if (full_circle) angle_min_ = -M_PI;
  cos_.resize(options_.beams);
  sin_.resize(options_.beams);
  for (int i = 0; i < options_.beams; ++i) {
    const double a = angle_min_ + i * angle_increment_;
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
}

void Lidar::Scan(const World& world, const std::vector<Body>& bodies,
                 const Eigen::Vector3d& sensor_pose, double stamp,
                 std::mt19937_64* rng, LidarScan* scan) {
  const Eigen::Vector2d origin = sensor_pose.head<2>();
  const double range_max = options_.range_max;
  // Everything relative to the sensor once per scan; far primitives dropped.
  edges_.clear();
  for (const World::Edge& edge : world.edges()) {
    const double d = PointSegmentDistance(origin.x(), origin.y(), edge.a.x(),
                                          edge.a.y(), edge.b.x(), edge.b.y());
    if (d > range_max) continue;
    const Eigen::Vector2d w = edge.a - origin;
    const Eigen::Vector2d e = edge.b - edge.a;
    edges_.push_back({w, e, Cross(w, e)});
  }
  discs_.clear();
  auto add_disc = [&](const Eigen::Vector2d& centre, double radius, int id) {
    const Eigen::Vector2d w = centre - origin;
    if (w.norm() - radius > range_max) return;
    discs_.push_back({w, w.squaredNorm() - radius * radius, id});
  };
  for (const World::Disc& disc : world.discs()) {
    add_disc(disc.centre, disc.radius, LidarScan::kWorld);
  }
  for (const Body& body : bodies) add_disc(body.position, body.radius, body.id);

  scan->stamp = stamp;
  scan->angle_min = angle_min_;
  scan->angle_increment = angle_increment_;
  scan->ranges.resize(options_.beams);
  scan->hit_ids.resize(options_.beams);
  const double cy = std::cos(sensor_pose.z());
  const double sy = std::sin(sensor_pose.z());
  std::normal_distribution<double> noise(0.0, options_.noise_std);
  for (int i = 0; i < options_.beams; ++i) {
    const Eigen::Vector2d dir(cy * cos_[i] - sy * sin_[i],
                              sy * cos_[i] + cy * sin_[i]);
    double best = kInf;
    int id = LidarScan::kNothing;
    for (const RelEdge& edge : edges_) {
      const double denom = Cross(dir, edge.e);
      if (std::abs(denom) < 1e-14) continue;
      const double t = edge.w_cross_e / denom;
      if (t < 0.0 || t >= best) continue;
      const double s = Cross(edge.w, dir) / denom;
      if (s < 0.0 || s > 1.0) continue;
      best = t;
      id = LidarScan::kWorld;
    }
    for (const RelDisc& disc : discs_) {
      const double along = disc.w.dot(dir);
      if (along <= 0.0) continue;
      const double disc2 = along * along - disc.c;
      if (disc2 < 0.0) continue;
      const double t = disc.c <= 0.0 ? 0.0 : along - std::sqrt(disc2);
      if (t < best) {
        best = t;
        id = disc.id;
      }
    }
    if (best <= range_max && rng != nullptr && options_.noise_std > 0.0) {
      best += noise(*rng);
    }
    if (!(best >= options_.range_min && best <= range_max)) {
      best = kInf;
      id = LidarScan::kNothing;
    }
    scan->ranges[i] = static_cast<float>(best);
    scan->hit_ids[i] = id;
  }
}

void Lidar::ToCloud(const LidarScan& scan,
                    pcl::PointCloud<pcl::PointXYZ>* cloud,
                    std::vector<int>* point_ids) {
  cloud->clear();
  if (point_ids != nullptr) point_ids->clear();
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (!std::isfinite(r)) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    cloud->push_back(pcl::PointXYZ(static_cast<float>(r * std::cos(a)),
                                   static_cast<float>(r * std::sin(a)), 0.0f));
    if (point_ids != nullptr) point_ids->push_back(scan.hit_ids[i]);
  }
}

}  // namespace sim
}  // namespace mpteb
