#include "planners/dwa_planner.h"

#include <cmath>
#include <random>

#include "framework/geometry.h"
#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "planners/planner_factory.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

TebConfig Robot() {
  TebConfig robot;
  robot.footprint = RobotFootprint::Circular(0.2);
  return robot;
}

// Unicycle the test drives with the planner's commands: velocities move
// toward the command within the acceleration limits, then the pose moves.
struct Unicycle {
  Pose2d pose;
  double v = 0.0;
  double omega = 0.0;
  void Step(double cmd_v, double cmd_omega, const TebConfig& robot,
            double period) {
    const int substeps = 10;
    const double dt = period / substeps;
    for (int i = 0; i < substeps; ++i) {
      v += std::clamp(cmd_v - v, -robot.acc_lim_x * dt, robot.acc_lim_x * dt);
      omega += std::clamp(cmd_omega - omega, -robot.acc_lim_theta * dt,
                          robot.acc_lim_theta * dt);
      pose.x += v * dt * std::cos(pose.theta + 0.5 * omega * dt);
      pose.y += v * dt * std::sin(pose.theta + 0.5 * omega * dt);
      pose.theta = NormalizeAngle(pose.theta + omega * dt);
    }
  }
};

struct LoopResult {
  bool reached = false;
  double time = 0.0;
  double min_clearance = std::numeric_limits<double>::infinity();
  Pose2d final_pose;
};

// Runs the planner at 10 Hz until kGoalReached or `max_time`.
LoopResult ClosedLoop(DwaPlanner* planner, const TebConfig& robot,
                      PlanRequest request, double max_time) {
  Unicycle u;
  u.pose = request.start;
  LoopResult out;
  for (double t = 0.0; t < max_time; t += 0.1) {
    request.start = u.pose;
    request.start_v = u.v;
    request.start_omega = u.omega;
    const PlanResult r = planner->Plan(request);
    for (const Obstacle& o : request.obstacles) {
      out.min_clearance = std::min(
          out.min_clearance,
          robot.footprint.Distance(u.pose.x, u.pose.y, u.pose.theta, o));
    }
    if (r.status == PlanStatus::kGoalReached) {
      out.reached = true;
      out.time = t;
      break;
    }
    u.Step(r.v, r.omega, robot, 0.1);
  }
  out.final_pose = u.pose;
  return out;
}

TEST(DwaPlanner, ReachesTheGoalInAnEmptyWorld) {
  const TebConfig robot = Robot();
  DwaPlanner planner(robot, DwaConfig());
  PlanRequest request;
  request.start = {0.0, 0.0, 0.0};
  request.goal = {4.0, 1.0, 0.0};
  const LoopResult r = ClosedLoop(&planner, robot, request, 40.0);
  EXPECT_TRUE(r.reached);
  EXPECT_NEAR(r.final_pose.x, 4.0, robot.xy_goal_tolerance + 1e-9);
  EXPECT_NEAR(r.final_pose.y, 1.0, robot.xy_goal_tolerance + 1e-9);
  // About 4.1 m at <= 0.4 m/s plus turning.
  EXPECT_LT(r.time, 25.0);
}

TEST(DwaPlanner, AvoidsAnObstacleOnTheLine) {
  const TebConfig robot = Robot();
  DwaPlanner planner(robot, DwaConfig());
  PlanRequest request;
  request.start = {0.0, 0.0, 0.0};
  request.goal = {6.0, 0.0, 0.0};
  request.obstacles.push_back(Obstacle::Circle(3.0, 0.02, 0.3));
  const LoopResult r = ClosedLoop(&planner, robot, request, 60.0);
  EXPECT_TRUE(r.reached);
  EXPECT_GT(r.min_clearance, 0.0);
}

TEST(DwaPlanner, CommandsAreFiniteAndWithinTheLimitsForRandomRequests) {
  TebConfig robot = Robot();
  DwaConfig config;
  config.allow_backwards = true;
  DwaPlanner planner(robot, config);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    PlanRequest request;
    request.start = {u(rng), u(rng), u(rng)};
    request.start_v = speed(rng);
    request.start_omega = speed(rng);
    request.goal = {u(rng), u(rng), u(rng)};
    for (int i = 0; i < 5; ++i) {
      request.obstacles.push_back(Obstacle::Circle(u(rng), u(rng), 0.3));
    }
    PredictedPerson p;
    p.id = trial;
    p.position = {u(rng), u(rng)};
    p.velocity = {speed(rng), speed(rng)};
    request.people.push_back(p);
    if (trial % 10 == 0) planner.Reset();
    const PlanResult r = planner.Plan(request);
    ASSERT_TRUE(std::isfinite(r.v) && std::isfinite(r.omega)) << trial;
    EXPECT_LE(r.v, robot.max_vel_x + 1e-12) << trial;
    EXPECT_GE(r.v, -robot.max_vel_x_backwards - 1e-12) << trial;
    EXPECT_LE(std::abs(r.omega), robot.max_vel_theta + 1e-12) << trial;
    if (r.status != PlanStatus::kOk) {
      EXPECT_EQ(r.v, 0.0);
      EXPECT_EQ(r.omega, 0.0);
    } else {
      EXPECT_FALSE(r.trajectory.empty());
    }
  }
}

TEST(DwaPlanner, ForwardOnlyByDefault) {
  const TebConfig robot = Robot();
  DwaPlanner planner(robot, DwaConfig());
  PlanRequest request;
  request.start = {0.0, 0.0, 0.0};
  request.start_v = -0.2;
  request.goal = {3.0, 0.0, 0.0};
  const PlanResult r = planner.Plan(request);
  EXPECT_GE(r.v, 0.0);
}

TEST(DwaPlanner, InfeasibleWhenBoxedIn) {
  const TebConfig robot = Robot();
  DwaPlanner planner(robot, DwaConfig());
  PlanRequest request;
  request.start = {0.0, 0.0, 0.0};
  request.goal = {5.0, 0.0, 0.0};
  // Four people converging on a robot at rest: standing still collides too.
  for (int i = 0; i < 4; ++i) {
    const double a = i * M_PI / 2.0;
    PredictedPerson p;
    p.id = i;
    p.position = 1.0 * Eigen::Vector2d(std::cos(a), std::sin(a));
    p.velocity = -1.0 * Eigen::Vector2d(std::cos(a), std::sin(a));
    request.people.push_back(p);
  }
  PlanResult r = planner.Plan(request);
  EXPECT_EQ(r.status, PlanStatus::kInfeasible) << r.reason;
  EXPECT_EQ(r.v, 0.0);
  EXPECT_EQ(r.omega, 0.0);

  // At full speed with a wall just ahead: the window cannot stop in time.
  PlanRequest fast;
  fast.start = {0.0, 0.0, 0.0};
  fast.start_v = 0.4;
  fast.goal = {5.0, 0.0, 0.0};
  fast.obstacles.push_back(Obstacle::Segment(0.4, -2.0, 0.4, 2.0));
  r = planner.Plan(fast);
  EXPECT_EQ(r.status, PlanStatus::kInfeasible) << r.reason;
  EXPECT_EQ(r.v, 0.0);
  EXPECT_EQ(r.omega, 0.0);
}

TEST(DwaPlanner, RotatesInPlaceAtTheGoal) {
  const TebConfig robot = Robot();
  DwaPlanner planner(robot, DwaConfig());
  PlanRequest request;
  request.start = {2.0, 0.0, 0.0};
  request.goal = {2.05, 0.0, M_PI / 2.0};
  PlanResult r = planner.Plan(request);
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.v, 0.0);
  EXPECT_GT(r.omega, 0.0);
  // Closed loop: it turns until within the yaw tolerance, then stops.
  const LoopResult loop = ClosedLoop(&planner, robot, request, 20.0);
  EXPECT_TRUE(loop.reached);
  EXPECT_LE(std::abs(NormalizeAngle(loop.final_pose.theta - M_PI / 2.0)),
            robot.yaw_goal_tolerance + 1e-9);
  EXPECT_NEAR(loop.final_pose.x, 2.0, 0.05);

  // Already there.
  request.start.theta = M_PI / 2.0 - 0.1;
  r = planner.Plan(request);
  EXPECT_EQ(r.status, PlanStatus::kGoalReached);
  EXPECT_EQ(r.v, 0.0);
  EXPECT_EQ(r.omega, 0.0);
}

TEST(DwaPlanner, RotatesInPlaceWhenFacingAwayFromTheGoal) {
  const TebConfig robot = Robot();
  DwaPlanner planner(robot, DwaConfig());
  PlanRequest request;
  request.start = {0.0, 0.0, 0.0};
  request.goal = {-3.0, 0.5, 0.0};
  const PlanResult r = planner.Plan(request);
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.v, 0.0);
  EXPECT_GT(r.omega, 0.0);  // the goal is slightly to the left of behind
}

TEST(DwaPlanner, TrajectoryIsTheChosenRollout) {
  const TebConfig robot = Robot();
  DwaPlanner planner(robot, DwaConfig());
  PlanRequest request;
  request.start = {0.0, 0.0, 0.0};
  request.start_v = 0.3;
  request.goal = {5.0, 0.0, 0.0};
  const PlanResult r = planner.Plan(request);
  ASSERT_EQ(r.status, PlanStatus::kOk);
  ASSERT_GE(r.trajectory.size(), 2u);
  EXPECT_DOUBLE_EQ(r.trajectory.back().t, DwaConfig().sim_time);
  EXPECT_DOUBLE_EQ(r.trajectory.front().v, r.v);
  EXPECT_GT(r.trajectory.back().x, 0.3);
}

TEST(DwaPlanner, FactoryReadsTheDwaSection) {
  EXPECT_EQ(PlannerNames().front(), "dwa");
  const PlannerParams params = ReadPlannerParams(
      YAML::Load("{max_vel_x: 0.3, dwa: {sim_time: 2.5, vx_samples: 6}}"),
      "params.yaml");
  EXPECT_DOUBLE_EQ(params.dwa.sim_time, 2.5);
  EXPECT_EQ(params.dwa.vx_samples, 6);
  EXPECT_DOUBLE_EQ(params.teb.max_vel_x, 0.3);
  const auto planner = CreatePlanner("dwa", params);
  EXPECT_STREQ(planner->Name(), "dwa");
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ReadPlannerParams(YAML::Load(yaml), "params.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DwaPlanner, BadDwaKeysAreInputErrors) {
  EXPECT_THAT(ErrorOf("{dwa: {sim_tme: 2}}"),
              HasSubstr("params.yaml: key 'dwa.sim_tme': unknown key (did "
                        "you mean 'sim_time'?)"));
  EXPECT_THAT(ErrorOf("{dwa: {vx_samples: 0}}"),
              HasSubstr("key 'dwa.vx_samples'"));
  EXPECT_THAT(ErrorOf("{dwa: {vx_samples: 0}}"), HasSubstr("[1, 200]"));
  EXPECT_THAT(ErrorOf("{dwa: {sim_time: -1}}"),
              HasSubstr("key 'dwa.sim_time'"));
  EXPECT_THAT(ErrorOf("{dwa: {occdist_scale: .nan}}"), HasSubstr("finite"));
  EXPECT_THAT(ErrorOf("{dwa: {allow_backwards: 3}}"),
              HasSubstr("key 'dwa.allow_backwards'"));
  EXPECT_THAT(ErrorOf("{dwa: 3}"), HasSubstr("key 'dwa'"));
}

}  // namespace
}  // namespace mpteb
