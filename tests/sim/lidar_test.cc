#include "sim/lidar.h"

#include <cmath>

#include "gtest/gtest.h"
#include "pcl/point_cloud.h"
#include "pcl/point_types.h"
#include "sim/lidar_detector.h"

namespace mpteb {
namespace sim {
namespace {

World WallAtX(double x) {
  World world;
  world.AddObstacle(Obstacle::Segment(x, -10.0, x, 10.0));
  return world;
}

int BeamAt(const LidarScan& scan, double angle) {
  return static_cast<int>(std::lround((angle - scan.angle_min) / scan.angle_increment));
}

TEST(LidarTest, BeamHitsWallAtTheRightRange) {
  const World world = WallAtX(4.0);
  LidarOptions options;
  options.noise_std = 0.0;
  Lidar lidar(options);
  LidarScan scan;
  lidar.Scan(world, {}, Eigen::Vector3d(0.0, 0.0, 0.0), 0.0, nullptr, &scan);
  ASSERT_EQ(scan.ranges.size(), 360u);
  EXPECT_NEAR(scan.ranges[BeamAt(scan, 0.0)], 4.0, 1e-5);
  EXPECT_NEAR(scan.ranges[BeamAt(scan, 30.0 * M_PI / 180)], 4.0 / std::cos(M_PI / 6), 1e-5);
  EXPECT_EQ(scan.hit_ids[BeamAt(scan, 0.0)], LidarScan::kWorld);
  // At 70 degrees the wall is 11.7 m away: beyond the 8 m range.
  EXPECT_TRUE(std::isinf(scan.ranges[BeamAt(scan, 70.0 * M_PI / 180)]));
  EXPECT_EQ(scan.hit_ids[BeamAt(scan, 70.0 * M_PI / 180)], LidarScan::kNothing);
  // Behind (the first beam is at -pi): nothing.
  EXPECT_EQ(BeamAt(scan, -M_PI), 0);
  EXPECT_TRUE(std::isinf(scan.ranges[0]));
}

TEST(LidarTest, SensorPoseRotatesTheScanAndPeopleOccludeWalls) {
  const World world = WallAtX(4.0);
  LidarOptions options;
  options.noise_std = 0.0;
  Lidar lidar(options);
  LidarScan scan;
  // Sensor at (1, 0) facing +y: the wall (+x) is at -90 degrees.
  Body person;
  person.position = Eigen::Vector2d(1.0, 2.0);  // straight ahead, 2 m
  person.radius = 0.3;
  person.id = 7;
  lidar.Scan(world, {person}, Eigen::Vector3d(1.0, 0.0, M_PI / 2), 0.0, nullptr, &scan);
  EXPECT_NEAR(scan.ranges[BeamAt(scan, -M_PI / 2)], 3.0, 1e-5);
  EXPECT_NEAR(scan.ranges[BeamAt(scan, 0.0)], 1.7, 1e-5);
  EXPECT_EQ(scan.hit_ids[BeamAt(scan, 0.0)], 7);

  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<int> ids;
  Lidar::ToCloud(scan, &cloud, &ids);
  ASSERT_EQ(cloud.size(), ids.size());
  int person_points = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (ids[i] != 7) continue;
    ++person_points;
    // Sensor frame: the person is ahead on +x.
    EXPECT_GT(cloud[i].x, 1.6f);
    EXPECT_LT(std::abs(cloud[i].y), 0.31f);
  }
  EXPECT_GE(person_points, 8);  // 2 * asin(0.3 / 2) = 17 degrees
}

TEST(LidarTest, RangeNoiseHasTheConfiguredSpread) {
  const World world = WallAtX(4.0);
  LidarOptions options;
  options.noise_std = 0.02;
  options.fov_deg = 20.0;
  options.beams = 21;
  Lidar lidar(options);
  std::mt19937_64 rng(3);
  LidarScan scan;
  double sum = 0.0;
  double sq = 0.0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    lidar.Scan(world, {}, Eigen::Vector3d::Zero(), 0.0, &rng, &scan);
    const double e = scan.ranges[10] - 4.0;  // the middle beam, angle 0
    sum += e;
    sq += e * e;
    ++n;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sq / n), 0.02, 0.004);
}

TEST(LidarDetectorTest, ClustersPeopleAndRemovesTheMap) {
  World world = WallAtX(4.0);
  LidarOptions options;
  options.noise_std = 0.0;
  options.beams = 720;
  Lidar lidar(options);
  std::vector<Body> people(2);
  people[0].position = Eigen::Vector2d(2.0, 1.0);
  people[0].id = 1;
  people[1].position = Eigen::Vector2d(-1.0, -2.5);
  people[1].id = 2;
  LidarScan scan;
  const Eigen::Vector3d pose(0.0, 0.0, 0.3);
  lidar.Scan(world, people, pose, 0.0, nullptr, &scan);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  Lidar::ToCloud(scan, &cloud);
  LidarDetector detector{LidarDetectorOptions()};
  std::vector<Detection> detections;
  detector.Detect(cloud, pose, &world, &detections);
  ASSERT_EQ(detections.size(), 2u);
  for (const Body& b : people) {
    double best = 1e9;
    for (const Detection& d : detections) best = std::min(best, (d.position - b.position).norm());
    EXPECT_LT(best, 0.05);
  }
  // Without the map removal the wall's points are too wide for a person,
  // but occlusion cuts it into pieces that are not: more detections.
  LidarDetectorOptions keep;
  keep.remove_static = false;
  LidarDetector raw(keep);
  detections.clear();
  raw.Detect(cloud, pose, &world, &detections);
  EXPECT_GE(detections.size(), 2u);
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
