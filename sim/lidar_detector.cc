#include "sim/lidar_detector.h"

#include <cmath>

#include "glog/logging.h"
#include "pcl/point_cloud.h"
#include "pcl/point_types.h"
#include "pcl/search/brute_force.h"
#include "pcl/search/kdtree.h"
#include "pcl/segmentation/extract_clusters.h"

namespace mpteb {
namespace sim {

struct LidarDetector::Impl {
  pcl::PointCloud<pcl::PointXYZ>::Ptr dynamic{new pcl::PointCloud<pcl::PointXYZ>};
  // FLANN's k-d tree costs a few microseconds per query (an OpenMP region
  // each); after static removal a scan has a few dozen points, where a
  // brute-force search is an order of magnitude faster.
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree{new pcl::search::KdTree<pcl::PointXYZ>};
  pcl::search::BruteForce<pcl::PointXYZ>::Ptr brute{
      new pcl::search::BruteForce<pcl::PointXYZ>};
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  std::vector<pcl::PointIndices> clusters;
};

LidarDetector::LidarDetector(const LidarDetectorOptions& options)
    : options_(options), impl_(std::make_unique<Impl>()) {
  CHECK_GT(options_.cluster_tolerance, 0.0);
  CHECK_GE(options_.min_points, 1);
  CHECK_GE(options_.max_points, options_.min_points);
  impl_->extraction.setClusterTolerance(options_.cluster_tolerance);
  impl_->extraction.setMinClusterSize(options_.min_points);
  impl_->extraction.setMaxClusterSize(options_.max_points);
}

LidarDetector::~LidarDetector() = default;

int LidarDetector::last_dynamic_points() const {
  return static_cast<int>(impl_->dynamic->size());
}

void LidarDetector::Detect(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                           const Eigen::Vector3d& sensor_pose,
                           const World* world,
                           std::vector<Detection>* detections) {
  const double c = std::cos(sensor_pose.z());
  const double s = std::sin(sensor_pose.z());
  // Cluster in the world frame so the static test and the output share it.
  pcl::PointCloud<pcl::PointXYZ>& dynamic = *impl_->dynamic;
  dynamic.clear();
  for (const pcl::PointXYZ& p : cloud) {
    const Eigen::Vector2d w(sensor_pose.x() + c * p.x - s * p.y,
                            sensor_pose.y() + s * p.x + c * p.y);
    if (options_.remove_static && world != nullptr &&
        world->Distance(w) < options_.static_margin) {
      continue;
    }
    dynamic.push_back(pcl::PointXYZ(static_cast<float>(w.x()),
                                    static_cast<float>(w.y()), 0.0f));
  }
  if (static_cast<int>(dynamic.size()) < options_.min_points) return;
  if (static_cast<int>(dynamic.size()) <= options_.brute_force_below) {
    impl_->brute->setInputCloud(impl_->dynamic);
    impl_->extraction.setSearchMethod(impl_->brute);
  } else {
    impl_->tree->setInputCloud(impl_->dynamic);
    impl_->extraction.setSearchMethod(impl_->tree);
  }
  impl_->extraction.setInputCloud(impl_->dynamic);
  impl_->clusters.clear();
  impl_->extraction.extract(impl_->clusters);
  const Eigen::Vector2d origin = sensor_pose.head<2>();
  for (const pcl::PointIndices& cluster : impl_->clusters) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (int index : cluster.indices) {
      centroid += Eigen::Vector2d(dynamic[index].x, dynamic[index].y);
    }
    centroid /= static_cast<double>(cluster.indices.size());
    double extent = 0.0;
    for (int index : cluster.indices) {
      const Eigen::Vector2d p(dynamic[index].x, dynamic[index].y);
      extent = std::max(extent, (p - centroid).norm());
    }
    const double width = 2.0 * extent;
    if (width < options_.min_width || width > options_.max_width) continue;
    const Eigen::Vector2d ray = centroid - origin;
    const double range = ray.norm();
    if (range < 1e-6 || range > options_.max_range) continue;
    Detection d;
    d.source = Detection::Source::kLidar;
    d.position = centroid + (M_PI / 4.0) * options_.person_radius * ray / range;
    detections->push_back(d);
  }
}

}  // namespace sim
}  // namespace mpteb
