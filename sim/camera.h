#ifndef MPTEB_SIM_CAMERA_H_
#define MPTEB_SIM_CAMERA_H_

// A forward-looking RGB-D camera: a depth image of the walls (vertical, of
// the world's wall height) and the people (vertical cylinders), rendered one
// image column at a time, and the people's bounding boxes as a person
// detector would report them.

#include <random>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "opencv2/core.hpp"
#include "sim/body.h"
#include "sim/world.h"

namespace mpteb {
namespace sim {

struct CameraOptions {
  bool enabled = true;
  // On the robot: x, y, z (m), yaw (rad).  The optical axis is horizontal.
  Eigen::Vector4d pose = Eigen::Vector4d(0.0, 0.0, 0.5, 0.0);
  int width = 640;
  int height = 480;
  // Pinhole intrinsics, pixels (integer pixel centres, OpenCV convention).
  // The defaults give the paper's 87 degree horizontal field of view.
  double fx = 337.2;
  double fy = 337.2;
  double cx = 319.5;
  double cy = 239.5;
  double min_depth = 0.2;   // m; nearer is invalid (NaN)
  double max_depth = 10.0;  // m; farther is invalid (NaN)
  // Depth noise sigma = depth_noise * z^2 (m), as structured-light sensors.
  double depth_noise = 0.001;
  double rate = 10.0;  // Hz

  // The simulated person detector.
  double box_noise_px = 2.0;        // Gaussian noise on each box edge
  double miss_probability = 0.0;    // per visible person and frame
  double false_positive_rate = 0.0; // mean false boxes per frame (Poisson)
  double min_visible_fraction = 0.3;  // of the unoccluded silhouette
  int min_box_pixels = 100;         // visible pixels

  // Horizontal field of view implied by the intrinsics, degrees.
  double HorizontalFovDeg() const;
};

struct BoundingBox {
  // Pixels, inclusive.
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
  int person_id = -1;  // ground truth; -1 for a false positive
  double visible_fraction = 0.0;
  bool truncated = false;  // touches the left or right image border
};

struct CameraFrame {
  double stamp = 0.0;
  // CV_32F metres along the optical axis; NaN where nothing valid is seen
  // (REP 118).
  cv::Mat depth;
  std::vector<BoundingBox> boxes;
  // Ids of the people with at least min_box_pixels visible pixels (what a
  // perfect detector could find), for evaluation.
  std::vector<int> visible_ids;
  // Camera pose in the world (x, y, yaw) and height when rendered.
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  double z = 0.0;
};

class RgbdCamera {
 public:
  // `noise_seed` fills the table of unit normals that depth noise is drawn
  // from: each frame starts at a random offset and each row at a shifted
  // slice of it, which keeps per-pixel noise cheap.
  RgbdCamera(const CameraOptions& options, uint64_t noise_seed);

  const CameraOptions& options() const { return options_; }

  // Renders from the camera at `pose` (world x, y, yaw); noise and detector
  // errors from *rng (nullptr: none).
  void Render(const World& world, const std::vector<Body>& bodies,
              const Eigen::Vector3d& pose, double stamp, std::mt19937_64* rng,
              CameraFrame* frame);

 private:
  struct Candidate {
    double z;
    int body;
  };
  struct Silhouette {
    int u_min, u_max, v_min, v_max;
    long visible;
    long unoccluded;
  };

  CameraOptions options_;
  std::vector<double> column_a_;  // (u - cx) / fx
  std::vector<float> noise_table_;
  // Per-frame scratch: per column the wall's rows, depth and noise sigma,
  // and the people in front of it (column_people_[column_start_[u] ..
  // column_start_[u + 1])).
  std::vector<int> wall_v0_;
  std::vector<int> wall_v1_;
  std::vector<float> wall_z_;
  std::vector<float> wall_sigma_;
  std::vector<Candidate> column_people_;
  std::vector<int> column_start_;
  std::vector<Silhouette> silhouettes_;
  // Pass 3: rows of the current column painted by nearer people.
  std::vector<std::pair<int, int>> covered_;
  std::vector<uint32_t> row_noise_;
};

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_CAMERA_H_
