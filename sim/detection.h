#ifndef MPTEB_SIM_DETECTION_H_
#define MPTEB_SIM_DETECTION_H_

// Person detections in the world frame: from the camera's bounding boxes
// and depth (the paper's eq. 1) and the fusion with LiDAR detections.

#include <vector>

#include "Eigen/Core"
#include "sim/camera.h"

namespace mpteb {
namespace sim {

struct Detection {
  enum class Source { kCamera, kLidar, kFused };
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // world frame, m
  Source source = Source::kCamera;
};

struct CameraDetectorOptions {
  // Added along the viewing ray to go from the visible surface to the
  // person's centre, m.
  double person_radius = 0.3;
  // The median depth is taken over the central part of the box: this
  // fraction of its width and of its height.
  double depth_window = 0.5;
  // Boxes cut by the image border give a biased centre.
  bool reject_truncated = true;
  double max_range = 8.0;  // m, detections farther are dropped
  int min_valid_pixels = 10;  // finite depths in the window
};

class CameraDetector {
 public:
  explicit CameraDetector(const CameraDetectorOptions& options)
      : options_(options) {}

  // One detection per usable box of the frame, appended to *detections.
  void Detect(const CameraFrame& frame, const CameraOptions& camera,
              std::vector<Detection>* detections);

  // Eq. 1 for one box: lateral = (x_min + (x_max - x_min) / 2 - c_x) d / f_x
  // (the paper's f_y is a typo), forward = d, d the median depth in the
  // window; then the person's radius along the ray.  False when unusable.
  bool Locate(const BoundingBox& box, const CameraFrame& frame,
              const CameraOptions& camera, Eigen::Vector2d* position);

 private:
  CameraDetectorOptions options_;
  std::vector<float> depths_;
};

struct FusionOptions {
  double distance = 0.5;  // m, camera and LiDAR detections of one person
  // Weight of the camera position in a fused pair (LiDAR is more precise).
  double camera_weight = 0.3;
  // LiDAR detections inside the camera's view that the camera did not
  // confirm are dropped unless this is set.
  bool keep_unconfirmed_lidar = false;
};

// Pairs camera and LiDAR detections (optimal assignment within
// options.distance) into kFused detections; unpaired camera detections are
// kept, unpaired LiDAR ones are kept outside the camera's view (or always,
// with keep_unconfirmed_lidar).  `camera_pose` is the camera's world (x, y,
// yaw) for the view test.
void FuseDetections(const std::vector<Detection>& camera_detections,
                    const std::vector<Detection>& lidar_detections,
                    const CameraOptions& camera,
                    const Eigen::Vector3d& camera_pose,
                    const FusionOptions& options,
                    std::vector<Detection>* fused);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_DETECTION_H_
