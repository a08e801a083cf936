#include "sim/world.h"

#include <cmath>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/sim/test_util.h"

namespace mpteb {
namespace sim {
namespace {

using ::testing::HasSubstr;

TEST(WorldTest, RayPrimitives) {
  const Eigen::Vector2d o(0, 0);
  const Eigen::Vector2d x(1, 0);
  EXPECT_NEAR(RaySegment(o, x, {2, -1}, {2, 1}), 2.0, 1e-12);
  EXPECT_TRUE(std::isinf(RaySegment(o, x, {2, 0.5}, {2, 1})));
  EXPECT_TRUE(std::isinf(RaySegment(o, x, {-2, -1}, {-2, 1})));
  EXPECT_NEAR(RayCircle(o, x, {5, 0}, 1.0), 4.0, 1e-12);
  EXPECT_NEAR(RayCircle(o, x, {5, 0.6}, 1.0), 5.0 - 0.8, 1e-12);
  EXPECT_TRUE(std::isinf(RayCircle(o, x, {5, 1.5}, 1.0)));
  EXPECT_DOUBLE_EQ(RayCircle(o, x, {0.5, 0}, 1.0), 0.0);  // inside
}

TEST(WorldTest, DoorsOpenAndClose) {
  World world;
  Door door;
  door.name = "d";
  door.a = Eigen::Vector2d(2, -1);
  door.b = Eigen::Vector2d(2, 1);
  world.AddDoor(door);
  EXPECT_EQ(world.obstacles().size(), 1u);
  EXPECT_NEAR(world.RayCast({0, 0}, {1, 0}, 10), 2.0, 1e-12);
  EXPECT_FALSE(world.LineOfSight({0, 0}, {4, 0}));
  ASSERT_TRUE(world.SetDoorOpen("d", true));
  EXPECT_TRUE(world.obstacles().empty());
  EXPECT_TRUE(std::isinf(world.RayCast({0, 0}, {1, 0}, 10)));
  EXPECT_TRUE(world.LineOfSight({0, 0}, {4, 0}));
  EXPECT_FALSE(world.SetDoorOpen("nope", true));
}

TEST(WorldTest, ParsesEveryShape) {
  const YAML::Node node = YAML::Load(R"(
wall_height: 2.0
segments: [{a: [0, 0], b: [1, 0]}]
walls: [{points: [[0, 5], [5, 5], [5, 10]], thickness: 0.2}]
boxes: [{min: [10, 10], max: [11, 12]}]
polygons: [{points: [[20, 0], [21, 0], [20, 1]]}]
circles: [{center: [30, 0], radius: 0.5}]
doors: [{name: d1, a: [40, 0], b: [40, 1], open: false},
        {name: d2, a: [50, 0], b: [50, 1], open: true}]
)");
  const World world = ParseWorld(YamlMap(node, "w.yaml"), ".");
  // 1 segment + 2 wall boxes + 1 box + 1 polygon + 1 circle + closed door.
  EXPECT_EQ(world.obstacles().size(), 7u);
  EXPECT_DOUBLE_EQ(world.wall_height(), 2.0);
  EXPECT_NEAR(world.Distance({10.5, 9.0}), 1.0, 1e-12);
  EXPECT_NEAR(world.Distance({30, 2}), 1.5, 1e-12);
  // The thick wall: 0.1 m either side of its centre line.
  EXPECT_NEAR(world.Distance({2.5, 5.5}), 0.4, 1e-12);
  EXPECT_EQ(world.doors().size(), 2u);
}

TEST(WorldTest, BadShapesNameFileAndKey) {
  auto parse = [](const std::string& text) {
    ParseWorld(YamlMap(YAML::Load(text), "bad_world.yaml"), ".");
  };
  try {
    parse("circles: [{center: [0, 0], radius: -1}]");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad_world.yaml: key 'circles[0].radius'"));
  }
  try {
    parse("boxes: [{min: [0, 0], max: [-1, 1]}]");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'boxes[0].max'"));
  }
  try {
    parse("polygons: [{points: [[0, 0], [1, 1]]}]");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'polygons[0].points'"));
  }
  try {
    parse("segmnets: []");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'segmnets': unknown key (did you mean 'segments'?)"));
  }
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
