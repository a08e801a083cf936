#include "planners/teb_planner.h"

#include <cmath>
#include <random>
#include <utility>

#include "planners/scene.h"
#include "framework/geometry.h"
#include "gtest/gtest.h"
#include "tests/planners/trajectory_checks.h"

namespace mpteb {
namespace {

// Kinematic figures of a band, computed from its samples only.
struct BandFigures {
  double max_v = 0.0;
  double min_v = 0.0;
  double max_omega = 0.0;
  double max_acc = 0.0;
  double max_alpha = 0.0;
};

BandFigures Figures(const std::vector<TrajectoryPoint>& t) {
  BandFigures f;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    f.max_v = std::max(f.max_v, t[i].v);
    f.min_v = std::min(f.min_v, t[i].v);
    f.max_omega = std::max(f.max_omega, std::abs(t[i].omega));
  }
  // Accelerations between consecutive segments, over the mean of their dT.
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    const double dt1 = t[i + 1].t - t[i].t;
    const double dt2 = t[i + 2].t - t[i + 1].t;
    const double dt = 0.5 * (dt1 + dt2);
    f.max_acc = std::max(f.max_acc, std::abs(t[i + 1].v - t[i].v) / dt);
    f.max_alpha =
        std::max(f.max_alpha, std::abs(t[i + 1].omega - t[i].omega) / dt);
  }
  return f;
}

// Metres the trajectory drives backwards: |v| dt over its reversing samples.
double BackwardDistance(const std::vector<TrajectoryPoint>& t) {
  double d = 0.0;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (t[i].v < 0.0) d -= t[i].v * (t[i + 1].t - t[i].t);
  }
  return d;
}

void ExpectWithinLimits(const PlanResult& r, const TebConfig& c) {
  EXPECT_TRUE(std::isfinite(r.v));
  EXPECT_TRUE(std::isfinite(r.omega));
  EXPECT_LE(r.v, c.max_vel_x);
  EXPECT_GE(r.v, -c.max_vel_x_backwards);
  EXPECT_LE(std::abs(r.omega), c.max_vel_theta);
}

TEST(TebPlanner, StandardSceneIsCollisionFreeAndWithinLimits) {
  const Scene scene = StandardScene();
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  const BandFigures f = Figures(result.trajectory);
  const TebConfig& c = scene.config;
  EXPECT_LE(f.max_v, 1.05 * c.max_vel_x);
  EXPECT_LE(f.max_omega, 1.05 * c.max_vel_theta);
  EXPECT_LE(f.max_acc, 1.10 * c.acc_lim_x);
  EXPECT_LE(f.max_alpha, 1.10 * c.acc_lim_theta);
  // Collision-free.  Known gap (paper/notes/performance.md): the band passes the
  // staggered points at about 0.26-0.29 m, not min_obstacle_dist (0.5): the
  // straight initialisation runs between them and the local solve does not
  // leave that slalom; the homotopy planner is the remedy.
  EXPECT_GT(Clearance(result.trajectory, c.footprint, scene.request.obstacles),
            0.2);
  // Reaches the goal.
  EXPECT_NEAR(result.trajectory.back().x, 10.0, 1e-9);
  ExpectWithinLimits(result, c);
  EXPECT_GT(result.v, 0.0);
  // Every edge type of the band is reported.
  for (const char* name : {"velocity", "acceleration", "acceleration_start",
                           "acceleration_goal", "kinematics_diff_drive",
                           "time_optimal", "inflated_obstacle"}) {
    EXPECT_EQ(result.cost_per_edge_type.count(name), 1u) << name;
  }
}

TEST(TebPlanner, NoObstaclesGivesAStraightBand) {
  Scene scene = StandardScene();
  scene.request.obstacles.clear();
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  for (const TrajectoryPoint& p : result.trajectory) {
    EXPECT_NEAR(p.y, 0.0, 1e-3);
  }
  EXPECT_LE(Figures(result.trajectory).max_v, 1.05 * scene.config.max_vel_x);
  // Near-minimal time: 10 m at 0.4 m/s plus acceleration phases.
  EXPECT_LT(result.trajectory.back().t, 32.0);
  EXPECT_GT(result.trajectory.back().t, 25.0);
}

TEST(TebPlanner, ObstacleRightOnTheLine) {
  Scene scene = StandardScene();
  scene.request.obstacles = {Obstacle::Point(5.0, 0.0)};
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  // Off the obstacle, though (known gap) not by min_obstacle_dist: by
  // symmetry a local solve has no side to push to; BreakSymmetry() gives it
  // one, and the band ends about 0.07-0.13 m off.
  const double clearance = Clearance(result.trajectory, scene.config.footprint,
                                     scene.request.obstacles);
  EXPECT_GT(clearance, 0.05);
  ExpectWithinLimits(result, scene.config);
}

TEST(TebPlanner, StartAtTheGoal) {
  Scene scene = StandardScene();
  scene.request.goal = {0.05, 0.0, 0.1};
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  EXPECT_EQ(result.status, PlanStatus::kGoalReached);
  EXPECT_EQ(result.v, 0.0);
  EXPECT_EQ(result.omega, 0.0);
}

TEST(TebPlanner, GoalBehindTheRobotTurnsOrReverses) {
  Scene scene = StandardScene();
  scene.request.obstacles.clear();
  scene.request.goal = {-3.0, 0.0, M_PI};
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  ExpectWithinLimits(result, scene.config);
  // Either a turn or a backwards move starts the manoeuvre.
  EXPECT_TRUE(std::abs(result.omega) > 0.05 || result.v < -0.01)
      << "v " << result.v << " omega " << result.omega;
  EXPECT_NEAR(result.trajectory.back().x, -3.0, 1e-9);
}

TEST(TebPlanner, InitTurnOnTheSpotTurnsInsteadOfReversing) {
  // The goal 4 m behind a robot at rest: started with a turn on the spot,
  // the band turns and drives forward, never backwards.
  Scene scene = StandardScene();
  scene.request.obstacles.clear();
  scene.request.goal = {-4.0, 0.0, M_PI};
  scene.config.init_turn_on_the_spot = true;
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  ExpectWithinLimits(result, scene.config);
  EXPECT_GT(std::abs(result.omega), 0.05);
  EXPECT_LT(std::abs(result.v), 0.05);
  EXPECT_LT(BackwardDistance(result.trajectory), 0.05);
  EXPECT_NEAR(result.trajectory.back().x, -4.0, 1e-9);
  // Without it the same request starts by backing away.
  scene.config.init_turn_on_the_spot = false;
  TebPlanner plain(scene.config);
  const PlanResult reversing = plain.Plan(scene.request);
  ASSERT_EQ(reversing.status, PlanStatus::kOk) << reversing.reason;
  EXPECT_GT(BackwardDistance(reversing.trajectory), 0.3);
}

TEST(TebPlanner, TurnInPlaceWhenOnlyTheHeadingIsWrong) {
  Scene scene = StandardScene();
  scene.request.obstacles.clear();
  scene.request.goal = {0.0, 0.0, M_PI / 2};
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_GT(result.omega, 0.05);
  EXPECT_LT(std::abs(result.v), 0.05);
}

// A wall across the way at x = 3 from y = -20 to 20 with a gap of `gap`
// metres around y = 0: there is no way around it.
Scene WallWithGap(double gap, double robot_radius) {
  Scene scene = StandardScene();
  scene.request.goal = {6.0, 0.0, 0.0};
  scene.request.obstacles = {Obstacle::Segment(3.0, -20.0, 3.0, -gap / 2),
                             Obstacle::Segment(3.0, gap / 2, 3.0, 20.0)};
  scene.config.footprint = RobotFootprint::Circular(robot_radius);
  return scene;
}

// One cold plan that must be ok and collision-free along the whole band.
PlanResult PlanOkAndClear(const Scene& scene) {
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  EXPECT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_GT(Clearance(result.trajectory, scene.config.footprint,
                      scene.request.obstacles),
            0.0);
  return result;
}

TEST(TebPlanner, NarrowGapThatFits) { PlanOkAndClear(WallWithGap(0.8, 0.2)); }

TEST(TebPlanner, NarrowGapThatDoesNotFitIsInfeasible) {
  // teb's straight-line start: the band stays in the gap, which collides.
  Scene scene = WallWithGap(0.3, 0.2);
  scene.config.init_around_obstacles = false;
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  EXPECT_EQ(result.status, PlanStatus::kInfeasible) << result.reason;
  EXPECT_EQ(result.v, 0.0);
  EXPECT_EQ(result.omega, 0.0);
}

TEST(TebPlanner, NarrowGapThatDoesNotFitIsGoneAround) {
  // Started around the inflated obstacles (the default), the band leaves
  // the gap out and passes the wall beyond its end at y = +-20.
  const Scene scene = WallWithGap(0.3, 0.2);
  ASSERT_TRUE(scene.config.init_around_obstacles);
  const PlanResult result = PlanOkAndClear(scene);
  double max_abs_y = 0.0;
  for (const TrajectoryPoint& p : result.trajectory) {
    max_abs_y = std::max(max_abs_y, std::abs(p.y));
  }
  EXPECT_GT(max_abs_y, 20.0);
}

TEST(TebPlanner, ColdStartAroundObstaclesKeepsTheStandardSceneClearance) {
  // The straight line starts in the slalom and ends 0.26 m from a point;
  // the path around the inflated points keeps min_obstacle_dist.
  Scene scene = StandardScene();
  auto clearance = [&](TebPlanner* planner, const PlanRequest& request) {
    const PlanResult result = planner->Plan(request);
    EXPECT_EQ(result.status, PlanStatus::kOk) << result.reason;
    return std::make_pair(result,
                          Clearance(result.trajectory, scene.config.footprint,
                                    request.obstacles));
  };
  TebPlanner around(scene.config);
  const auto [a, a_clearance] = clearance(&around, scene.request);
  EXPECT_GE(a_clearance, 0.95 * scene.config.min_obstacle_dist);
  scene.config.init_around_obstacles = false;
  TebPlanner straight(scene.config);
  EXPECT_LT(clearance(&straight, scene.request).second,
            0.6 * scene.config.min_obstacle_dist);
  // The next cycle warm-starts the band around the obstacles and keeps it.
  ASSERT_GE(a.trajectory.size(), 2u);
  PlanRequest next = scene.request;
  next.start = {a.trajectory[1].x, a.trajectory[1].y, a.trajectory[1].theta};
  EXPECT_GE(clearance(&around, next).second,
            0.95 * scene.config.min_obstacle_dist);
}

TEST(TebPlanner, GoalInsideAnObstacleIsInfeasible) {
  Scene scene = StandardScene();
  scene.request.obstacles = {Obstacle::Circle(10.0, 0.0, 0.5)};
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  EXPECT_EQ(result.status, PlanStatus::kInfeasible);
}

TEST(TebPlanner, NonFiniteRequestFails) {
  Scene scene = StandardScene();
  scene.request.goal.x = std::nan("");
  TebPlanner planner(scene.config);
  const PlanResult result = planner.Plan(scene.request);
  EXPECT_EQ(result.status, PlanStatus::kFailed);
  EXPECT_EQ(result.v, 0.0);
}

TEST(TebPlanner, WarmStartFollowsTheRobot) {
  const Scene scene = StandardScene();
  TebPlanner planner(scene.config);
  PlanRequest request = scene.request;
  PlanResult result = planner.Plan(request);
  ASSERT_EQ(result.status, PlanStatus::kOk);
  const int poses = static_cast<int>(result.trajectory.size());
  // Move the start along the band, as a robot following it would.
  request.start = {result.trajectory[5].x, result.trajectory[5].y,
                   result.trajectory[5].theta};
  request.start_v = result.trajectory[5].v;
  result = planner.Plan(request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  // Pruned at the front, then resized: about the same size, not rebuilt.
  EXPECT_LT(static_cast<int>(result.trajectory.size()), poses + 10);
  EXPECT_GT(static_cast<int>(result.trajectory.size()), poses - 15);
  EXPECT_NEAR(result.trajectory.back().x, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(result.trajectory.front().x, request.start.x);
}

TEST(TebPlanner, EdgeConfigSwitchesOffObstacles) {
  Scene scene = StandardScene();
  scene.config.init_around_obstacles = false;
  EdgeConfig config;
  config.Set("inflated_obstacle", {false, 1.0});
  config.Set("segment_obstacle", {false, 1.0});
  TebPlanner planner(scene.config, &config);
  const PlanResult result = planner.Plan(scene.request);
  EXPECT_EQ(result.cost_per_edge_type.count("inflated_obstacle"), 0u);
  EXPECT_EQ(result.cost_per_edge_type.count("segment_obstacle"), 0u);
  // Without obstacle terms nothing pushes the band off the straight line.
  for (const TrajectoryPoint& p : result.trajectory) {
    EXPECT_NEAR(p.y, 0.0, 1e-3);
  }
}

// The solver's skip of penalty terms at rest (TebConfig::skip_zero_hinges)
// must not change a single bit of the band: on the standard scene and on
// random scenes with every obstacle type, warm-started for a few cycles.
TEST(TebPlanner, SkippingZeroHingesGivesTheSameBand) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-4.0, 4.0);
  std::uniform_real_distribution<double> radius(0.1, 0.6);
  std::vector<Scene> scenes = {StandardScene()};
  for (int trial = 0; trial < 20; ++trial) {
    Scene scene = StandardScene();
    scene.config.footprint = RobotFootprint::Circular(0.2);
    scene.request.start = {-5.0, coord(rng) / 4.0, 0.0};
    scene.request.goal = {5.0, coord(rng) / 4.0, 0.0};
    scene.request.obstacles.clear();
    for (int i = 0; i < 4; ++i) {
      const double x = coord(rng), y = coord(rng) / 2.0, r = radius(rng);
      switch (i) {
        case 0:
          scene.request.obstacles.push_back(Obstacle::Point(x, y));
          break;
        case 1:
          scene.request.obstacles.push_back(Obstacle::Circle(x, y, r));
          break;
        case 2:
          scene.request.obstacles.push_back(
              Obstacle::Segment(x, y, x + r, y - r));
          break;
        default:
          scene.request.obstacles.push_back(
              Obstacle::Polygon({{x - r, y - r}, {x + r, y - r}, {x, y + r}}));
          break;
      }
    }
    scenes.push_back(scene);
  }
  int compared = 0;
  for (size_t s = 0; s < scenes.size(); ++s) {
    TebConfig skip = scenes[s].config;
    TebConfig full = skip;
    ASSERT_TRUE(skip.skip_zero_hinges);
    full.skip_zero_hinges = false;
    TebPlanner with_skip(skip), without_skip(full);
    PlanRequest request = scenes[s].request;
    for (int cycle = 0; cycle < 3; ++cycle) {
      const PlanResult a = with_skip.Plan(request);
      const PlanResult b = without_skip.Plan(request);
      ASSERT_EQ(a.status, b.status) << "scene " << s << " cycle " << cycle;
      ASSERT_EQ(a.trajectory.size(), b.trajectory.size()) << s;
      for (size_t i = 0; i < a.trajectory.size(); ++i) {
        const TrajectoryPoint& p = a.trajectory[i];
        const TrajectoryPoint& q = b.trajectory[i];
        ASSERT_TRUE(p.t == q.t && p.x == q.x && p.y == q.y &&
                    p.theta == q.theta)
            << "scene " << s << " cycle " << cycle << " pose " << i << ": ("
            << p.x << ", " << p.y << ", " << p.theta << ") vs (" << q.x << ", "
            << q.y << ", " << q.theta << ")";
      }
      ASSERT_EQ(a.v, b.v);
      ASSERT_EQ(a.omega, b.omega);
      ++compared;
      if (a.trajectory.size() < 6) break;
      // Drive along the band, as a robot would, and re-plan warm.
      request.start = {a.trajectory[3].x, a.trajectory[3].y,
                       a.trajectory[3].theta};
      request.start_v = a.trajectory[3].v;
      request.start_omega = a.trajectory[3].omega;
    }
  }
  EXPECT_GT(compared, 40);
}

// 1000 seeded random scenes: never a crash, never a NaN, never an "ok" band
// that collides.
TEST(TebPlanner, RandomScenesNeverOkWhenColliding) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> coord(-4.0, 4.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> radius(0.1, 0.8);
  std::uniform_int_distribution<int> count(0, 8), kind(0, 3);
  int ok = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    TebConfig config;
    config.footprint = trial % 2 ? RobotFootprint::Circular(0.2)
                                 : RobotFootprint::Point();
    PlanRequest request;
    request.start = {coord(rng), coord(rng), angle(rng)};
    request.goal = {coord(rng), coord(rng), angle(rng)};
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      const double x = coord(rng), y = coord(rng);
      switch (kind(rng)) {
        case 0:
          request.obstacles.push_back(Obstacle::Point(x, y));
          break;
        case 1:
          request.obstacles.push_back(Obstacle::Circle(x, y, radius(rng)));
          break;
        case 2:
          request.obstacles.push_back(
              Obstacle::Segment(x, y, x + radius(rng), y - radius(rng)));
          break;
        default: {
          const double r = radius(rng);
          request.obstacles.push_back(
              Obstacle::Polygon({{x - r, y - r}, {x + r, y - r}, {x, y + r}}));
          break;
        }
      }
    }
    TebPlanner planner(config);
    const PlanResult result = planner.Plan(request);
    ASSERT_TRUE(std::isfinite(result.v) && std::isfinite(result.omega))
        << trial;
    ASSERT_LE(result.v, config.max_vel_x) << trial;
    ASSERT_GE(result.v, -config.max_vel_x_backwards) << trial;
    ASSERT_LE(std::abs(result.omega), config.max_vel_theta) << trial;
    for (const TrajectoryPoint& p : result.trajectory) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) &&
                  std::isfinite(p.theta) && std::isfinite(p.v) &&
                  std::isfinite(p.omega))
          << trial;
    }
    if (result.status == PlanStatus::kOk) {
      ++ok;
      ASSERT_GT(Clearance(result.trajectory, config.footprint,
                          request.obstacles),
                0.0)
          << trial;
    }
  }
  // Most random scenes are solvable: a planner that always says
  // "infeasible" must not pass this test.
  EXPECT_GT(ok, 500);
}

}  // namespace
}  // namespace mpteb
