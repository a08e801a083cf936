#include "sim/camera.h"

#include <cmath>

#include "gtest/gtest.h"
#include "sim/detection.h"

namespace mpteb {
namespace sim {
namespace {

Body PersonAt(double x, double y, int id) {
  Body b;
  b.position = Eigen::Vector2d(x, y);
  b.radius = 0.3;
  b.height = 1.75;
  b.id = id;
  return b;
}

World BackWall() {
  World world;
  world.AddObstacle(Obstacle::Segment(7.0, -20.0, 7.0, 20.0));
  return world;
}

TEST(CameraTest, DefaultsGiveThePapersFieldOfView) {
  EXPECT_NEAR(CameraOptions().HorizontalFovDeg(), 87.0, 0.05);
}

TEST(CameraTest, DepthImageOfWallAndPerson) {
  CameraOptions options;
  options.depth_noise = 0.0;
  RgbdCamera camera(options, 1);
  CameraFrame frame;
  camera.Render(BackWall(), {PersonAt(3.0, 0.0, 4)}, Eigen::Vector3d::Zero(),
                0.0, nullptr, &frame);
  ASSERT_EQ(frame.depth.type(), CV_32F);
  ASSERT_EQ(frame.depth.cols, 640);
  ASSERT_EQ(frame.depth.rows, 480);
  // Centre pixel: the person's front, 2.7 m (depth along the optical axis).
  EXPECT_NEAR(frame.depth.at<float>(240, 320), 2.7, 0.01);
  // Left part of the image, mid-height: the wall at 7 m.
  EXPECT_NEAR(frame.depth.at<float>(240, 40), 7.0, 1e-4);
  // Top rows: above the 2.5 m wall, nothing (NaN).  The wall top at 7 m is
  // at row cy - (2.5 - 0.5) * fy / 7 = 143.
  EXPECT_TRUE(std::isnan(frame.depth.at<float>(100, 40)));
  EXPECT_FALSE(std::isnan(frame.depth.at<float>(150, 40)));
  ASSERT_EQ(frame.boxes.size(), 1u);
  const BoundingBox& box = frame.boxes[0];
  EXPECT_EQ(box.person_id, 4);
  EXPECT_NEAR(0.5 * (box.x_min + box.x_max), options.cx, 3.0);
  // Feet at row cy + 0.5 * fy / z and head at cy - 1.25 * fy / z, z the
  // nearest depth (2.7 m).
  EXPECT_NEAR(box.y_max, options.cy + 0.5 * options.fy / 2.7, 2.0);
  EXPECT_NEAR(box.y_min, options.cy - 1.25 * options.fy / 2.7, 2.0);
  EXPECT_NEAR(box.visible_fraction, 1.0, 1e-9);
}

TEST(CameraTest, PersonThreeMetresAheadIsDetectedWithinTenCentimetres) {
  CameraOptions options;  // noise on: depth 0.001 z^2, boxes 2 px
  RgbdCamera camera(options, 9);
  CameraDetector detector{CameraDetectorOptions()};
  std::mt19937_64 rng(4);
  // Robot at (1, 2) facing 30 degrees; the person 3 m ahead along the axis
  // and a second one 3 m ahead, 1 m to the left.
  const Eigen::Vector3d pose(1.0, 2.0, M_PI / 6);
  const Eigen::Vector2d forward(std::cos(pose.z()), std::sin(pose.z()));
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const Eigen::Vector2d a = pose.head<2>() + 3.0 * forward;
  const Eigen::Vector2d b = pose.head<2>() + 3.0 * forward + 1.0 * left;
  for (int trial = 0; trial < 10; ++trial) {
    CameraFrame frame;
    camera.Render(World(), {PersonAt(a.x(), a.y(), 1), PersonAt(b.x(), b.y(), 2)},
                  pose, 0.0, &rng, &frame);
    std::vector<Detection> detections;
    detector.Detect(frame, options, &detections);
    ASSERT_EQ(detections.size(), 2u);
    for (const Detection& d : detections) {
      const double error = std::min((d.position - a).norm(), (d.position - b).norm());
      EXPECT_LT(error, 0.1);
    }
  }
}

// Eq. 1 with f_x (the paper's f_y is a typo): with non-square pixels the
// lateral position is still right.
TEST(CameraTest, LateralPositionUsesFx) {
  CameraOptions options;
  options.fy = 2.0 * options.fx;
  options.depth_noise = 0.0;
  options.box_noise_px = 0.0;
  RgbdCamera camera(options, 1);
  CameraDetector detector{CameraDetectorOptions()};
  CameraFrame frame;
  camera.Render(World(), {PersonAt(3.0, 1.2, 1)}, Eigen::Vector3d::Zero(), 0.0,
                nullptr, &frame);
  std::vector<Detection> detections;
  detector.Detect(frame, options, &detections);
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_NEAR(detections[0].position.x(), 3.0, 0.05);
  EXPECT_NEAR(detections[0].position.y(), 1.2, 0.05);
}

TEST(CameraTest, PersonOutsideTheFieldOfViewIsNotDetected) {
  CameraOptions options;
  RgbdCamera camera(options, 1);
  CameraDetector detector{CameraDetectorOptions()};
  std::mt19937_64 rng(4);
  CameraFrame frame;
  // 50 degrees to the left (the half field of view is 43.5), behind, and
  // beyond the maximum depth.
  camera.Render(World(),
                {PersonAt(3.0 * std::cos(0.87), 3.0 * std::sin(0.87), 1),
                 PersonAt(-3.0, 0.0, 2), PersonAt(12.0, 0.0, 3)},
                Eigen::Vector3d::Zero(), 0.0, &rng, &frame);
  EXPECT_TRUE(frame.boxes.empty());
  EXPECT_TRUE(frame.visible_ids.empty());
  std::vector<Detection> detections;
  detector.Detect(frame, options, &detections);
  EXPECT_TRUE(detections.empty());
  // Half in view at the edge: a truncated box, rejected by the detector.
  camera.Render(World(), {PersonAt(3.0 * std::cos(0.76), 3.0 * std::sin(0.76), 1)},
                Eigen::Vector3d::Zero(), 0.0, nullptr, &frame);
  ASSERT_EQ(frame.boxes.size(), 1u);
  EXPECT_TRUE(frame.boxes[0].truncated);
  detections.clear();
  detector.Detect(frame, options, &detections);
  EXPECT_TRUE(detections.empty());
}

TEST(CameraTest, OccludedPersonIsNotBoxedButPartlyOccludedIs) {
  CameraOptions options;
  RgbdCamera camera(options, 1);
  CameraFrame frame;
  // Person 2 right behind person 1; person 3 behind a wall.
  World world;
  world.AddObstacle(Obstacle::Segment(2.0, -3.0, 2.0, -1.0));
  camera.Render(world,
                {PersonAt(2.0, 0.0, 1), PersonAt(4.0, 0.0, 2),
                 PersonAt(4.0, -2.5, 3), PersonAt(4.0, 0.7, 4)},
                Eigen::Vector3d::Zero(), 0.0, nullptr, &frame);
  std::vector<int> ids;
  for (const BoundingBox& b : frame.boxes) ids.push_back(b.person_id);
  EXPECT_NE(std::find(ids.begin(), ids.end(), 1), ids.end());
  EXPECT_EQ(std::find(ids.begin(), ids.end(), 2), ids.end());
  EXPECT_EQ(std::find(ids.begin(), ids.end(), 3), ids.end());
  // Person 4 is half hidden by person 1: boxed with a visible fraction < 1.
  const auto it = std::find(ids.begin(), ids.end(), 4);
  ASSERT_NE(it, ids.end());
  const double fraction = frame.boxes[it - ids.begin()].visible_fraction;
  EXPECT_GT(fraction, 0.3);
  EXPECT_LT(fraction, 0.95);
}

TEST(CameraTest, FusionPairsCameraAndLidar) {
  CameraOptions camera;
  FusionOptions options;
  std::vector<Detection> cam(2);
  cam[0].position = Eigen::Vector2d(3.0, 0.0);
  cam[1].position = Eigen::Vector2d(4.0, 2.0);
  std::vector<Detection> lidar(3);
  lidar[0].position = Eigen::Vector2d(3.1, 0.0);   // pairs with cam[0]
  lidar[1].position = Eigen::Vector2d(5.0, -1.0);  // in view, unconfirmed
  lidar[2].position = Eigen::Vector2d(-3.0, 0.0);  // behind: kept
  for (Detection& d : lidar) d.source = Detection::Source::kLidar;
  std::vector<Detection> fused;
  FuseDetections(cam, lidar, camera, Eigen::Vector3d::Zero(), options, &fused);
  ASSERT_EQ(fused.size(), 3u);
  EXPECT_EQ(fused[0].source, Detection::Source::kFused);
  EXPECT_NEAR(fused[0].position.x(), 0.3 * 3.0 + 0.7 * 3.1, 1e-12);
  EXPECT_EQ(fused[1].source, Detection::Source::kCamera);
  EXPECT_EQ(fused[2].source, Detection::Source::kLidar);
  EXPECT_DOUBLE_EQ(fused[2].position.x(), -3.0);
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
