// PredictedPerson, the people checks of ValidateRequest, people in the TEB
// planner, and the planner factory.

#include <cmath>

#include "framework/input_error.h"
#include "gtest/gtest.h"
#include "planners/band_checks.h"
#include "planners/planner.h"
#include "planners/planner_factory.h"
#include "planners/teb_band_optimizer.h"
#include "planners/teb_planner.h"
#include "tests/planners/band_loops.h"

namespace mpteb {
namespace {

PredictedPerson WalkingPerson() {
  // Now at (1, 0) walking +x at 1 m/s; predicted at 0.5 s steps, one sample
  // that turns: (1.5, 0), (2, 0), (2, 0.5).
  PredictedPerson p;
  p.id = 4;
  p.position = {1.0, 0.0};
  p.velocity = {1.0, 0.0};
  p.times = {0.5, 1.0, 1.5};
  p.samples = {{{1.5, 0.0}, {2.0, 0.0}, {2.0, 0.5}}};
  p.weights = {1.0};
  return p;
}

TEST(PredictedPerson, InterpolatesBetweenPredictions) {
  const PredictedPerson p = WalkingPerson();
  EXPECT_TRUE(p.PositionAt(0.0).isApprox(Eigen::Vector2d(1.0, 0.0)));
  EXPECT_TRUE(p.PositionAt(0.25).isApprox(Eigen::Vector2d(1.25, 0.0)));
  EXPECT_TRUE(p.PositionAt(1.0).isApprox(Eigen::Vector2d(2.0, 0.0)));
  EXPECT_TRUE(p.PositionAt(1.25).isApprox(Eigen::Vector2d(2.0, 0.25)));
  // Beyond the last prediction: the last step's velocity (0, 1 m/s).
  EXPECT_TRUE(p.PositionAt(2.5).isApprox(Eigen::Vector2d(2.0, 1.5)));
  // Negative times clamp to now.
  EXPECT_TRUE(p.PositionAt(-1.0).isApprox(Eigen::Vector2d(1.0, 0.0)));
  EXPECT_NEAR(p.VelocityAt(0.25).x(), 1.0, 1e-9);
  EXPECT_NEAR(p.VelocityAt(1.25).y(), 1.0, 1e-9);
}

TEST(PredictedPerson, WithoutSamplesMovesAtConstantVelocity) {
  PredictedPerson p;
  p.position = {0.0, 1.0};
  p.velocity = {0.5, -0.5};
  EXPECT_TRUE(p.PositionAt(2.0).isApprox(Eigen::Vector2d(1.0, 0.0)));
}

TEST(ValidateRequest, RejectsBadPeople) {
  PlanRequest request;
  request.goal = {5.0, 0.0, 0.0};
  request.people = {WalkingPerson()};
  EXPECT_EQ(ValidateRequest(request), "");

  PlanRequest bad = request;
  bad.people[0].weights.clear();
  EXPECT_NE(ValidateRequest(bad).find("weights"), std::string::npos);
  bad = request;
  bad.people[0].times = {0.5, 0.4, 1.5};
  EXPECT_NE(ValidateRequest(bad).find("increasing"), std::string::npos);
  bad = request;
  bad.people[0].samples[0].pop_back();
  EXPECT_NE(ValidateRequest(bad).find("positions for"), std::string::npos);
  bad = request;
  bad.people[0].samples[0][1].x() = NAN;
  EXPECT_NE(ValidateRequest(bad).find("not finite"), std::string::npos);
  bad = request;
  bad.people[0].radius = 0.0;
  EXPECT_NE(ValidateRequest(bad).find("radius"), std::string::npos);
  bad = request;
  bad.robot_prediction = WalkingPerson();
  bad.robot_prediction->velocity.y() = INFINITY;
  EXPECT_NE(ValidateRequest(bad).find("robot prediction"), std::string::npos);
}

TEST(AppendPeopleAsObstacles, MakesMovingCircles) {
  Obstacles obstacles;
  AppendPeopleAsObstacles({WalkingPerson()}, &obstacles);
  ASSERT_EQ(obstacles.size(), 1u);
  EXPECT_EQ(obstacles[0].type, Obstacle::Type::kCircle);
  EXPECT_EQ(obstacles[0].id, 4);
  EXPECT_DOUBLE_EQ(obstacles[0].radius, 0.3);
  EXPECT_TRUE(obstacles[0].IsDynamic());
}

// A person standing on the straight line: the TEB planner sees people as
// obstacles and goes around.
TEST(TebPlanner, AvoidsAStandingPerson) {
  TebConfig config;
  TebPlanner planner(config);
  PlanRequest request;
  request.goal = {6.0, 0.0, 0.0};
  PredictedPerson p;
  p.position = {3.0, 0.0};
  p.velocity = {0.0, 1e-3};  // barely moving: dynamic
  request.people = {p};
  const PlanResult result = planner.Plan(request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  double clearance = 1e9;
  for (const TrajectoryPoint& t : result.trajectory) {
    clearance = std::min(clearance, (Eigen::Vector2d(t.x, t.y) -
                                     p.PositionAt(t.t)).norm() - p.radius);
  }
  EXPECT_GT(clearance, 0.2);

  // Without dynamic obstacles the band runs through the person.
  config.include_dynamic_obstacles = false;
  TebPlanner blind(config);
  const PlanResult through = blind.Plan(request);
  double closest = 1e9;
  for (const TrajectoryPoint& t : through.trajectory) {
    closest = std::min(closest, (Eigen::Vector2d(t.x, t.y) -
                                 p.PositionAt(t.t)).norm());
  }
  EXPECT_LT(closest, 0.1);
}

// The collision check looks at moving obstacles only over the first poses
// (their far future is uncertain), at static ones along the whole band.
TEST(BandCheckClearance, MovingObstaclesOnlyNearTheStart) {
  TebConfig config;
  TimedElasticBand band;
  band.InitStraight({0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}, 1.0, 11, false);
  ASSERT_EQ(band.NumPoses(), 11);  // 1 m and 1 s apart
  Obstacle far_mover = Obstacle::Circle(8.0, 0.0, 0.3);
  far_mover.velocity = {0.0, 1e-3};
  EXPECT_GT(BandCheckClearance(band, config, {far_mover}), 0.5);
  EXPECT_EQ(MinClearance(band, config.footprint, {far_mover}), 0.0);
  Obstacle near_mover = Obstacle::Circle(2.0, 0.0, 0.3);
  near_mover.velocity = {0.0, 1e-3};
  EXPECT_EQ(BandCheckClearance(band, config, {near_mover}), 0.0);
  EXPECT_EQ(BandCheckClearance(band, config, {Obstacle::Circle(8, 0, 0.3)}),
            0.0);
}

// A robot that does not move while the goal is not reached (a frozen band,
// or a command it cannot follow) makes the planner drop its band after
// stall_recovery_cycles calls.
TEST(StallDetector, DropsTheBandWhenTheRobotDoesNotMove) {
  TebConfig config;
  config.stall_recovery_cycles = 4;
  TebPlanner planner(config);
  PlanRequest request;
  request.goal = {5.0, 0.0, 0.0};
  for (int i = 0; i < 3; ++i) planner.Plan(request);
  EXPECT_EQ(planner.stall_resets(), 0);
  EXPECT_FALSE(planner.band().IsEmpty());
  planner.Plan(request);
  EXPECT_EQ(planner.stall_resets(), 1);
  EXPECT_TRUE(planner.band().IsEmpty());  // the next call starts cold
  // Moving restarts the count.
  request.start_v = 0.3;
  for (int i = 0; i < 8; ++i) planner.Plan(request);
  EXPECT_EQ(planner.stall_resets(), 1);

  config.stall_recovery = false;
  TebPlanner off(config);
  request.start_v = 0.0;
  for (int i = 0; i < 8; ++i) off.Plan(request);
  EXPECT_EQ(off.stall_resets(), 0);
}

TEST(BackwardLength, SumsTheSegmentsDrivenBackwards) {
  TimedElasticBand band;
  band.InitStraight({0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, 1.0, 7, false);
  ASSERT_EQ(band.NumPoses(), 7);  // the loop's turns fall on poses
  EXPECT_DOUBLE_EQ(BackwardLength(band), 0.0);
  TieLoop(&band, 0.5, 0.25);
  // Back from 2 m to 1 m.
  EXPECT_NEAR(BackwardLength(band), 1.0, 1e-9);
  // Facing the other way, the same path is driven backwards except there.
  for (int i = 0; i < band.NumPoses(); ++i) {
    VertexPose* p = band.pose(i);
    p->Set(p->x(), p->y(), M_PI);
  }
  EXPECT_NEAR(BackwardLength(band), 2.0 + 3.0, 1e-9);
}

// A warm band with a loop the solver cannot undo (the robot would drive
// back and forth) meets a cold rival, which wins; without the recovery the
// loop stays.
TEST(DetourRecovery, TebReplacesABandThatLoops) {
  TebConfig config;
  const PlanRequest request = LoopRequest();
  TebPlanner planner(config);
  planner.Plan(request);
  TieLoop(planner.band_optimizer()->mutable_band());
  ASSERT_GT(BackwardLength(planner.band()), 1.5);
  const PlanResult result = planner.Plan(request);
  EXPECT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(planner.detour_rivals(), 1);
  EXPECT_EQ(planner.detour_switches(), 1);
  EXPECT_LT(BackwardLength(planner.band()), 0.05);
  EXPECT_GT(result.v, 0.0);
  // The band kept is warm-started next time, and has nothing to recover.
  planner.Plan(request);
  EXPECT_EQ(planner.detour_rivals(), 1);

  // Off, or below the length: no rival, and the loop stays.
  for (const bool on : {false, true}) {
    config.detour_recovery = on;
    config.detour_recovery_length = on ? 3.0 : 0.25;
    TebPlanner other(config);
    other.Plan(request);
    TieLoop(other.band_optimizer()->mutable_band());
    ASSERT_LT(BackwardLength(other.band()), 3.0);
    other.Plan(request);
    EXPECT_EQ(other.detour_rivals(), 0);
    EXPECT_GT(BackwardLength(other.band()), 1.0);
  }
}

TEST(SelectionCost, AlternativeTimeCostReplacesTheTimeTermsByTheDuration) {
  TebConfig config;
  const PlanRequest request = LoopRequest();
  TebBandOptimizer optimizer(&config);
  optimizer.Prepare(request);
  ASSERT_TRUE(optimizer.Optimize());
  const double total = optimizer.total_cost();
  const auto& costs = optimizer.last_result().cost_per_edge_type;
  const auto time = costs.find("time_optimal");
  ASSERT_NE(time, costs.end());
  ASSERT_GT(time->second.cost, 0.0);
  const double duration = optimizer.band().Duration();
  ASSERT_GT(duration, 4.0);  // 5 m at up to 1.0 m/s (TebConfig's default)
  EXPECT_EQ(optimizer.SelectionCost(), total);
  config.selection_alternative_time_cost = true;
  EXPECT_NEAR(optimizer.SelectionCost(), total - time->second.cost + duration,
              1e-12);
}

TEST(StallDetector, NotAtTheGoal) {
  TebConfig config;
  config.stall_recovery_cycles = 2;
  StallDetector stall;
  PlanRequest request;
  for (int i = 0; i < 5; ++i) {
    EXPECT_FALSE(stall.Update(config, request, PlanStatus::kGoalReached));
  }
  EXPECT_FALSE(stall.Update(config, request, PlanStatus::kInfeasible));
  EXPECT_TRUE(stall.Update(config, request, PlanStatus::kInfeasible));
  EXPECT_EQ(stall.resets(), 1);
}

TEST(PlannerFactory, MakesEveryListedPlannerAndRejectsOthers) {
  const PlannerParams params;
  for (const std::string& name : PlannerNames()) {
    auto planner = CreatePlanner(name, params);
    ASSERT_NE(planner, nullptr);
    EXPECT_EQ(planner->Name(), name);
  }
  try {
    CreatePlanner("tebb", params);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("known: "), std::string::npos);
  }
}

TEST(PlannerFactory, ReadsTebKeysAndEdgeSwitches) {
  const YAML::Node node = YAML::Load(
      "max_vel_x: 1.0\nedges: {velocity: {weight_scale: 2.0}}\n");
  const PlannerParams params = ReadPlannerParams(node, "p.yaml");
  EXPECT_DOUBLE_EQ(params.teb.max_vel_x, 1.0);
  EXPECT_DOUBLE_EQ(params.edges.WeightScale("velocity"), 2.0);
  try {
    ReadPlannerParams(YAML::Load("max_vel_xx: 1.0\n"), "p.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("max_vel_x"), std::string::npos);
  }
}

}  // namespace
}  // namespace mpteb
