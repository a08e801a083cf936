#include "sim/occupancy_map.h"

#include <algorithm>
#include <cmath>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "sim/world.h"
#include "tests/sim/test_util.h"

namespace mpteb {
namespace sim {
namespace {

using ::testing::HasSubstr;

void BoundsOf(const Obstacle& o, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  *lo = Eigen::Vector2d::Constant(1e9);
  *hi = Eigen::Vector2d::Constant(-1e9);
  for (const Eigen::Vector2d& p : o.points) {
    *lo = lo->cwiseMin(p);
    *hi = hi->cwiseMax(p);
  }
}

// 100 x 80 cells of 5 cm, origin (-1, -2); a block of occupied cells in
// columns 20..39 and rows 10..29 (image rows from the top).  In the world:
// x in [-1 + 20 * 0.05, -1 + 40 * 0.05] = [0, 1],
// y in [-2 + (80 - 30) * 0.05, -2 + (80 - 10) * 0.05] = [0.5, 1.5].
std::string WriteBlockMap(const ScopedTempDir& dir, bool negate) {
  cv::Mat image(80, 100, CV_8U, cv::Scalar(negate ? 0 : 254));
  image(cv::Rect(20, 10, 20, 20)).setTo(cv::Scalar(negate ? 255 : 0));
  // An unknown (grey, 205; 50 when negated) patch is not occupied.
  image(cv::Rect(70, 50, 10, 10)).setTo(cv::Scalar(negate ? 50 : 205));
  EXPECT_TRUE(cv::imwrite(dir.Path("map.pgm"), image));
  return dir.Write("map.yaml",
                   std::string("image: map.pgm\nresolution: 0.05\n"
                               "origin: [-1.0, -2.0, 0.0]\noccupied_thresh: 0.65\n"
                               "free_thresh: 0.196\nnegate: ") +
                       (negate ? "1" : "0") + "\n");
}

TEST(OccupancyMapTest, BoxesAreAtTheCellsPlace) {
  ScopedTempDir dir;
  for (bool negate : {false, true}) {
    const OccupancyGrid grid = LoadOccupancyGrid(WriteBlockMap(dir, negate));
    EXPECT_EQ(cv::countNonZero(grid.occupied), 400);
    const Obstacles obstacles = OccupancyGridToObstacles(grid, MapConversion::kBoxes);
    ASSERT_EQ(obstacles.size(), 1u);
    EXPECT_EQ(obstacles[0].type, Obstacle::Type::kPolygon);
    Eigen::Vector2d lo, hi;
    BoundsOf(obstacles[0], &lo, &hi);
    EXPECT_NEAR(lo.x(), 0.0, 1e-9);
    EXPECT_NEAR(hi.x(), 1.0, 1e-9);
    EXPECT_NEAR(lo.y(), 0.5, 1e-9);
    EXPECT_NEAR(hi.y(), 1.5, 1e-9);
  }
}

TEST(OccupancyMapTest, ContoursAreAtTheCellsPlace) {
  ScopedTempDir dir;
  const OccupancyGrid grid = LoadOccupancyGrid(WriteBlockMap(dir, false));
  const Obstacles obstacles = OccupancyGridToObstacles(grid, MapConversion::kContours);
  ASSERT_EQ(obstacles.size(), 1u);
  EXPECT_EQ(obstacles[0].type, Obstacle::Type::kPolygon);
  Eigen::Vector2d lo, hi;
  BoundsOf(obstacles[0], &lo, &hi);
  EXPECT_NEAR(lo.x(), 0.0, 0.01);
  EXPECT_NEAR(hi.x(), 1.0, 0.01);
  EXPECT_NEAR(lo.y(), 0.5, 0.01);
  EXPECT_NEAR(hi.y(), 1.5, 0.01);
  World world;
  world.AddObstacles(obstacles);
  EXPECT_DOUBLE_EQ(world.Distance({0.5, 1.0}), 0.0);
  EXPECT_NEAR(world.Distance({2.0, 1.0}), 1.0, 0.01);
}

TEST(OccupancyMapTest, RoomWallsBecomeSegmentsWithAFreeInside) {
  OccupancyGrid grid;
  grid.resolution = 0.1;
  grid.origin = Eigen::Vector3d(0, 0, 0);
  grid.occupied = cv::Mat::zeros(50, 60, CV_8U);
  // Walls two cells thick: columns 5..54, rows 5..44, hollow inside.
  grid.occupied(cv::Rect(5, 5, 50, 40)).setTo(cv::Scalar(255));
  grid.occupied(cv::Rect(7, 7, 46, 36)).setTo(cv::Scalar(0));
  World world;
  world.AddObstacles(OccupancyGridToObstacles(grid, MapConversion::kContours));
  for (const Obstacle& o : world.obstacles()) EXPECT_EQ(o.type, Obstacle::Type::kSegment);
  // Free inside: x in [0.7, 5.3], y in [0.7, 4.3]; the centre (3.0, 2.5) is
  // 1.8 m from the nearest inner face.
  EXPECT_NEAR(world.Distance({3.0, 2.5}), 1.8, 0.06);
  // A ray from the centre hits the inner face of the right wall at x 5.3.
  EXPECT_NEAR(world.RayCast({3.0, 2.5}, {1, 0}, 10.0), 2.3, 0.06);
  World boxes;
  boxes.AddObstacles(OccupancyGridToObstacles(grid, MapConversion::kBoxes));
  EXPECT_NEAR(boxes.RayCast({3.0, 2.5}, {1, 0}, 10.0), 2.3, 1e-9);
}

TEST(OccupancyMapTest, RotatedOrigin) {
  OccupancyGrid grid;
  grid.resolution = 1.0;
  grid.origin = Eigen::Vector3d(10, 0, M_PI / 2);
  grid.occupied = cv::Mat::zeros(1, 3, CV_8U);
  grid.occupied.at<uint8_t>(0, 2) = 255;  // local x in [2, 3], y in [0, 1]
  const Obstacles o = OccupancyGridToObstacles(grid, MapConversion::kBoxes);
  ASSERT_EQ(o.size(), 1u);
  Eigen::Vector2d lo, hi;
  BoundsOf(o[0], &lo, &hi);
  // Rotated a quarter turn about (10, 0): x in [9, 10], y in [2, 3].
  EXPECT_NEAR(lo.x(), 9.0, 1e-9);
  EXPECT_NEAR(hi.x(), 10.0, 1e-9);
  EXPECT_NEAR(lo.y(), 2.0, 1e-9);
  EXPECT_NEAR(hi.y(), 3.0, 1e-9);
}

TEST(OccupancyMapTest, WorldYamlLoadsTheMapAndBadMapsAreRejected) {
  ScopedTempDir dir;
  WriteBlockMap(dir, false);
  const std::string world_path =
      dir.Write("world.yaml", "map: map.yaml\nmap_conversion: boxes\n");
  const World world = LoadWorld(world_path);
  ASSERT_EQ(world.obstacles().size(), 1u);
  EXPECT_DOUBLE_EQ(world.Distance({0.5, 1.0}), 0.0);

  const std::string bad_image = dir.Write(
      "bad.yaml", "image: missing.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  try {
    LoadOccupancyGrid(bad_image);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad_image + ": key 'image': cannot read image"));
  }
  const std::string not_an_image = dir.Write("junk.png", "this is not a PNG");
  const std::string junk = dir.Write(
      "junk.yaml", "image: junk.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  EXPECT_THROW(LoadOccupancyGrid(junk), InputError);
  const std::string bad_key = dir.Write(
      "key.yaml", "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegat: 1\n");
  try {
    LoadOccupancyGrid(bad_key);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'negat': unknown key (did you mean 'negate'?)"));
  }
  const std::string bad_resolution = dir.Write(
      "res.yaml", "image: map.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n");
  try {
    LoadOccupancyGrid(bad_resolution);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad_resolution + ": key 'resolution'"));
  }
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
