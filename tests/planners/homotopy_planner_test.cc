#include "planners/homotopy_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>
#include <utility>

#include "framework/geometry.h"
#include "gtest/gtest.h"
#include "planners/band_checks.h"
#include "planners/scene.h"
#include "tests/planners/band_loops.h"
#include "tests/planners/test_people.h"
#include "tests/planners/trajectory_checks.h"

namespace mpteb {
namespace {

PlanRequest Request(const Obstacles& obstacles) {
  PlanRequest r;
  r.start = {0.0, 0.0, 0.0};
  r.goal = {10.0, 0.0, 0.0};
  r.obstacles = obstacles;
  return r;
}

int CountChosen(const std::vector<CandidateBand>& candidates) {
  return static_cast<int>(
      std::count_if(candidates.begin(), candidates.end(),
                    [](const CandidateBand& c) { return c.chosen; }));
}

void ExpectDistinctClasses(const std::vector<CandidateBand>& candidates) {
  for (size_t i = 0; i < candidates.size(); ++i) {
    for (size_t j = i + 1; j < candidates.size(); ++j) {
      if (candidates[i].duplicate || candidates[j].duplicate) continue;
      EXPECT_NE(candidates[i].signature, candidates[j].signature)
          << i << " " << j;
    }
  }
}

TEST(HomotopyTebPlanner, StandardSceneIsOkAndCollisionFree) {
  const Scene scene = StandardScene();
  HomotopyTebPlanner planner(scene.config);
  EXPECT_STREQ(planner.Name(), "hteb");
  const PlanResult result = planner.Plan(scene.request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_GT(Clearance(result.trajectory, scene.config.footprint,
                      scene.request.obstacles),
            0.0);
  EXPECT_TRUE(std::isfinite(result.v));
  EXPECT_TRUE(std::isfinite(result.omega));
  EXPECT_GT(result.v, 0.0);
  EXPECT_LE(result.v, scene.config.max_vel_x);
  EXPECT_LE(std::abs(result.omega), scene.config.max_vel_theta);

  const std::vector<CandidateBand>& candidates = planner.candidates();
  EXPECT_EQ(planner.classes_found(), scene.config.max_number_classes);
  EXPECT_EQ(static_cast<int>(candidates.size()),
            scene.config.max_number_classes);
  EXPECT_EQ(CountChosen(candidates), 1);
  ASSERT_GE(planner.chosen_index(), 0);
  const CandidateBand& chosen = candidates[planner.chosen_index()];
  EXPECT_TRUE(chosen.chosen);
  EXPECT_FALSE(chosen.collides);
  EXPECT_DOUBLE_EQ(result.total_cost, chosen.cost);
  ASSERT_EQ(result.trajectory.size(), chosen.trajectory.size());
  for (const CandidateBand& c : candidates) {
    // Screened-out bands hold costs after one outer iteration; they do not
    // compare with the finished ones.
    if (c.solver_ok && !c.collides && !c.duplicate && !c.screened_out) {
      EXPECT_LE(chosen.selection_cost, c.selection_cost);
    }
    EXPECT_FALSE(c.initial_path.empty());
  }
  ExpectDistinctClasses(candidates);
  // Started around the obstacles instead of through the slalom, the chosen
  // band keeps much more clearance than a plain TEB band (0.26 m).
  EXPECT_GT(MinClearance(planner.band(), scene.config.footprint,
                         scene.request.obstacles),
            0.4);
}

// y of the trajectory's point nearest to x = 5, where the tests below put
// their obstacle.
double YAtObstacle(const std::vector<TrajectoryPoint>& trajectory) {
  double y = 0.0, best = 1e9;
  for (const TrajectoryPoint& p : trajectory) {
    if (std::abs(p.x - 5.0) < best) {
      best = std::abs(p.x - 5.0);
      y = p.y;
    }
  }
  return y;
}

TEST(HomotopyTebPlanner, OneObstacleOnTheLineGivesTwoClassesOfSimilarCost) {
  TebConfig config;
  // Both bands optimised in full, so that their costs compare.
  config.selection_screening_iterations = 0;
  HomotopyTebPlanner planner(config);
  const PlanResult result = planner.Plan(Request({Obstacle::Point(5.0, 0.0)}));
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  const std::vector<CandidateBand>& c = planner.candidates();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NE(c[0].signature, c[1].signature);
  EXPECT_FALSE(c[0].collides);
  EXPECT_FALSE(c[1].collides);
  EXPECT_FALSE(c[0].duplicate);
  EXPECT_FALSE(c[1].duplicate);
  EXPECT_NEAR(c[0].cost / c[1].cost, 1.0, 0.1);
  // One passes above, one below.
  EXPECT_LT(YAtObstacle(c[0].trajectory) * YAtObstacle(c[1].trajectory), 0.0);
}

// The caller's band check joins the obstacles' in the selection: the band
// it rejects loses to the other class, and when it rejects both the result
// is infeasible with the caller's reason.
TEST(HomotopyTebPlanner, BandCheckRejectedBandLosesToTheOtherClass) {
  TebConfig config;
  const PlanRequest request = Request({Obstacle::Point(5.0, 0.0)});
  HomotopyTebPlanner plain(config);
  const PlanResult first = plain.Plan(request);
  ASSERT_EQ(first.status, PlanStatus::kOk) << first.reason;
  const double side = YAtObstacle(first.trajectory) > 0.0 ? 1.0 : -1.0;

  HomotopyTebPlanner checked(config);
  int calls = 0;
  std::mutex mutex;
  checked.SetBandCheck(
      [&](const std::vector<TrajectoryPoint>& trajectory) {
        std::lock_guard<std::mutex> lock(mutex);
        ++calls;
        return YAtObstacle(trajectory) * side > 0.0 ? -0.25 : 2.0;
      },
      "rejected by the test");
  const PlanResult other = checked.Plan(request);
  ASSERT_EQ(other.status, PlanStatus::kOk) << other.reason;
  EXPECT_GT(calls, 0);
  EXPECT_LT(YAtObstacle(other.trajectory) * side, 0.0);
  const std::vector<CandidateBand>& c = checked.candidates();
  ASSERT_GE(checked.chosen_index(), 0);
  EXPECT_FALSE(c[checked.chosen_index()].collides);
  // The smaller clearance is kept: the obstacle's, under the check's 2 m.
  EXPECT_LT(c[checked.chosen_index()].clearance, 2.0);
  for (const CandidateBand& band : c) {
    if (YAtObstacle(band.trajectory) * side > 0.0) {
      EXPECT_TRUE(band.collides);
      EXPECT_DOUBLE_EQ(band.clearance, -0.25);
    }
  }

  HomotopyTebPlanner none(config);
  none.SetBandCheck([](const std::vector<TrajectoryPoint>&) { return 0.0; },
                    "rejected by the test");
  const PlanResult rejected = none.Plan(request);
  EXPECT_EQ(rejected.status, PlanStatus::kInfeasible);
  EXPECT_EQ(rejected.reason, "rejected by the test");
  EXPECT_EQ(rejected.v, 0.0);
  EXPECT_EQ(rejected.omega, 0.0);
  EXPECT_FALSE(rejected.trajectory.empty());
}

TEST(HomotopyTebPlanner, TwoObstaclesSideBySideGiveThreeClasses) {
  TebConfig config;
  HomotopyTebPlanner planner(config);
  const PlanResult result = planner.Plan(
      Request({Obstacle::Point(5.0, 1.2), Obstacle::Point(5.0, -1.2)}));
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(planner.classes_found(), 3);
  ASSERT_EQ(planner.candidates().size(), 3u);
  ExpectDistinctClasses(planner.candidates());
  // Straight between them is the cheapest.
  const CandidateBand& chosen = planner.candidates()[planner.chosen_index()];
  for (const TrajectoryPoint& p : chosen.trajectory) {
    EXPECT_LT(std::abs(p.y), 0.3);
  }
}

TEST(SelectCandidate, PicksTheLowestCost) {
  TebConfig config;
  config.selection_cost_hysteresis = 1.0;
  config.selection_prefer_initial_plan = 1.0;
  std::vector<CandidateBand> c(4);
  const double costs[] = {12.0, 9.0, 15.0, 10.0};
  for (int i = 0; i < 4; ++i) {
    c[i].cost = costs[i];
    c[i].solver_ok = true;
  }
  EXPECT_EQ(SelectCandidate(config, &c), 1);
  EXPECT_TRUE(c[1].chosen);
  EXPECT_EQ(CountChosen(c), 1);
  // Colliding, duplicate and failed bands never win.
  c[1].collides = true;
  EXPECT_EQ(SelectCandidate(config, &c), 3);
  c[3].duplicate = true;
  EXPECT_EQ(SelectCandidate(config, &c), 0);
  c[0].solver_ok = false;
  EXPECT_EQ(SelectCandidate(config, &c), 2);
  c[2].collides = true;
  EXPECT_EQ(SelectCandidate(config, &c), -1);
  EXPECT_EQ(CountChosen(c), 0);
}

TEST(SelectCandidate, HysteresisKeepsTheCurrentClassUnlessMuchCheaper) {
  TebConfig config;
  config.selection_cost_hysteresis = 0.8;
  config.selection_prefer_initial_plan = 1.0;
  std::vector<CandidateBand> c(2);
  for (CandidateBand& b : c) b.solver_ok = true;
  c[0].current_class = true;
  c[0].cost = 10.0;
  c[1].cost = 9.0;  // 10% cheaper: not enough
  EXPECT_EQ(SelectCandidate(config, &c), 0);
  EXPECT_DOUBLE_EQ(c[0].selection_cost, 8.0);
  EXPECT_DOUBLE_EQ(c[1].selection_cost, 9.0);
  c[1].cost = 7.0;  // 30% cheaper: switch
  EXPECT_EQ(SelectCandidate(config, &c), 1);
  // Without hysteresis the cheaper one always wins.
  config.selection_cost_hysteresis = 1.0;
  c[1].cost = 9.0;
  EXPECT_EQ(SelectCandidate(config, &c), 1);
}

TEST(SelectCandidate, PrefersTheInitialPlanClass) {
  TebConfig config;
  config.selection_cost_hysteresis = 1.0;
  config.selection_prefer_initial_plan = 0.95;
  std::vector<CandidateBand> c(2);
  for (CandidateBand& b : c) b.solver_ok = true;
  c[0].cost = 10.0;
  c[1].cost = 10.3;
  c[1].initial_plan_class = true;  // 9.785
  EXPECT_EQ(SelectCandidate(config, &c), 1);
  c[1].cost = 10.6;  // 10.07
  EXPECT_EQ(SelectCandidate(config, &c), 0);
}

// The cycle's selection: the warm band's class is the class in use, the
// duplicates and the unusable drop out, the rest come cheapest first.
TEST(SelectionOrder, WarmClassDuplicatesAndOrder) {
  TebConfig config;
  config.selection_cost_hysteresis = 0.5;
  config.selection_prefer_initial_plan = 1.0;
  std::vector<CandidateBand> c(5);
  const double costs[] = {10.0, 9.0, 4.0, 7.0, 3.0};
  for (int i = 0; i < 5; ++i) {
    c[i].cost = costs[i];
    c[i].solver_ok = true;
    c[i].signature = {i, 1};
  }
  c[1].signature = c[0].signature;  // a cold band of the warm band's class
  c[4].collides = true;
  int chosen = -2;
  std::vector<int> order = SelectionOrder(config, true, &c, &chosen);
  EXPECT_TRUE(c[0].current_class);
  EXPECT_TRUE(c[1].current_class);
  EXPECT_FALSE(c[2].current_class);
  // Band 1 is the cheaper of the class in use (9 * 0.5 = 4.5): band 0 is
  // its duplicate; band 4 collides.
  EXPECT_TRUE(c[0].duplicate);
  EXPECT_FALSE(c[1].duplicate);
  EXPECT_EQ(order, (std::vector<int>{2, 1, 3}));
  EXPECT_EQ(chosen, 2);
  EXPECT_TRUE(c[2].chosen);
  EXPECT_EQ(CountChosen(c), 1);

  // Without a warm band no class is in use: the plain costs decide.
  order = SelectionOrder(config, false, &c, &chosen);
  EXPECT_FALSE(c[1].current_class);
  EXPECT_TRUE(c[0].duplicate);
  EXPECT_EQ(chosen, 2);
  EXPECT_EQ(order.front(), 2);
  ASSERT_EQ(order.size(), 3u);  // 2, 3 and the cheaper of 0/1 (band 1)
  EXPECT_EQ(order[1], 3);
  EXPECT_EQ(order[2], 1);

  // Nothing selectable: no winner, an empty order; no candidates at all
  // is fine too.
  for (CandidateBand& b : c) b.collides = true;
  EXPECT_TRUE(SelectionOrder(config, true, &c, &chosen).empty());
  EXPECT_EQ(chosen, -1);
  std::vector<CandidateBand> none;
  EXPECT_TRUE(SelectionOrder(config, true, &none, &chosen).empty());
  EXPECT_EQ(chosen, -1);
}

TEST(MarkDuplicateClasses, KeepsTheBestOfEachClass) {
  std::vector<CandidateBand> c(4);
  c[0].signature = {0, 1};
  c[1].signature = {1, 1};
  c[2].signature = {0, 1};
  c[3].signature = {1, 1};
  const double costs[] = {5.0, 4.0, 3.0, 6.0};
  for (int i = 0; i < 4; ++i) {
    c[i].cost = costs[i];
    c[i].solver_ok = true;
  }
  c[1].collides = true;  // the free one of its class stays though dearer
  MarkDuplicateClasses(&c);
  EXPECT_TRUE(c[0].duplicate);
  EXPECT_TRUE(c[1].duplicate);
  EXPECT_FALSE(c[2].duplicate);
  EXPECT_FALSE(c[3].duplicate);
}

// y of a polyline where it first crosses x (linear between its points);
// NaN when it does not reach x.
double YAt(const std::vector<Eigen::Vector2d>& path, double x) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d& a = path[i];
    const Eigen::Vector2d& b = path[i + 1];
    if ((a.x() - x) * (b.x() - x) <= 0.0 && a.x() != b.x()) {
      return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// |YAt|; -1 when the path does not reach x.
double LateralAt(const std::vector<Eigen::Vector2d>& path, double x) {
  const double y = YAt(path, x);
  return std::isnan(y) ? -1.0 : std::abs(y);
}

// A person 9 m ahead walking at the robot (1 m/s each; the goal 16 m
// ahead): they meet at x = 4.5.  With the people only shaping the classes
// (MP-TEB's set-up), the classes go around the person there with meeting points
// and around x = 9 without.
TEST(HomotopyTebPlanner, MeetingPointsMoveTheClassesToWhereTheTwoMeet) {
  PlanRequest request = Request({});
  request.goal = {16.0, 0.0, 0.0};
  request.start_v = 1.0;
  request.people = {ConstantVelocityPerson(1, {9.0, 0.0}, {-1.0, 0.0})};
  TebConfig config;
  config.max_vel_x = 1.0;
  config.footprint = RobotFootprint::Circular(0.2);
  for (const double horizon : {6.0, 0.0}) {
    HomotopyTebPlanner planner(config);
    planner.SetPeopleInBands(false);
    planner.SetPeopleAtMeetingPoints(horizon);
    const PlanResult result = planner.Plan(request);
    ASSERT_NE(result.status, PlanStatus::kFailed) << result.reason;
    int paths = 0;
    for (const CandidateBand& c : planner.candidates()) {
      if (c.initial_path.empty()) continue;
      ++paths;
      // Around the person: robot radius + min_obstacle_dist + person
      // radius = 1.0 m from the person's centre (less a little where the
      // polygon's edges cut the circle between the path's vertices).
      const double x_around = horizon > 0.0 ? 4.5 : 9.0;
      const double x_other = horizon > 0.0 ? 9.0 : 4.5;
      EXPECT_GT(LateralAt(c.initial_path, x_around), 0.9) << horizon;
      EXPECT_LT(LateralAt(c.initial_path, x_other), 0.7) << horizon;
    }
    EXPECT_EQ(paths, 2) << horizon;
  }
}

// A person 5 m ahead, 1.0 m above a wall (surface to surface): inflated
// like the wall (robot radius + min_obstacle_dist = 0.7 m) they close the
// gap, and the only class passes above them; inflated by 0.1 m, a class
// passes between them and the wall.
TEST(HomotopyTebPlanner, ClassPersonInflationOpensAClassBesideAPerson) {
  PlanRequest request = Request({Obstacle::Segment(-1.0, -1.3, 11.0, -1.3)});
  request.people = {ConstantVelocityPerson(1, {5.0, 0.0}, {-0.5, 0.0})};
  TebConfig config;
  config.footprint = RobotFootprint::Circular(0.2);
  for (const double inflation : {-1.0, 0.1}) {
    HomotopyTebPlanner planner(config);
    planner.SetPeopleInBands(false);
    planner.SetClassPersonInflation(inflation);
    const PlanResult result = planner.Plan(request);
    ASSERT_NE(result.status, PlanStatus::kFailed) << result.reason;
    int above = 0, below = 0;
    for (const CandidateBand& c : planner.candidates()) {
      const double y = YAt(c.initial_path, 5.0);  // NaN counts as neither
      if (y > 0.3) ++above;
      if (y < -0.3 && y > -1.3) ++below;
    }
    EXPECT_EQ(above, 1) << inflation;
    EXPECT_EQ(below, inflation < 0.0 ? 0 : 1) << inflation;
  }
}

TEST(HomotopyTebPlanner, NoObstaclesGiveOneClass) {
  TebConfig config;
  HomotopyTebPlanner planner(config);
  const PlanResult result = planner.Plan(Request({}));
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(planner.classes_found(), 1);
  ASSERT_EQ(planner.candidates().size(), 1u);
  EXPECT_TRUE(planner.candidates()[0].chosen);
  EXPECT_FALSE(result.trajectory.empty());
}

TEST(HomotopyTebPlanner, StartInsideAnInflatedObstacleStillPlans) {
  TebConfig config;
  HomotopyTebPlanner planner(config);
  // 0.3 m from the start, min_obstacle_dist 0.5.
  const PlanRequest request =
      Request({Obstacle::Point(0.3, 0.3), Obstacle::Point(5.0, 0.0)});
  const PlanResult result = planner.Plan(request);
  EXPECT_FALSE(result.trajectory.empty());
  EXPECT_GE(planner.classes_found(), 2);
  EXPECT_TRUE(result.status == PlanStatus::kOk ||
              result.status == PlanStatus::kInfeasible);
  if (result.status != PlanStatus::kOk) {
    EXPECT_FALSE(result.reason.empty());
  }
  EXPECT_EQ(result.status, PlanStatus::kOk) << result.reason;
}

TEST(HomotopyTebPlanner, GoalEqualToStart) {
  TebConfig config;
  HomotopyTebPlanner planner(config);
  PlanRequest request = Request({Obstacle::Point(5.0, 0.0)});
  request.goal = request.start;
  PlanResult result = planner.Plan(request);
  EXPECT_EQ(result.status, PlanStatus::kGoalReached);
  EXPECT_EQ(result.trajectory.size(), 1u);
  EXPECT_EQ(result.v, 0.0);
  // Same place, turned around: a turn on the spot, never an empty result.
  request.goal.theta = M_PI;
  result = planner.Plan(request);
  EXPECT_FALSE(result.trajectory.empty());
  EXPECT_FALSE(planner.candidates().empty());
  EXPECT_NE(result.status, PlanStatus::kFailed) << result.reason;
  EXPECT_TRUE(std::isfinite(result.v));
  EXPECT_TRUE(std::isfinite(result.omega));
}

// A ring of 12 obstacles 1.5 m around the goal (0.78 m apart): circles of
// `radius` (0 for points).
Obstacles Ring(double radius) {
  Obstacles ring;
  for (int k = 0; k < 12; ++k) {
    const double a = k * 2.0 * M_PI / 12;
    const double x = 10.0 + 1.5 * std::cos(a), y = 1.5 * std::sin(a);
    ring.push_back(radius > 0.0 ? Obstacle::Circle(x, y, radius)
                                : Obstacle::Point(x, y));
  }
  return ring;
}

TEST(HomotopyTebPlanner, WalledInGoalIsInfeasibleWithAReason) {
  // Overlapping circles: no way in at all.
  const Obstacles ring = Ring(0.45);
  TebConfig config;
  HomotopyTebPlanner planner(config);
  const PlanResult result = planner.Plan(Request(ring));
  EXPECT_EQ(planner.classes_found(), 0);
  EXPECT_EQ(result.status, PlanStatus::kInfeasible);
  EXPECT_NE(result.reason.find("no homotopy class"), std::string::npos)
      << result.reason;
  EXPECT_EQ(result.v, 0.0);
  ASSERT_EQ(planner.candidates().size(), 1u);
  EXPECT_TRUE(planner.candidates()[0].fallback);
  EXPECT_FALSE(result.trajectory.empty());
}

TEST(HomotopyTebPlanner,
     GapsNarrowerThanTheInflationFallBackToTheStraightBand) {
  // Points 0.78 m apart: the 0.5 m inflation closes the gaps, so there is no
  // class, but the straight band squeezes through with ~0.39 m clearance.
  TebConfig config;
  HomotopyTebPlanner planner(config);
  const PlanResult result = planner.Plan(Request(Ring(0.0)));
  EXPECT_EQ(planner.classes_found(), 0);
  ASSERT_EQ(planner.candidates().size(), 1u);
  EXPECT_TRUE(planner.candidates()[0].fallback);
  EXPECT_NE(result.reason.find("no homotopy class"), std::string::npos);
  EXPECT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_GT(Clearance(result.trajectory, config.footprint, Ring(0.0)), 0.0);
}

TEST(HomotopyTebPlanner, WarmStartKeepsTheChosenBandAsACandidate) {
  const Scene scene = StandardScene();
  HomotopyTebPlanner planner(scene.config);
  ASSERT_EQ(planner.Plan(scene.request).status, PlanStatus::kOk);
  const HSignature first =
      planner.candidates()[planner.chosen_index()].signature;
  PlanRequest next = scene.request;
  next.start = {0.1, 0.0, 0.0};
  const PlanResult result = planner.Plan(next);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  const std::vector<CandidateBand>& c = planner.candidates();
  ASSERT_FALSE(c.empty());
  EXPECT_TRUE(c[0].warm_start);
  EXPECT_TRUE(c[0].current_class);
  EXPECT_EQ(c[0].signature, first);
  EXPECT_LE(static_cast<int>(c.size()), scene.config.max_number_classes);
  for (size_t i = 1; i < c.size(); ++i) EXPECT_FALSE(c[i].warm_start);
  ExpectDistinctClasses(c);
  planner.Reset();
  ASSERT_EQ(planner.Plan(next).status, PlanStatus::kOk);
  EXPECT_FALSE(planner.candidates()[0].warm_start);
}

// The warm band's class is otherwise never started again: a band of it
// that loops meets a new band of the same class, which wins.
TEST(HomotopyTebPlanner, DetourRecoveryReplacesAWarmBandThatLoops) {
  TebConfig config;
  const PlanRequest request = LoopRequest();
  HomotopyTebPlanner planner(config);
  planner.Plan(request);
  ASSERT_NE(planner.MutableWarmBandForTesting(), nullptr);
  TieLoop(planner.MutableWarmBandForTesting());
  ASSERT_GT(BackwardLength(*planner.MutableWarmBandForTesting()), 1.5);
  const PlanResult result = planner.Plan(request);
  EXPECT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(planner.detour_rivals(), 1);
  EXPECT_EQ(planner.detour_switches(), 1);
  ASSERT_EQ(planner.candidates().size(), 2u);  // the warm band, the rival
  EXPECT_EQ(planner.chosen_index(), 1);
  // Screening is on (the default), and the rival starts cold: both bands
  // are finished before they are compared, whichever was cheaper after the
  // screening iterations; the warm band then loses as a duplicate.
  ASSERT_GT(config.selection_screening_iterations, 0);
  for (const CandidateBand& c : planner.candidates()) {
    EXPECT_FALSE(c.screened_out);
    EXPECT_EQ(c.outer_iterations, config.no_outer_iterations);
    EXPECT_EQ(c.iterations_run, config.no_outer_iterations);
  }
  EXPECT_TRUE(planner.candidates()[0].duplicate);
  EXPECT_LT(BackwardLength(planner.band()), 0.05);
  planner.Plan(request);
  EXPECT_EQ(planner.detour_rivals(), 1);

  config.detour_recovery = false;
  HomotopyTebPlanner off(config);
  off.Plan(request);
  TieLoop(off.MutableWarmBandForTesting());
  off.Plan(request);
  EXPECT_EQ(off.detour_rivals(), 0);
  EXPECT_EQ(off.candidates().size(), 1u);
  EXPECT_GT(BackwardLength(off.band()), 1.0);
}

TEST(HomotopyTebPlanner, EdgeHookReachesEveryBand) {
  Scene scene = StandardScene();
  scene.config.selection_screening_iterations = 1;
  scene.config.selection_screening_keep = 2;
  HomotopyTebPlanner planner(scene.config, nullptr, 2);
  std::mutex mutex;
  std::set<const TimedElasticBand*> bands;
  std::atomic<int> calls{0};
  planner.SetEdgeHook([&](TimedElasticBand* band, double multiplier) {
    EXPECT_GE(multiplier, 1.0);
    ++calls;
    std::lock_guard<std::mutex> lock(mutex);
    bands.insert(band);
  });
  ASSERT_EQ(planner.Plan(scene.request).status, PlanStatus::kOk);
  const int n = static_cast<int>(planner.candidates().size());
  EXPECT_EQ(static_cast<int>(bands.size()), n);
  // Once per outer iteration each band's optimiser ran: the kept ones all,
  // the screened-out ones selection_screening_iterations or more (an idle
  // thread may continue one while the last are screened).
  int iterations = 0;
  int finished = 0;
  for (const CandidateBand& c : planner.candidates()) {
    iterations += c.iterations_run;
    EXPECT_GE(c.iterations_run, c.outer_iterations);
    EXPECT_LE(c.iterations_run, scene.config.no_outer_iterations);
    if (c.screened_out) {
      EXPECT_EQ(c.outer_iterations,
                scene.config.selection_screening_iterations);
    } else {
      EXPECT_EQ(c.iterations_run, scene.config.no_outer_iterations);
      ++finished;
    }
  }
  EXPECT_EQ(finished, 2);
  EXPECT_EQ(calls.load(), iterations);
}

TEST(HomotopyTebPlanner, ScreeningFinishesTheKeptBands) {
  Scene scene = StandardScene();
  // The defaults screen: one outer iteration for every band, the two best
  // finished.
  ASSERT_EQ(scene.config.selection_screening_iterations, 1);
  ASSERT_EQ(scene.config.selection_screening_keep, 2);
  TebConfig full_config = scene.config;
  full_config.selection_screening_iterations = 0;
  for (int keep : {1, 2, 3}) {
    scene.config.selection_screening_keep = keep;
    HomotopyTebPlanner screened(scene.config, nullptr, 1);
    const PlanResult a = screened.Plan(scene.request);
    ASSERT_EQ(a.status, PlanStatus::kOk) << a.reason;
    ASSERT_GE(screened.candidates().size(), 4u);
    int finished = 0;
    for (const CandidateBand& c : screened.candidates()) {
      if (c.outer_iterations == scene.config.no_outer_iterations) {
        ++finished;
        EXPECT_FALSE(c.screened_out);
      } else {
        EXPECT_EQ(c.outer_iterations, 1);
        EXPECT_TRUE(c.screened_out);
        EXPECT_FALSE(c.chosen);
        EXPECT_EQ(c.Status(), "screened-out");
      }
    }
    EXPECT_EQ(finished, keep);
    EXPECT_FALSE(screened.candidates()[screened.chosen_index()].screened_out);
  }
  scene.config.selection_screening_keep = 1;
  HomotopyTebPlanner screened(scene.config, nullptr, 1);
  HomotopyTebPlanner full(full_config, nullptr, 1);
  const PlanResult a = screened.Plan(scene.request);
  const PlanResult b = full.Plan(scene.request);
  ASSERT_EQ(a.status, PlanStatus::kOk) << a.reason;
  ASSERT_EQ(b.status, PlanStatus::kOk) << b.reason;
  ASSERT_EQ(screened.candidates().size(), full.candidates().size());
  for (const CandidateBand& c : full.candidates()) {
    EXPECT_EQ(c.outer_iterations, scene.config.no_outer_iterations);
    EXPECT_FALSE(c.screened_out);
  }
  // On the standard scene the screened costs rank the classes as the full
  // ones do, so both pick the same class, and the chosen band is the same
  // band: its iterations ran in the same order either way.
  const CandidateBand& sa = screened.candidates()[screened.chosen_index()];
  const CandidateBand& sb = full.candidates()[full.chosen_index()];
  EXPECT_EQ(sa.signature, sb.signature);
  EXPECT_DOUBLE_EQ(a.total_cost, b.total_cost);
  EXPECT_DOUBLE_EQ(MinClearance(screened.band(), scene.config.footprint,
                                scene.request.obstacles),
                   MinClearance(full.band(), full_config.footprint,
                                scene.request.obstacles));
}

TEST(HomotopyTebPlanner, ScreeningFallsBackWhenTheSelectedBandCollides) {
  // Whatever the screening picks, the planner only reports a band that
  // does not collide while any candidate can be finished without one: every
  // chosen band in a row of seeded scenes is collision-free or all other
  // candidates were finished and collide too.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(2.0, 8.0), y(-0.6, 0.6);
  for (int trial = 0; trial < 30; ++trial) {
    Obstacles obstacles;
    for (int k = 0; k < 6; ++k) {
      obstacles.push_back(Obstacle::Point(x(rng), y(rng)));
    }
    TebConfig config;
    config.selection_screening_iterations = 1;
    HomotopyTebPlanner planner(config);
    const PlanResult result = planner.Plan(Request(obstacles));
    const std::vector<CandidateBand>& c = planner.candidates();
    ASSERT_GE(planner.chosen_index(), 0);
    const CandidateBand& chosen = c[planner.chosen_index()];
    EXPECT_EQ(chosen.outer_iterations, config.no_outer_iterations) << trial;
    if (result.status != PlanStatus::kOk) {
      for (const CandidateBand& other : c) {
        if (other.solver_ok && !other.duplicate &&
            other.outer_iterations == config.no_outer_iterations) {
          EXPECT_TRUE(other.collides) << trial;
        }
      }
    } else {
      EXPECT_FALSE(chosen.collides) << trial;
    }
  }
}

TEST(HomotopyTebPlanner, ThreadsDoNotChangeTheResult) {
  // Over warm cycles too: from the second cycle on, the warm band's first
  // iteration may run beside the class search (warm_ran_ahead), and an idle
  // thread may take a screened band further (with 2 outer iterations, to
  // the end) before the selection.  Whether the warm band runs ahead is up
  // to the timing of TBB's worker; the planner on 2 (or 3: a third worker
  // joins the screening) threads waits for it a little before each class
  // search.
  struct Cycle {
    PlanRequest request;
    PlanResult result;
    std::vector<CandidateBand> candidates;
    int chosen = -1;
  };
  int ahead = 0;
  for (const auto& [threads, outer] :
       std::vector<std::pair<int, int>>{{2, 4}, {2, 2}, {3, 4}}) {
    Scene scene = StandardScene();
    scene.config.no_outer_iterations = outer;
    HomotopyTebPlanner two(scene.config, nullptr, threads);
    // Under load (ctest -j2) TBB's worker may not wake before the search
    // ends; a pause before the search lets it take the warm band up.
    two.SetClassSearchHookForTesting(
        [] { std::this_thread::sleep_for(std::chrono::milliseconds(50)); });
    std::vector<Cycle> cycles;
    PlanRequest request = scene.request;
    for (int cycle = 0; cycle < 8; ++cycle) {
      Cycle c;
      c.request = request;
      c.result = two.Plan(request);
      c.candidates = two.candidates();
      c.chosen = two.chosen_index();
      if (cycle > 0) {
        EXPECT_TRUE(c.candidates[0].warm_start);
        ahead += two.warm_ran_ahead() ? 1 : 0;
      } else {
        EXPECT_FALSE(two.warm_ran_ahead());
      }
      ASSERT_EQ(c.result.status, PlanStatus::kOk) << c.result.reason;
      // The robot drives a little along the chosen band.
      ASSERT_GE(c.result.trajectory.size(), 3u);
      const TrajectoryPoint& p = c.result.trajectory[2];
      request.start = {p.x, p.y, p.theta};
      request.start_v = p.v;
      request.start_omega = p.omega;
      cycles.push_back(std::move(c));
    }
    HomotopyTebPlanner one(scene.config, nullptr, 1);
    for (size_t cycle = 0; cycle < cycles.size(); ++cycle) {
      SCOPED_TRACE("threads " + std::to_string(threads) + " outer " +
                   std::to_string(outer) + " cycle " + std::to_string(cycle));
      const Cycle& b = cycles[cycle];
      const PlanResult a = one.Plan(b.request);
      EXPECT_FALSE(one.warm_ran_ahead());
      EXPECT_EQ(a.status, b.result.status);
      EXPECT_EQ(a.total_cost, b.result.total_cost);
      EXPECT_EQ(a.v, b.result.v);
      EXPECT_EQ(a.omega, b.result.omega);
      ASSERT_EQ(one.candidates().size(), b.candidates.size());
      for (size_t i = 0; i < b.candidates.size(); ++i) {
        const CandidateBand& ca = one.candidates()[i];
        const CandidateBand& cb = b.candidates[i];
        EXPECT_EQ(ca.warm_start, cb.warm_start);
        EXPECT_EQ(ca.cost, cb.cost) << i;
        EXPECT_EQ(ca.signature, cb.signature) << i;
        EXPECT_EQ(ca.trajectory.size(), cb.trajectory.size()) << i;
        EXPECT_EQ(ca.outer_iterations, cb.outer_iterations) << i;
        EXPECT_EQ(ca.screened_out, cb.screened_out) << i;
      }
      EXPECT_EQ(one.chosen_index(), b.chosen);
    }
  }
  // Which path the warm band took is up to the machine's timing; say so
  // rather than pass quietly when the one beside the search never ran.
  if (ahead == 0) {
    GTEST_SKIP() << "no cycle ran the warm band beside the class search "
                    "(no TBB worker free in time); compared the queued path "
                    "only";
  }
}

}  // namespace
}  // namespace mpteb

namespace mpteb {
namespace {

// One outer iteration of one band as the edge hook saw it start (the hook
// runs at the start of every outer iteration of every band).
struct IterationRecord {
  const TimedElasticBand* band = nullptr;
  std::thread::id thread;
  std::chrono::steady_clock::time_point time;
};

class IterationLog {
 public:
  // The hook also sleeps, so that an iteration lasts long enough for a
  // second thread to take work up even on a loaded machine.
  TebBandOptimizer::EdgeHook Hook(std::chrono::milliseconds pause) {
    return [this, pause](TimedElasticBand* band, double) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        records_.push_back({band, std::this_thread::get_id(),
                            std::chrono::steady_clock::now()});
      }
      std::this_thread::sleep_for(pause);
    };
  }
  std::vector<IterationRecord> Take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<IterationRecord> r;
    r.swap(records_);
    return r;
  }

 private:
  std::mutex mutex_;
  std::vector<IterationRecord> records_;
};

TEST(HomotopyTebPlanner, BothThreadsScreenWhenTheWarmBandEndsDuringTheSearch) {
  // The warm band's first iteration runs beside the class search; when it
  // ends before the search (here: a search made slow), its thread has left,
  // and the screening needs a worker of its own, else all of it runs on
  // the search's thread.
  const Scene scene = StandardScene();
  HomotopyTebPlanner planner(scene.config, nullptr, 2);
  IterationLog log;
  planner.SetEdgeHook(log.Hook(std::chrono::milliseconds(2)));
  std::mutex mutex;
  std::chrono::steady_clock::time_point search_start;
  planner.SetClassSearchHookForTesting([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    std::lock_guard<std::mutex> lock(mutex);
    search_start = std::chrono::steady_clock::now();
  });
  ASSERT_EQ(planner.Plan(scene.request).status, PlanStatus::kOk);
  int cycles_on_two_threads = 0;
  for (int cycle = 0; cycle < 4; ++cycle) {
    log.Take();
    ASSERT_EQ(planner.Plan(scene.request).status, PlanStatus::kOk);
    ASSERT_TRUE(planner.candidates()[0].warm_start);
    ASSERT_GE(planner.candidates().size(), 3u);
    std::set<std::thread::id> after_search;
    for (const IterationRecord& r : log.Take()) {
      std::lock_guard<std::mutex> lock(mutex);
      if (r.time > search_start) after_search.insert(r.thread);
    }
    if (after_search.size() == 2) ++cycles_on_two_threads;
  }
  EXPECT_GE(cycles_on_two_threads, 1);
}

TEST(HomotopyTebPlanner, TheDetourRivalIsFinishedBesideTheKeptBand) {
  // With one band kept by the screening, the warm band and its detour
  // rival are both finished (BandsToFinish), and the one not kept goes on
  // during the screening beside the kept one.  Each iteration sleeps one
  // pause (in the edge hook).  Side by side, the last of the 8 iterations
  // starts about 3 pauses after the first (the warm band's first iteration
  // runs beside the class search, the rival's right after it).  Finished
  // after the screening, the band not kept would start its last 2 or 3
  // iterations only when the kept band's 4 had ended: at least 5 pauses.
  TebConfig config;
  config.selection_screening_keep = 1;
  ASSERT_EQ(config.no_outer_iterations, 4);
  const PlanRequest request = LoopRequest();
  HomotopyTebPlanner planner(config, nullptr, 2);
  IterationLog log;
  // Long against an iteration's own work, also in a sanitizer build.
  const std::chrono::milliseconds pause(30);
  planner.SetEdgeHook(log.Hook(pause));
  int side_by_side = 0;
  for (int trial = 0; trial < 3; ++trial) {
    planner.Reset();
    planner.Plan(request);
    ASSERT_NE(planner.MutableWarmBandForTesting(), nullptr);
    TieLoop(planner.MutableWarmBandForTesting());
    log.Take();
    planner.Plan(request);
    ASSERT_EQ(planner.detour_rivals(), trial + 1);
    ASSERT_EQ(planner.candidates().size(), 2u);  // the warm band, the rival
    for (const CandidateBand& c : planner.candidates()) {
      EXPECT_EQ(c.outer_iterations, config.no_outer_iterations);
    }
    const std::vector<IterationRecord> records = log.Take();
    ASSERT_EQ(records.size(), 2u * config.no_outer_iterations);
    std::set<const TimedElasticBand*> bands;
    for (const IterationRecord& r : records) bands.insert(r.band);
    ASSERT_EQ(bands.size(), 2u);
    if (records.back().time - records.front().time < 4.5 * pause) {
      ++side_by_side;
    }
  }
  EXPECT_GE(side_by_side, 1);
}

}  // namespace
}  // namespace mpteb
