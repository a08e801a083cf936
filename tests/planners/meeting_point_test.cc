#include "planners/meeting_point.h"

#include <cmath>

#include "gtest/gtest.h"
#include "tests/planners/test_people.h"

namespace mpteb {
namespace {

TEST(MeetingPoint, HeadOnMeetHalfWay) {
  // Robot at 1 m/s from the origin toward (10, 0), person at 1 m/s from
  // (10, 0) toward it: they meet at (5, 0) after 5 s.
  const MeetingPoint m =
      FindMeetingPoint(ConstantVelocityPerson(-1, {10.0, 0.0}, {-1.0, 0.0}),
                       {{0.0, 0.0}, {10.0, 0.0}}, 1.0, 1.0, 0.5, 8.0);
  EXPECT_NEAR(m.t, 5.0, 1e-9);
  EXPECT_NEAR(m.robot.x(), 5.0, 1e-9);
  EXPECT_NEAR(m.person.x(), 5.0, 1e-9);
  EXPECT_NEAR(m.distance, 0.0, 1e-9);
}

TEST(MeetingPoint, FollowsTheRouteAroundACorner) {
  // Route (0,0) -> (2,0) -> (2,5) at 1 m/s; a person standing at (2, 3)
  // is reached after 2 + 3 = 5 m.
  const MeetingPoint m = FindMeetingPoint(
      ConstantVelocityPerson(-1, {2.0, 3.0}, {0.0, 0.0}),
      {{0.0, 0.0}, {2.0, 0.0}, {2.0, 5.0}}, 1.0, 1.0, 0.5, 8.0);
  EXPECT_NEAR(m.t, 5.0, 1e-9);
  EXPECT_NEAR(m.robot.x(), 2.0, 1e-9);
  EXPECT_NEAR(m.robot.y(), 3.0, 1e-9);
  EXPECT_NEAR(m.distance, 0.0, 1e-9);
}

TEST(MeetingPoint, AcceleratesFromRest) {
  // From rest at 0.5 m/s^2 to 1 m/s: s = 0.25 t^2 up to t = 2 (1 m), then
  // 1 + (t - 2); a person standing at (3, 0) is reached at t = 4.
  const MeetingPoint m =
      FindMeetingPoint(ConstantVelocityPerson(-1, {3.0, 0.0}, {0.0, 0.0}),
                       {{0.0, 0.0}, {10.0, 0.0}}, 0.0, 1.0, 0.5, 8.0);
  EXPECT_NEAR(m.t, 4.0, 1e-9);
  EXPECT_NEAR(m.robot.x(), 3.0, 1e-9);
  // A start speed above the limit counts as the limit.
  const MeetingPoint fast =
      FindMeetingPoint(ConstantVelocityPerson(-1, {3.0, 0.0}, {0.0, 0.0}),
                       {{0.0, 0.0}, {10.0, 0.0}}, 5.0, 1.0, 0.5, 8.0);
  EXPECT_NEAR(fast.t, 3.0, 1e-9);
}

TEST(MeetingPoint, StopsAtTheEndOfTheRouteAndWithinTheHorizon) {
  // The route ends at (2, 0); the person stands beyond it: the first time
  // the robot is at the end.
  const MeetingPoint end =
      FindMeetingPoint(ConstantVelocityPerson(-1, {5.0, 0.0}, {0.0, 0.0}),
                       {{0.0, 0.0}, {2.0, 0.0}}, 1.0, 1.0, 0.5, 8.0);
  EXPECT_NEAR(end.t, 2.0, 1e-9);
  EXPECT_NEAR(end.distance, 3.0, 1e-9);
  // A horizon shorter than the meeting: the closest within it (its end).
  const MeetingPoint cut =
      FindMeetingPoint(ConstantVelocityPerson(-1, {10.0, 0.0}, {-1.0, 0.0}),
                       {{0.0, 0.0}, {10.0, 0.0}}, 1.0, 1.0, 0.5, 3.0);
  EXPECT_NEAR(cut.t, 3.0, 1e-9);
  EXPECT_NEAR(cut.distance, 4.0, 1e-9);
}

TEST(MeetingPoint, UsesTheWeightedMeanOfTheSamples) {
  // Two futures of a person standing at (4, +-1), weights 3:1: the mean
  // stands at (4, 0.5).
  PredictedPerson p;
  p.position = {4.0, 0.0};
  p.times = {1.0, 2.0};
  p.samples = {{{4.0, 1.0}, {4.0, 1.0}}, {{4.0, -1.0}, {4.0, -1.0}}};
  p.weights = {0.75, 0.25};
  EXPECT_NEAR(p.MeanPositionAt(2.0, 2).y(), 0.5, 1e-12);
  EXPECT_NEAR(p.MeanPositionAt(2.0, 1).y(), 1.0, 1e-12);  // the first only
  const MeetingPoint m =
      FindMeetingPoint(p, {{0.0, 0.0}, {10.0, 0.0}}, 1.0, 1.0, 0.5, 8.0);
  EXPECT_NEAR(m.t, 4.0, 1e-9);
  EXPECT_NEAR(m.person.y(), 0.5, 1e-9);
  // Weights that sum to 0: the plain mean.
  p.weights = {0.0, 0.0};
  EXPECT_NEAR(p.MeanPositionAt(2.0, 2).y(), 0.0, 1e-12);
}

TEST(MeetingPoint, FiniteAtDegenerateRoutes) {
  const PredictedPerson p = ConstantVelocityPerson(-1, {1.0, 1.0}, {0.0, 0.0});
  // One point: a robot standing there.
  const MeetingPoint one =
      FindMeetingPoint(p, {{0.0, 0.0}}, 1.0, 1.0, 0.5, 5.0);
  EXPECT_NEAR(one.t, 0.0, 1e-12);
  EXPECT_NEAR(one.distance, std::sqrt(2.0), 1e-12);
  // Repeated points and a robot that may not move.
  const MeetingPoint repeated = FindMeetingPoint(
      p, {{0.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}}, 0.0, 0.0, 0.0, 5.0);
  EXPECT_TRUE(std::isfinite(repeated.distance));
  EXPECT_NEAR(repeated.robot.x(), 0.0, 1e-12);
  const MeetingPoint moving = FindMeetingPoint(
      p, {{0.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}}, 1.0, 1.0, 0.5, 5.0);
  EXPECT_NEAR(moving.robot.x(), 1.0, 1e-9);
  EXPECT_NEAR(moving.distance, 1.0, 1e-9);
}

}  // namespace
}  // namespace mpteb
