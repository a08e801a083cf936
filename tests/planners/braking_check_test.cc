#include "planners/braking_check.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace mpteb {
namespace {

PredictedPerson Person(int id, double x, double y, double vx, double vy) {
  PredictedPerson p;
  p.id = id;
  p.position = {x, y};
  p.velocity = {vx, vy};
  p.radius = 0.3;
  return p;
}

// Robot radius 0.2, braking at 0.5 m/s^2 after 0.1 s, margin 0.1: contact +
// margin is 0.6 m between centres.
BrakingCheckParams Params() { return BrakingCheckParams(); }

const Pose2d kOrigin{0.0, 0.0, 0.0};

TEST(CommandCanBrake, NobodyAroundPassesAnyCommand) {
  EXPECT_TRUE(CommandCanBrake(kOrigin, 1.0, 1.0, 0.5, {}, Params()));
  const BrakingLimit limit =
      LimitForBraking(kOrigin, 1.0, 1.0, 0.5, {}, Params());
  EXPECT_EQ(limit.person_id, -1);
  EXPECT_EQ(limit.v, 1.0);
  EXPECT_EQ(limit.omega, 0.5);
}

TEST(CommandCanBrake, AStandingPersonWithinTheBrakingDistanceFails) {
  // At 0.9 m/s the robot covers 0.09 m in the period and 0.81 m braking
  // (v^2 / 2a): it ends 0.9 m on, so a person standing 1.4 m ahead would
  // be 0.5 m away (< 0.6) and one 1.6 m ahead 0.7 m away.
  EXPECT_FALSE(CommandCanBrake(kOrigin, 0.9, 0.9, 0.0,
                               {Person(1, 1.4, 0.0, 0.0, 0.0)}, Params()));
  EXPECT_TRUE(CommandCanBrake(kOrigin, 0.9, 0.9, 0.0,
                              {Person(1, 1.6, 0.0, 0.0, 0.0)}, Params()));
  // Beside the path, 0.65 m from it: never closer than 0.6.
  EXPECT_TRUE(CommandCanBrake(kOrigin, 0.9, 0.9, 0.0,
                              {Person(1, 1.2, 0.65, 0.0, 0.0)}, Params()));
}

TEST(LimitForBraking, TakesTheLargestStepThatPassesAndNamesThePerson) {
  // At 0.8 m/s, 1.35 m behind a standing person: braking now ends 0.62 m
  // on (0.73 m from them), holding 0.8 for the period 0.70 m on (0.65 m);
  // 0.9 or more accelerates to 0.85 and ends 0.78 m on (0.57 m < 0.6).
  const std::vector<PredictedPerson> people = {Person(7, 1.35, 0.0, 0.0, 0.0)};
  const BrakingLimit limit =
      LimitForBraking(kOrigin, 0.8, 1.0, 0.2, people, Params());
  EXPECT_EQ(limit.person_id, 7);
  EXPECT_DOUBLE_EQ(limit.distance, 1.35);
  EXPECT_STREQ(limit.bearing, "ahead");
  EXPECT_NEAR(limit.v, 0.8, 1e-12);
  // Same curvature.
  EXPECT_NEAR(limit.omega, 0.16, 1e-12);
  EXPECT_TRUE(
      CommandCanBrake(kOrigin, 0.8, limit.v, limit.omega, people, Params()));
  EXPECT_FALSE(CommandCanBrake(kOrigin, 0.8, 0.9, 0.18, people, Params()));
}

TEST(LimitForBraking, TooLateToBrakeCommandsZero) {
  // 0.9 m/s with a person 0.9 m ahead: braking now still ends 0.81 m on.
  const BrakingLimit limit = LimitForBraking(
      kOrigin, 0.9, 0.9, 0.1, {Person(3, 0.9, 0.0, 0.0, 0.0)}, Params());
  EXPECT_EQ(limit.person_id, 3);
  EXPECT_EQ(limit.v, 0.0);
  EXPECT_EQ(limit.omega, 0.0);
}

TEST(CommandCanBrake, APersonWalkingIntoAStandingRobotIsNotTheRobots) {
  // The robot does not move: whatever the person does, it never moves
  // toward them.
  EXPECT_TRUE(CommandCanBrake(kOrigin, 0.0, 0.0, 0.3,
                              {Person(1, 0.7, 0.0, -1.0, 0.0)}, Params()));
  // Nor when it drives away from a person closing in from behind.
  EXPECT_TRUE(CommandCanBrake(kOrigin, 0.5, 0.5, 0.0,
                              {Person(1, -0.7, 0.0, 1.0, 0.0)}, Params()));
}

TEST(CommandCanBrake, ReversingLooksBehind) {
  // Reversing at 0.2 m/s covers 0.02 m in the period and 0.035 m braking.
  const std::vector<PredictedPerson> behind = {Person(2, -0.64, 0.0, 0.0, 0.0)};
  EXPECT_FALSE(CommandCanBrake(kOrigin, -0.2, -0.2, 0.0, behind, Params()));
  const BrakingLimit limit =
      LimitForBraking(kOrigin, -0.2, -0.2, 0.0, behind, Params());
  EXPECT_EQ(limit.person_id, 2);
  EXPECT_STREQ(limit.bearing, "behind");
  EXPECT_GT(limit.v, -0.2);
  EXPECT_LE(limit.v, 0.0);
  // Reversing away from a person ahead passes.
  EXPECT_TRUE(CommandCanBrake(kOrigin, -0.2, -0.2, 0.0,
                              {Person(2, 0.64, 0.0, 0.0, 0.0)}, Params()));
}

TEST(CommandCanBrake, APersonCrossingMayStopInTheLane) {
  // A person 0.6 m to the left of the lane, 1.2 m ahead, crossing it at
  // 1.5 m/s: at constant velocity they are past before the robot (0.8 m/s,
  // 0.70 m to stand) gets there, but if they stop in the lane the robot
  // ends 0.50 m from them; too late to brake, so the command is zero.
  const PredictedPerson crossing = Person(4, 1.2, 0.6, 0.0, -1.5);
  EXPECT_FALSE(CommandCanBrake(kOrigin, 0.8, 0.8, 0.0, {crossing}, Params()));
  // Walking away from the lane they cannot be in it.
  EXPECT_TRUE(CommandCanBrake(kOrigin, 0.8, 0.8, 0.0,
                              {Person(4, 1.2, 0.6, 0.0, 1.5)}, Params()));
  const BrakingLimit limit =
      LimitForBraking(kOrigin, 0.8, 0.8, 0.0, {crossing}, Params());
  EXPECT_STREQ(limit.bearing, "ahead");
  EXPECT_EQ(limit.v, 0.0);
}

TEST(CommandCanBrake, DegenerateInputsStayFinite) {
  // A person on the robot's centre and no period.
  BrakingCheckParams params = Params();
  params.period = 0.0;
  const BrakingLimit on_top = LimitForBraking(
      kOrigin, 0.5, 0.5, 0.0, {Person(5, 0.0, 0.0, 0.0, 0.0)}, params);
  EXPECT_EQ(on_top.v, 0.0);
  EXPECT_TRUE(std::isfinite(on_top.distance));
  // A command without speed but turning: nothing moves.
  EXPECT_TRUE(CommandCanBrake(kOrigin, 0.0, 0.0, 0.5,
                              {Person(5, 0.3, 0.0, 0.0, 0.0)}, params));
  // One step: the command or zero.
  params.steps = 1;
  const BrakingLimit one = LimitForBraking(
      kOrigin, 0.9, 1.0, 0.0, {Person(6, 1.0, 0.0, 0.0, 0.0)}, params);
  EXPECT_EQ(one.v, 0.0);
}

}  // namespace
}  // namespace mpteb
