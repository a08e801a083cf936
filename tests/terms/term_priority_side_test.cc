#include "terms/term_priority_side.h"

#include <cmath>

#include "gtest/gtest.h"
#include "tests/terms/term_test_util.h"

namespace mpteb {
namespace {

using testing::AddTerm;
using testing::Scene;
using testing::TestBand;
using testing::Walker;

// A person 3 m ahead walking at the robot.
SocialScene HeadOn() { return Scene({Walker(1, {3.0, 0.1}, {-0.8, 0.0})}); }

TEST(PrioritySideTerm, OnPosesFacingAnOncomingPerson) {
  // Poses 1-4 at x = 0.4 .. 1.6 and 0.8 .. 3.2 s; the person, from 5 m,
  // 3.96, 2.92, 1.88 and 0.84 m ahead of them.
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.8);
  AddTerm("priority_side", "{}", Scene({Walker(1, {5.0, 0.1}, {-0.8, 0.0})}),
          &band);
  EXPECT_EQ(band.Count("priority_side"), 4);
  EXPECT_GT(band.SquaredError("priority_side"), 0.0);
  // Within a range of 2 m: the last two.
  AddTerm("priority_side", "{range: 2}",
          Scene({Walker(1, {5.0, 0.1}, {-0.8, 0.0})}), &band);
  EXPECT_EQ(band.Count("priority_side"), 2);
  // Walking away from the robot: not oncoming.
  AddTerm("priority_side", "{}", Scene({Walker(1, {3.0, 0.1}, {0.8, 0.0})}),
          &band);
  EXPECT_EQ(band.Count("priority_side"), 0);
}

TEST(PrioritySideTerm, WeightIsDeltaMpTimesItsOwn) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.8);
  SocialScene scene = HeadOn();
  scene.delta_mp = 2.0;
  AddTerm("priority_side", "{weight: 3}", scene, &band);
  ASSERT_GT(band.Count("priority_side"), 0);
  EXPECT_DOUBLE_EQ(band.graph.edges()[0]->weights()[0], 6.0);
}

TEST(PrioritySideTerm, WhileReversingGatesBackingPoses) {
  // A band that backs away from the person, facing them.
  TestBand band({0, 0}, {-2, 0}, 6, 0.0, 0.5);
  AddTerm("priority_side", "{}", HeadOn(), &band);
  EXPECT_EQ(band.Count("priority_side"), 0);
  AddTerm("priority_side", "{while_reversing: true}", HeadOn(), &band);
  EXPECT_GT(band.Count("priority_side"), 0);
  EXPECT_GT(band.SquaredError("priority_side"), 0.0);
}

TEST(PrioritySideTerm, FrameOfThePersonIgnoresTheBandsHeadings) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.8);
  AddTerm("priority_side", "{}", HeadOn(), &band);
  const int edges = band.Count("priority_side");
  const double robot_cost = band.SquaredError("priority_side");
  ASSERT_GT(edges, 0);
  AddTerm("priority_side", "{frame: person}", HeadOn(), &band);
  EXPECT_EQ(band.Count("priority_side"), edges);
  // Facing the person head-on the two frames agree.
  const double person_cost = band.SquaredError("priority_side");
  EXPECT_NEAR(person_cost, robot_cost, 1e-12);
  // Turned 0.3 rad to the right, the robot frame sees the person further to
  // the left (cheaper); across the person's walking direction nothing moved.
  for (int i = 1; i + 1 < static_cast<int>(band.poses.size()); ++i) {
    band.poses[i]->Set(band.poses[i]->x(), band.poses[i]->y(), -0.3);
  }
  AddTerm("priority_side", "{}", HeadOn(), &band);
  EXPECT_LT(band.SquaredError("priority_side"), robot_cost - 0.1);
  AddTerm("priority_side", "{frame: person}", HeadOn(), &band);
  EXPECT_NEAR(band.SquaredError("priority_side"), person_cost, 1e-12);
}

TEST(PrioritySideTerm, TrafficSideFlipsTheSide) {
  // The person 0.1 m to the robot's left: on the right-hand traffic's
  // passing side but 0.7 m short of the margin; for left-hand traffic on
  // the wrong side, which costs more.
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.8);
  AddTerm("priority_side", "{}", HeadOn(), &band);
  const double right = band.SquaredError("priority_side");
  SocialScene left = HeadOn();
  left.traffic_side = -1;
  AddTerm("priority_side", "{}", left, &band);
  EXPECT_GT(band.SquaredError("priority_side"), right);
}

TEST(PriorityRoom, IsTheOffsetTheWallLeavesUpToTheMargin) {
  const RobotFootprint disc = RobotFootprint::Circular(0.2);
  const Eigen::Vector2d down(0.0, -1.0);
  const Obstacles wall = {Obstacle::Segment(-10.0, -1.1, 10.0, -1.1)};
  // Centre at y >= -1.1 + 0.2 + 0.5 = -0.4, from a person at y = 0.32: 0.72
  // m, in 0.05 m steps 0.7.
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, down, 0.0, 0.8, wall, disc, 0.5), 0.7,
              1e-9);
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, down, 0.0, 0.5, wall, disc, 0.5), 0.5,
              1e-9);
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, down, 0.0, 0.8, {}, disc, 0.5), 0.8,
              1e-9);
  // Away from the wall the room is the margin.
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, -down, 0.0, 0.8, wall, disc, 0.5), 0.8,
              1e-9);
  // A person walking along the wall leaves none.
  EXPECT_EQ(PriorityRoom({0.0, -0.5}, down, 0.0, 0.8, wall, disc, 0.5), 0.0);
  // Moving obstacles do not count.
  Obstacles moving = {Obstacle::Circle(0.0, -0.2, 0.3)};
  moving[0].velocity = {1.0, 0.0};
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, down, 0.0, 0.8, moving, disc, 0.5), 0.8,
              1e-9);
}

// In a 2.2 m corridor the margin asked is what the wall leaves beside the
// oncoming person, and there is no term where it leaves nothing.
TEST(PrioritySideTerm, MarginWithinWallsIsTheRoomBesideThePerson) {
  const Obstacles walls = {Obstacle::Segment(-10.0, -1.1, 20.0, -1.1),
                           Obstacle::Segment(-10.0, 1.1, 20.0, 1.1)};
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.8);
  SocialScene scene = Scene({Walker(1, {3.0, 0.32}, {-0.8, 0.0})});
  scene.obstacles = &walls;
  auto term = AddTerm("priority_side", "{}", scene, &band);
  const auto& room = static_cast<const PrioritySideTerm*>(term.get())->room();
  ASSERT_EQ(room.size(), 1u);
  EXPECT_NEAR(room[0].front(), 0.7, 1e-9);
  EXPECT_EQ(room[0].size(), 61u);  // 0 .. 6 s in 0.1 s steps
  EXPECT_GT(band.Count("priority_side"), 0);
  const double limited = band.SquaredError("priority_side");
  AddTerm("priority_side", "{margin_within_walls: false}", scene, &band);
  EXPECT_GT(band.SquaredError("priority_side"), limited);

  scene.people = {Walker(1, {3.0, -0.5}, {-0.8, 0.0})};  // along our wall
  AddTerm("priority_side", "{}", scene, &band);
  EXPECT_EQ(band.Count("priority_side"), 0);
}

}  // namespace
}  // namespace mpteb
