#include "sim/detection.h"

#include <algorithm>
#include <cmath>

#include "glog/logging.h"
#include "sim/assignment.h"

namespace mpteb {
namespace sim {

bool CameraDetector::Locate(const BoundingBox& box, const CameraFrame& frame,
                            const CameraOptions& camera,
                            Eigen::Vector2d* position) {
  if (options_.reject_truncated && box.truncated) return false;
  const cv::Mat& depth = frame.depth;
  CHECK_EQ(depth.type(), CV_32F);
  const double w = box.x_max - box.x_min;
  const double h = box.y_max - box.y_min;
  const double uc = box.x_min + 0.5 * w;
  const double vc = box.y_min + 0.5 * h;
  const double half_w = 0.5 * options_.depth_window * w;
  const double half_h = 0.5 * options_.depth_window * h;
  const int u0 = std::max(0, static_cast<int>(std::floor(uc - half_w)));
  const int u1 = std::min(depth.cols - 1, static_cast<int>(std::ceil(uc + half_w)));
  const int v0 = std::max(0, static_cast<int>(std::floor(vc - half_h)));
  const int v1 = std::min(depth.rows - 1, static_cast<int>(std::ceil(vc + half_h)));
  depths_.clear();
  for (int v = v0; v <= v1; ++v) {
    const float* row = depth.ptr<float>(v);
    for (int u = u0; u <= u1; ++u) {
      if (std::isfinite(row[u])) depths_.push_back(row[u]);
    }
  }
  if (static_cast<int>(depths_.size()) < options_.min_valid_pixels) return false;
  auto middle = depths_.begin() + depths_.size() / 2;
  std::nth_element(depths_.begin(), middle, depths_.end());
  const double d = *middle;
  // Eq. 1, camera frame: forward = d, lateral (to the right) as above.
  const double lateral = (uc - camera.cx) * d / camera.fx;
  const double forward = d;
  const double ray = std::hypot(forward, lateral);
  const double scale = (ray + options_.person_radius) / ray;
  const double f = forward * scale;
  const double r = lateral * scale;
  if (std::hypot(f, r) > options_.max_range) return false;
  const double c = std::cos(frame.pose.z());
  const double s = std::sin(frame.pose.z());
  // World = camera position + f * forward_dir + r * right_dir, where
  // right_dir = (sin yaw, -cos yaw).
  *position = Eigen::Vector2d(frame.pose.x() + f * c + r * s,
                              frame.pose.y() + f * s - r * c);
  return true;
}

void CameraDetector::Detect(const CameraFrame& frame,
                            const CameraOptions& camera,
                            std::vector<Detection>* detections) {
  for (const BoundingBox& box : frame.boxes) {
    Detection detection;
    detection.source = Detection::Source::kCamera;
    if (Locate(box, frame, camera, &detection.position)) {
      detections->push_back(detection);
    }
  }
}

void FuseDetections(const std::vector<Detection>& camera_detections,
                    const std::vector<Detection>& lidar_detections,
                    const CameraOptions& camera,
                    const Eigen::Vector3d& camera_pose,
                    const FusionOptions& options,
                    std::vector<Detection>* fused) {
  fused->clear();
  const int rows = static_cast<int>(camera_detections.size());
  const int cols = static_cast<int>(lidar_detections.size());
  const double forbidden = 1e18;
  std::vector<double> cost(static_cast<size_t>(rows) * cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double d = (camera_detections[i].position -
                        lidar_detections[j].position).norm();
      cost[i * cols + j] = d <= options.distance ? d : forbidden;
    }
  }
  const std::vector<int> match = SolveAssignment(cost, rows, cols, forbidden);
  std::vector<char> lidar_used(cols, 0);
  for (int i = 0; i < rows; ++i) {
    Detection d = camera_detections[i];
    if (match[i] >= 0) {
      lidar_used[match[i]] = 1;
      d.position = options.camera_weight * d.position +
                   (1.0 - options.camera_weight) *
                       lidar_detections[match[i]].position;
      d.source = Detection::Source::kFused;
    }
    fused->push_back(d);
  }
  const double half_fov = 0.5 * camera.HorizontalFovDeg() * M_PI / 180.0;
  for (int j = 0; j < cols; ++j) {
    if (lidar_used[j]) continue;
    const Eigen::Vector2d rel = lidar_detections[j].position - camera_pose.head<2>();
    const double bearing =
        std::atan2(rel.y(), rel.x()) - camera_pose.z();
    const double wrapped = std::atan2(std::sin(bearing), std::cos(bearing));
    const bool in_view =
        std::abs(wrapped) < half_fov && rel.norm() < camera.max_depth;
    if (!in_view || options.keep_unconfirmed_lidar) {
      fused->push_back(lidar_detections[j]);
    }
  }
}

}  // namespace sim
}  // namespace mpteb
