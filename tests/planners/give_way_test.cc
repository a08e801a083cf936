#include "planners/give_way.h"

#include <cmath>
#include <string>

#include "gtest/gtest.h"
#include "planners/mpteb_planner.h"
#include "tests/planners/test_people.h"

namespace mpteb {
namespace {

// Two walls along x at y = -half and y = +half, from x = -2 to 12.
Obstacles Corridor(double half) {
  return {Obstacle::Segment(-2.0, -half, 12.0, -half),
          Obstacle::Segment(-2.0, half, 12.0, half)};
}

// The paper's corridor (2.2 m wide): the robot at the origin heading +x to
// (7.5, 0), a person 6 m ahead walking toward it 0.3 m to its left.
PlanRequest CorridorRequest() {
  PlanRequest request;
  request.start = {0.0, 0.0, 0.0};
  request.goal = {7.5, 0.0, 0.0};
  request.obstacles = Corridor(1.1);
  request.people = {Walker(1, {6.0, 0.3}, {-1.0, 0.0})};
  return request;
}

TEST(FreeRoom, StopsAtTheClearanceFromAWall) {
  const Obstacles walls = Corridor(1.1);
  // From the middle toward the right wall, keeping 0.7 m: 1.1 - 0.7.
  EXPECT_NEAR(FreeRoom(walls, {0.0, 0.0}, {0.0, -1.0}, 0.7, 3.0), 0.4, 0.021);
  // At most `max`.
  EXPECT_NEAR(FreeRoom(walls, {0.0, 0.0}, {0.0, -1.0}, 0.05, 0.3), 0.3, 0.021);
  // Already too close at the start.
  EXPECT_EQ(FreeRoom(walls, {0.0, 0.0}, {0.0, -1.0}, 1.2, 3.0), 0.0);
  // Along the corridor: up to its closed end is open.
  EXPECT_NEAR(FreeRoom(walls, {0.0, 0.0}, {1.0, 0.0}, 0.7, 3.0), 3.0, 0.021);
}

TEST(FreeRoom, IgnoresDynamicObstaclesAndCannotJumpAThinWall) {
  Obstacle moving = Obstacle::Circle(0.0, -0.5, 0.2);
  moving.velocity = {1.0, 0.0};
  EXPECT_NEAR(FreeRoom({moving}, {0.0, 0.0}, {0.0, -1.0}, 0.05, 2.0), 2.0,
              0.021);
  // A segment across the ray at 0.51 m: a probe of 5 cm stops short of it.
  const Obstacles wall = {Obstacle::Segment(-1.0, -0.51, 1.0, -0.51)};
  EXPECT_NEAR(FreeRoom(wall, {0.0, 0.0}, {0.0, -1.0}, 0.05, 2.0), 0.46, 0.021);
}

TEST(GiveWay, PullsOverToTheRightInANarrowCorridor) {
  GiveWay give_way{GiveWayParams()};
  const auto spot = give_way.Update(CorridorRequest());
  ASSERT_TRUE(spot.has_value());
  // advance 3 m along the plan; 1.1 m wall - (0.2 m radius + 0.5 m).
  EXPECT_NEAR(spot->x, 3.0, 1e-9);
  EXPECT_NEAR(spot->y, -0.4, 0.021);
  EXPECT_NEAR(spot->theta, 0.0, 1e-12);
  EXPECT_EQ(give_way.person(), std::optional<int>(1));
}

TEST(GiveWay, AnUntrackedPersonWithIdMinusOneIsHeldToo) {
  PlanRequest request = CorridorRequest();
  request.people[0].id = -1;
  GiveWay give_way{GiveWayParams()};
  const auto first = give_way.Update(request);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(give_way.person(), std::optional<int>(-1));
  // The next call keeps the spot rather than choosing it again.
  request.start = {0.5, -0.1, 0.0};
  const auto second = give_way.Update(request);
  ASSERT_TRUE(second.has_value());
  EXPECT_DOUBLE_EQ(second->x, first->x);
}

TEST(GiveWay, LeftHandTrafficPullsOverToTheLeft) {
  GiveWayParams params;
  params.side = -1;
  GiveWay give_way(params);
  const auto spot = give_way.Update(CorridorRequest());
  ASSERT_TRUE(spot.has_value());
  EXPECT_NEAR(spot->y, 0.4, 0.021);
}

TEST(GiveWay, NothingWhereThereIsRoomToPass) {
  // 2.6 m wide: more than the 2.5 m that the robot and the person need.
  PlanRequest wide = CorridorRequest();
  wide.obstacles = Corridor(1.3);
  GiveWay give_way{GiveWayParams()};
  EXPECT_FALSE(give_way.Update(wide).has_value());
  EXPECT_FALSE(give_way.person().has_value());
  // An explicit width above it makes the same passage narrow.
  GiveWayParams params;
  params.width = 3.0;
  GiveWay stricter(params);
  EXPECT_TRUE(stricter.Update(wide).has_value());
}

TEST(GiveWay, OnlyForOncomingPeopleInRangeAndInThePassage) {
  GiveWay give_way{GiveWayParams()};
  PlanRequest same_way = CorridorRequest();
  same_way.people[0].velocity = {1.0, 0.0};
  EXPECT_FALSE(give_way.Update(same_way).has_value());
  PlanRequest standing = CorridorRequest();
  standing.people[0].velocity = {0.1, 0.0};
  EXPECT_FALSE(give_way.Update(standing).has_value());
  PlanRequest far = CorridorRequest();
  far.people[0].position = {9.0, 0.3};  // 9 m > range 8 m
  EXPECT_FALSE(give_way.Update(far).has_value());
  PlanRequest behind = CorridorRequest();
  behind.people[0].position = {-1.5, 0.3};
  EXPECT_FALSE(give_way.Update(behind).has_value());
  PlanRequest aside = CorridorRequest();
  aside.people[0].position = {4.0, 3.0};  // far off the plan
  EXPECT_FALSE(give_way.Update(aside).has_value());
  // None of these used the person up: the oncoming one still triggers.
  EXPECT_TRUE(give_way.Update(CorridorRequest()).has_value());
}

TEST(GiveWay, ADoorwayAheadStopsTheSpotShortOfIt) {
  // The corridor with a door frame at x = 3 (a 1.2 m opening): the spot 3
  // m ahead would be in the doorway, where there is no room to the side.
  PlanRequest request = CorridorRequest();
  request.obstacles.push_back(
      Obstacle::Polygon({{2.9, -1.1}, {3.1, -1.1}, {3.1, -0.6}, {2.9, -0.6}}));
  request.obstacles.push_back(
      Obstacle::Polygon({{2.9, 0.6}, {3.1, 0.6}, {3.1, 1.1}, {2.9, 1.1}}));
  GiveWay give_way{GiveWayParams()};
  const auto spot = give_way.Update(request);
  ASSERT_TRUE(spot.has_value());
  // At x = 2.25 the jamb's corner (2.9, -0.6) leaves 0.6 - sqrt(0.7^2 -
  // 0.65^2) = 0.34 m; at 2.5, 0.03 m (< 0.1).
  EXPECT_NEAR(spot->x, 2.25, 1e-9);
  EXPECT_NEAR(spot->y, -0.34, 0.021);
}

// A hall split by a wall at x in [2.9, 3.1] with a 1.2 m doorway (y in
// [-0.6, 0.6]); the robot at the origin heading for (7.5, 0) through it.
PlanRequest DoorwayRequest() {
  PlanRequest request = CorridorRequest();
  request.obstacles = {
      Obstacle::Polygon({{2.9, -4.0}, {3.1, -4.0}, {3.1, -0.6}, {2.9, -0.6}}),
      Obstacle::Polygon({{2.9, 0.6}, {3.1, 0.6}, {3.1, 4.0}, {2.9, 4.0}})};
  return request;
}

TEST(GiveWay, AtADoorwayWaitsShortOfItsMouthToTheSide) {
  // The person beyond the doorway, coming through it: the robot, in the
  // open, waits 1 m short of the mouth (x = 2.9 - 1), to the right, as far
  // as half the width needed (1.25 m, 2 cm steps).
  GiveWay give_way{GiveWayParams()};
  PlanRequest request = DoorwayRequest();
  const auto spot = give_way.Update(request);
  ASSERT_TRUE(spot.has_value());
  EXPECT_NEAR(spot->x, 1.9, 1e-6);
  EXPECT_NEAR(spot->y, -1.24, 0.021);
  EXPECT_EQ(give_way.person(), std::optional<int>(1));
  // No via points while waiting.
  EXPECT_TRUE(give_way.Via(request).empty());
  // The person has come through and passed: released; the band goes
  // through the doorway along the plan, by a point 0.3 m short of its mouth
  // and one 0.3 m beyond its far end (narrow from x = 2.9 to 3.1, probed
  // every 0.1 m: open again at 3.2), each until the robot is there.
  request.start = {1.9, -1.24, 0.0};
  request.people = {Walker(1, {-1.0, 0.3}, {-1.0, 0.0})};
  EXPECT_FALSE(give_way.Update(request).has_value());
  std::vector<Eigen::Vector2d> via = give_way.Via(request);
  ASSERT_EQ(via.size(), 2u);
  EXPECT_NEAR(via[0].x(), 2.6, 1e-6);
  EXPECT_NEAR(via[0].y(), 0.0, 1e-9);
  EXPECT_NEAR(via[1].x(), 3.5, 1e-6);
  request.start = {2.55, 0.0, 0.0};
  via = give_way.Via(request);
  ASSERT_EQ(via.size(), 1u);
  EXPECT_NEAR(via[0].x(), 3.5, 1e-6);
  request.start = {3.45, 0.0, 0.0};
  EXPECT_TRUE(give_way.Via(request).empty());
}

TEST(GiveWay, NotForALongPassageAheadNorNearAWall) {
  // A corridor ahead (x from 3 to 12) with the person in it: they may come
  // out of it a way the robot does not go; no spot.
  PlanRequest corridor = CorridorRequest();
  corridor.obstacles = {Obstacle::Segment(3.0, -1.1, 12.0, -1.1),
                        Obstacle::Segment(3.0, 1.1, 12.0, 1.1)};
  GiveWay give_way{GiveWayParams()};
  EXPECT_FALSE(give_way.Update(corridor).has_value());
  // The doorway with a wall 1 m beside the robot: not in the open (a
  // corridor met at an angle looks like a short narrow place); no spot.
  PlanRequest near_wall = DoorwayRequest();
  near_wall.obstacles.push_back(Obstacle::Segment(-2.0, -1.0, 2.0, -1.0));
  EXPECT_FALSE(give_way.Update(near_wall).has_value());
  // A person already through the doorway (on the robot's side): nothing
  // between them, no spot.
  PlanRequest through = DoorwayRequest();
  through.people = {Walker(1, {2.0, 0.3}, {-1.0, 0.0})};
  EXPECT_FALSE(give_way.Update(through).has_value());
}

TEST(GiveWay, KeepsItsSpotUntilThePersonHasPassed) {
  GiveWay give_way{GiveWayParams()};
  PlanRequest request = CorridorRequest();
  const auto first = give_way.Update(request);
  ASSERT_TRUE(first.has_value());
  // The robot at the spot, the person level with it: still waiting, and
  // the spot does not move.
  request.start = {3.0, -0.4, 0.0};
  request.people[0].position = {3.2, 0.3};
  const auto level = give_way.Update(request);
  ASSERT_TRUE(level.has_value());
  EXPECT_DOUBLE_EQ(level->x, first->x);
  EXPECT_DOUBLE_EQ(level->y, first->y);
  // 0.6 m behind the robot (more than passed_behind 0.5): released.
  request.people[0].position = {2.4, 0.3};
  EXPECT_FALSE(give_way.Update(request).has_value());
  EXPECT_FALSE(give_way.person().has_value());
  // The same person again ahead is not given way to twice ...
  EXPECT_FALSE(give_way.Update(CorridorRequest()).has_value());
  // ... unless the episode starts again.
  give_way.Reset();
  EXPECT_TRUE(give_way.Update(CorridorRequest()).has_value());
}

TEST(GiveWay, ReleasedWhenThePersonIsLostOrStops) {
  GiveWayParams params;
  params.lost_calls = 3;
  GiveWay give_way(params);
  ASSERT_TRUE(give_way.Update(CorridorRequest()).has_value());
  PlanRequest lost = CorridorRequest();
  lost.people.clear();
  EXPECT_TRUE(give_way.Update(lost).has_value());
  EXPECT_TRUE(give_way.Update(lost).has_value());
  EXPECT_FALSE(give_way.Update(lost).has_value());  // the third call

  GiveWay waits(params);
  ASSERT_TRUE(waits.Update(CorridorRequest()).has_value());
  PlanRequest stopped = CorridorRequest();
  stopped.people[0].velocity = {0.0, 0.0};
  EXPECT_TRUE(waits.Update(stopped).has_value());
  // Walking again resets the count.
  EXPECT_TRUE(waits.Update(CorridorRequest()).has_value());
  EXPECT_TRUE(waits.Update(stopped).has_value());
  EXPECT_TRUE(waits.Update(stopped).has_value());
  EXPECT_FALSE(waits.Update(stopped).has_value());
}

TEST(GiveWay, WaitsForBothToBeInTheSameArmOfACorner) {
  // An L-shaped corridor, 2.2 m wide: along x to (4, 0), then down along
  // -y; the person comes up the vertical arm.
  PlanRequest request;
  request.start = {1.0, 0.0, 0.0};
  request.goal = {4.0, -7.0, -M_PI / 2};
  request.global_plan = {{1.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, {4.0, -7.0, 0.0}};
  request.obstacles = {Obstacle::Segment(2.9, -8.0, 2.9, -1.1),
                       Obstacle::Segment(5.1, -8.0, 5.1, 1.1),
                       Obstacle::Segment(-2.0, 1.1, 5.1, 1.1),
                       Obstacle::Segment(-2.0, -1.1, 2.9, -1.1)};
  request.people = {Walker(1, {4.0, -4.0}, {0.0, 1.0})};
  GiveWay give_way{GiveWayParams()};
  // The corner between them is wide.
  EXPECT_FALSE(give_way.Update(request).has_value());
  // Both in the vertical arm.
  request.start = {4.0, -1.5, -M_PI / 2};
  request.global_plan = {{4.0, -1.5, 0.0}, {4.0, -7.0, 0.0}};
  request.people[0].position = {4.0, -6.0};
  const auto spot = give_way.Update(request);
  ASSERT_TRUE(spot.has_value());
  // 2.5 m along (2 m short of the person), heading -y; its right is -x,
  // where the wall at x = 2.9 leaves 1.1 - 0.7 m.
  EXPECT_NEAR(spot->x, 3.6, 0.021);
  EXPECT_NEAR(spot->y, -4.0, 1e-9);
  EXPECT_NEAR(spot->theta, -M_PI / 2, 1e-12);
}

TEST(GiveWay, ReleasedOnceThePersonIsBehindEvenTheStartOfThePlan) {
  // The person 2 m ahead when the spot is chosen: the spot is beside the
  // robot (0 m along), and the person walks on past it.  Behind is along
  // the plan as it was, extended behind its start.
  PlanRequest request = CorridorRequest();
  request.people[0].position = {2.0, 0.3};
  GiveWay give_way{GiveWayParams()};
  const auto spot = give_way.Update(request);
  ASSERT_TRUE(spot.has_value());
  EXPECT_NEAR(spot->x, 0.0, 1e-9);
  request.start = *spot;
  request.people[0].position = {-0.3, 0.3};  // 0.3 m behind
  EXPECT_TRUE(give_way.Update(request).has_value());
  request.people[0].position = {-0.6, 0.3};  // 0.6 m behind
  EXPECT_FALSE(give_way.Update(request).has_value());
}

// MptebPlanner with give_way: the band goes to the spot, the command stops
// there, and the status stays kOk.
TEST(MptebGiveWay, TheBandEndsAtTheSpotAndTheRobotWaitsThere) {
  MptebConfig config;
  config.give_way.enabled = true;
  config.base_planner = "teb";
  MptebPlanner planner(Robot(), config);
  PlanRequest request = CorridorRequest();
  PlanResult result;
  for (int i = 0; i < 5; ++i) result = planner.Plan(request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(result.reason, "giving way to person 1");
  ASSERT_FALSE(result.trajectory.empty());
  EXPECT_NEAR(result.trajectory.back().x, 3.0, 0.05);
  EXPECT_NEAR(result.trajectory.back().y, -0.4, 0.05);
  // At the spot: zero command, still kOk.
  request.start = {3.0, -0.4, 0.0};
  request.people[0].position = {5.0, 0.3};
  result = planner.Plan(request);
  EXPECT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(result.v, 0.0);
  EXPECT_EQ(result.omega, 0.0);
  EXPECT_EQ(result.reason, "giving way to person 1");

  // Off: the band goes toward the goal.
  MptebConfig off;
  off.give_way.enabled = false;
  off.base_planner = "teb";
  MptebPlanner plain(Robot(), off);
  PlanResult ahead;
  for (int i = 0; i < 5; ++i) ahead = plain.Plan(CorridorRequest());
  EXPECT_EQ(ahead.reason.find("giving way"), std::string::npos);
  ASSERT_FALSE(ahead.trajectory.empty());
  EXPECT_GT(ahead.trajectory.back().x, 5.0);
}

TEST(MptebGiveWay, WithBandIgnoresPeopleOnlyTheCollisionCheckSeesThem) {
  MptebConfig config;
  config.give_way.enabled = true;
  config.base_planner = "teb";
  // The person 4 m ahead: the band to the spot (3 m ahead) comes within
  // their clearance.
  PlanRequest request = CorridorRequest();
  request.people[0].position = {5.5, 0.3};
  MptebPlanner seeing(Robot(), config);
  EXPECT_GT(seeing.Plan(request).edges_per_type.count("predicted_human"), 0u);

  config.give_way.band_ignores_people = true;
  MptebPlanner ignoring(Robot(), config);
  const PlanResult result = ignoring.Plan(request);
  EXPECT_EQ(result.reason, "giving way to person 1");
  EXPECT_EQ(result.edges_per_type.count("predicted_human"), 0u);
  EXPECT_EQ(result.edges_per_type.count("priority_side"), 0u);
  // The people are back for the next call: a person standing on the
  // band's first poses still stops the robot.
  PlanRequest blocked = CorridorRequest();
  blocked.people[0].position = {0.45, 0.0};
  blocked.people[0].velocity = {-1.0, 0.0};
  blocked.people[0].times.clear();
  blocked.people[0].samples.clear();
  blocked.people[0].weights.clear();
  const PlanResult stopped = ignoring.Plan(blocked);
  EXPECT_EQ(stopped.status, PlanStatus::kInfeasible) << stopped.reason;
  EXPECT_EQ(stopped.v, 0.0);
}

}  // namespace
}  // namespace mpteb
