#include "planners/evasion.h"

#include <cmath>

#include "gtest/gtest.h"
#include "tests/planners/test_people.h"

namespace mpteb {
namespace {

TebConfig Limits() {
  TebConfig robot = Robot();
  robot.max_vel_x_backwards = 0.2;
  robot.acc_lim_x = 0.5;
  robot.acc_lim_theta = 0.5;
  return robot;
}

// The robot standing at the origin facing +x.
PlanRequest Standing() { return PlanRequest(); }

TEST(Evade, NobodyAroundKeepsStanding) {
  const Evasion e = Evade(Standing(), Limits(), EvasionParams());
  EXPECT_FALSE(e.evade);
  EXPECT_EQ(e.v, 0.0);
  EXPECT_EQ(e.omega, 0.0);
}

TEST(Evade, APersonPassingAtADistanceKeepsStanding) {
  PlanRequest request = Standing();
  // 1.5 m to the side: 1.0 m between the surfaces all along.
  // (Passing x = 0 at 1.15 s, between two 0.1 s samples.)
  request.people = {ConstantVelocityPerson(1, {1.5, 1.5}, {-1.3, 0.0})};
  const Evasion e = Evade(request, Limits(), EvasionParams());
  EXPECT_FALSE(e.evade);
  EXPECT_NEAR(e.standing_clearance, 1.0, 0.01);
}

TEST(Evade, StepsAsideFromAPersonWalkingIntoTheStandingRobot) {
  PlanRequest request = Standing();
  // 0.4 m to the left of the robot's line, walking past at 1.3 m/s: standing,
  // the surfaces overlap by 0.1 m as they pass (at 3 s).  (Within 1 s a
  // robot of 0.5 m/s^2 and 0.5 rad/s^2 gets nowhere sideways.)
  request.people = {ConstantVelocityPerson(4, {3.9, 0.4}, {-1.3, 0.0})};
  EvasionParams params;
  params.horizon = 3.0;
  const Evasion e = Evade(request, Limits(), params);
  EXPECT_EQ(e.person_id, 4);
  EXPECT_NEAR(e.standing_clearance, -0.1, 1e-6);
  ASSERT_TRUE(e.evade);
  EXPECT_GT(e.clearance, e.standing_clearance + params.min_gain);
  EXPECT_NEAR(e.clearance,
              RolloutClearance(request, Limits(), e.v, e.omega, 3.0), 1e-12);
  EXPECT_LE(std::abs(e.omega), Limits().max_vel_theta);
  EXPECT_GE(e.v, -Limits().max_vel_x_backwards);
  EXPECT_LE(e.v, Limits().max_vel_x);
  // Away from the person's side: to the right.
  EXPECT_LT(e.rollout.back().y, 0.0) << e.v << " " << e.omega;
  EXPECT_EQ(e.rollout.front().x, 0.0);
  // With 1.5 s to look ahead the person is not yet a threat.
  EXPECT_FALSE(Evade(request, Limits(), EvasionParams()).evade);
}

TEST(RolloutClearance, AStaticObstacleRefusesTheRollout) {
  PlanRequest request = Standing();
  request.start_v = 1.0;
  request.obstacles = {Obstacle::Segment(0.5, -1.0, 0.5, 1.0)};
  // Braking from 1 m/s takes 1 m: into the wall.
  EXPECT_LT(RolloutClearance(request, Limits(), 0.0, 0.0, 1.5), 0.0);
  request.start_v = 0.0;
  EXPECT_TRUE(std::isinf(RolloutClearance(request, Limits(), 0.0, 0.0, 1.5)));
}

TEST(RolloutClearance, FlagsARolloutThatMovesTheRobotIntoAPerson) {
  PlanRequest request = Standing();
  request.start_v = 0.5;
  // 0.1 m between the surfaces, standing: driving on moves into them.
  request.people = {ConstantVelocityPerson(1, {0.6, 0.0}, {0.0, 0.0})};
  bool approaches = false;
  RolloutClearance(request, Limits(), 0.5, 0.0, 1.5, nullptr, nullptr, 0.1,
                   &approaches);
  EXPECT_TRUE(approaches);
  // Walking into the robot faster than it drives: theirs, not the robot's.
  request.start_v = 0.2;
  request.people = {ConstantVelocityPerson(1, {0.6, 0.0}, {-1.0, 0.0})};
  RolloutClearance(request, Limits(), 0.2, 0.0, 1.5, nullptr, nullptr, 0.1,
                   &approaches);
  EXPECT_FALSE(approaches);
  // Backing away from someone standing ahead: never.
  request.start_v = 0.0;
  request.people = {ConstantVelocityPerson(1, {0.55, 0.0}, {0.0, 0.0})};
  RolloutClearance(request, Limits(), -0.2, 0.0, 1.5, nullptr, nullptr, 0.1,
                   &approaches);
  EXPECT_FALSE(approaches);
}

TEST(Evade, DoesNotStepIntoSomeoneElse) {
  PlanRequest request = Standing();
  // One person walking past 0.4 m to the left (as above), another standing
  // ahead, 0.3 m to the right: driving on would move into the second.
  request.people = {ConstantVelocityPerson(4, {3.9, 0.4}, {-1.3, 0.0}),
                    ConstantVelocityPerson(5, {0.9, -0.3}, {0.0, 0.0})};
  EvasionParams params;
  params.horizon = 3.0;
  const Evasion e = Evade(request, Limits(), params);
  ASSERT_TRUE(e.evade);
  bool approaches = true;
  RolloutClearance(request, Limits(), e.v, e.omega, 3.0, nullptr, nullptr,
                   params.margin, &approaches);
  EXPECT_FALSE(approaches);
  // Driving on would have been one that does.
  RolloutClearance(request, Limits(), 1.0, 0.0, 3.0, nullptr, nullptr,
                   params.margin, &approaches);
  EXPECT_TRUE(approaches);
}

TEST(Evade, ARobotBoxedInByWallsStands) {
  PlanRequest request = Standing();
  // Walls 0.25 m around the robot (0.05 m from its surface): every move
  // meets one.
  request.obstacles = {Obstacle::Segment(0.25, -1.0, 0.25, 1.0),
                       Obstacle::Segment(-0.25, -1.0, -0.25, 1.0),
                       Obstacle::Segment(-1.0, 0.25, 1.0, 0.25),
                       Obstacle::Segment(-1.0, -0.25, 1.0, -0.25)};
  request.people = {ConstantVelocityPerson(1, {0.55, 0.0}, {-1.0, 0.0})};
  const Evasion e = Evade(request, Limits(), EvasionParams());
  EXPECT_FALSE(e.evade);
}

TEST(Evade, DegenerateInputsStayFinite) {
  PlanRequest request = Standing();
  request.people = {ConstantVelocityPerson(1, {0.0, 0.0}, {0.0, 0.0})};
  const Evasion e = Evade(request, Limits(), EvasionParams());
  EXPECT_TRUE(std::isfinite(e.standing_clearance));
  EXPECT_TRUE(std::isfinite(e.v));
  EXPECT_TRUE(std::isfinite(e.omega));
  EvasionParams zero;
  zero.horizon = 0.0;
  EXPECT_TRUE(std::isfinite(Evade(request, Limits(), zero).standing_clearance));
}

}  // namespace
}  // namespace mpteb
