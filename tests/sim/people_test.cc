#include "sim/people.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gtest/gtest.h"

namespace mpteb {
namespace sim {
namespace {

PersonSpec Walker(int id, Eigen::Vector2d start, Eigen::Vector2d goal,
                  double speed = 1.2) {
  PersonSpec p;
  p.id = id;
  p.start = start;
  p.waypoints = {goal};
  p.desired_speed = speed;
  return p;
}

TEST(SocialForceTest, MoussaidForceBrakesAndTurnsRightHeadOn) {
  SocialForceParams params;
  // Other person straight ahead (+x), approaching: relative velocity +x.
  const Eigen::Vector2d f = MoussaidForce(params, Eigen::Vector2d(1, 0), 2.0,
                                          Eigen::Vector2d(2.4, 0));
  EXPECT_LT(f.x(), 0.0);  // brakes
  EXPECT_LT(f.y(), 0.0);  // turns right (tie broken to the right)
  // Other slightly to the left: pushed to the right, more than straight on.
  const Eigen::Vector2d g = MoussaidForce(
      params, Eigen::Vector2d(1, 0.1).normalized(), 2.0, Eigen::Vector2d(2.4, 0));
  EXPECT_LT(g.y(), 0.0);
  // Other slightly to the right: pushed to the left.
  const Eigen::Vector2d h = MoussaidForce(
      params, Eigen::Vector2d(1, -0.1).normalized(), 2.0, Eigen::Vector2d(2.4, 0));
  EXPECT_GT(h.y(), 0.0);
  // Decays with distance.
  const Eigen::Vector2d far = MoussaidForce(params, Eigen::Vector2d(1, 0), 6.0,
                                            Eigen::Vector2d(2.4, 0));
  EXPECT_LT(far.norm(), 0.5 * f.norm());
}

double RunHeadOn(double noise, uint64_t behaviour_seed, double* min_distance,
                 bool* both_arrived) {
  World world;
  SocialForceParams params;
  params.noise_std = noise;
  Crowd crowd(&world,
              {Walker(1, {-5.0, 0.0}, {5.0, 0.0}), Walker(2, {5.0, 0.0}, {-5.0, 0.0})},
              params, 1, behaviour_seed);
  *min_distance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 400; ++k) {
    crowd.Step(k * 0.05, 0.05, nullptr);
    *min_distance = std::min(*min_distance, (crowd.people()[0].position -
                                             crowd.people()[1].position).norm());
  }
  *both_arrived = crowd.people()[0].arrived && crowd.people()[1].arrived;
  return crowd.people()[0].position.x();
}

TEST(SocialForceTest, TwoPeopleWalkingTowardEachOtherPassWithoutOverlap) {
  for (double noise : {0.0, 0.1}) {
    double min_distance = 0.0;
    bool arrived = false;
    const double x = RunHeadOn(noise, 7, &min_distance, &arrived);
    SCOPED_TRACE(noise);
    EXPECT_GT(min_distance, 0.6);  // the two radii
    EXPECT_TRUE(arrived);
    EXPECT_GT(x, 4.5);
  }
}

TEST(SocialForceTest, PersonReachesGoalAroundObstacle) {
  World world;
  // A 2 m box right on the straight line, and a wall behind the goal.
  world.AddObstacle(Obstacle::Polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}));
  SocialForceParams params;
  params.noise_std = 0.0;
  Crowd crowd(&world, {Walker(1, {-4.0, 0.0}, {4.0, 0.0})}, params, 1, 2);
  double min_clearance = std::numeric_limits<double>::infinity();
  int arrival_step = -1;
  for (int k = 0; k < 600 && arrival_step < 0; ++k) {
    crowd.Step(k * 0.05, 0.05, nullptr);
    const Person& p = crowd.people()[0];
    min_clearance = std::min(min_clearance, world.Distance(p.position) - p.radius);
    if (p.arrived) arrival_step = k;
  }
  ASSERT_GE(arrival_step, 0) << "did not arrive in 30 s";
  EXPECT_LT((crowd.people()[0].position - Eigen::Vector2d(4, 0)).norm(), 0.31);
  EXPECT_GT(min_clearance, 0.0);  // never touched the box
  // Around a 2 m box: longer than 8 m but not absurdly (speed 1.2 m/s).
  EXPECT_GT(arrival_step * 0.05, 8.0 / 1.2);
  EXPECT_LT(arrival_step * 0.05, 15.0);
}

std::vector<Eigen::Vector2d> Trajectory(uint64_t population_seed,
                                        uint64_t behaviour_seed, double noise) {
  World world;
  world.AddObstacle(Obstacle::Circle(0.0, 0.5, 0.4));
  SocialForceParams params;
  params.noise_std = noise;
  std::vector<PersonSpec> specs = {Walker(1, {-4, 0}, {4, 0}, -1.0),
                                   Walker(2, {4, 0.2}, {-4, 0}, -1.0),
                                   Walker(3, {0, -4}, {0, 4}, -1.0)};
  Crowd crowd(&world, specs, params, population_seed, behaviour_seed);
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < 200; ++k) {
    crowd.Step(k * 0.05, 0.05, nullptr);
    for (const Person& p : crowd.people()) out.push_back(p.position);
  }
  return out;
}

TEST(SocialForceTest, SameSeedSameTrajectoriesDifferentSeedDifferent) {
  const auto a = Trajectory(11, 22, 0.2);
  const auto b = Trajectory(11, 22, 0.2);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  // Other behaviour noise.
  const auto c = Trajectory(11, 23, 0.2);
  double diff = 0.0;
  for (size_t i = 0; i < a.size(); ++i) diff = std::max(diff, (a[i] - c[i]).norm());
  EXPECT_GT(diff, 0.01);
  // Other population: other desired speeds.
  const auto d = Trajectory(12, 22, 0.2);
  diff = 0.0;
  for (size_t i = 0; i < a.size(); ++i) diff = std::max(diff, (a[i] - d[i]).norm());
  EXPECT_GT(diff, 0.05);
  // Without noise the behaviour seed does not matter.
  const auto e = Trajectory(11, 1, 0.0);
  const auto f = Trajectory(11, 2, 0.0);
  for (size_t i = 0; i < e.size(); ++i) ASSERT_EQ(e[i], f[i]);
}

TEST(SocialForceTest, SampledDesiredSpeedsFollowThePopulation) {
  World world;
  SocialForceParams params;
  std::vector<PersonSpec> specs;
  for (int i = 0; i < 400; ++i) {
    specs.push_back(Walker(i, {i * 1.0, 0.0}, {i * 1.0, 10.0}, -1.0));
  }
  specs[5].desired_speed = 0.7;
  Crowd crowd(&world, specs, params, 5, 6);
  double sum = 0.0;
  double sq = 0.0;
  for (const Person& p : crowd.people()) {
    sum += p.desired_speed;
    sq += p.desired_speed * p.desired_speed;
    EXPECT_GE(p.desired_speed, params.desired_speed_min);
    EXPECT_LE(p.desired_speed, params.desired_speed_max);
  }
  const double mean = sum / 400;
  EXPECT_NEAR(mean, 1.34, 0.05);
  EXPECT_NEAR(std::sqrt(sq / 400 - mean * mean), 0.26, 0.05);
  EXPECT_DOUBLE_EQ(crowd.people()[5].desired_speed, 0.7);
}

double LateralDeviation(bool react) {
  World world;
  SocialForceParams params;
  params.noise_std = 0.0;
  PersonSpec p = Walker(1, {-4, 0}, {4, 0});
  p.react_to_robot = react ? 1 : 0;
  Crowd crowd(&world, {p}, params, 1, 2);
  RobotAgent robot;
  robot.position = Eigen::Vector2d(0.0, 0.05);
  robot.radius = 0.2;
  double deviation = 0.0;
  for (int k = 0; k < 100; ++k) {
    crowd.Step(k * 0.05, 0.05, &robot);
    deviation = std::max(deviation, std::abs(crowd.people()[0].position.y()));
  }
  return deviation;
}

TEST(SocialForceTest, RobotSwitchMakesPeopleReactOrIgnore) {
  EXPECT_LT(LateralDeviation(false), 1e-9);  // a scripted actor walks through
  EXPECT_GT(LateralDeviation(true), 0.3);
}

TEST(SocialForceTest, LoopReturnsToStartAndStopStays) {
  World world;
  SocialForceParams params;
  params.noise_std = 0.0;
  PersonSpec loop = Walker(1, {0, 0}, {3, 0});
  loop.at_end = EndBehaviour::kLoop;
  PersonSpec stop = Walker(2, {0, 5}, {3, 5});
  Crowd crowd(&world, {loop, stop}, params, 1, 2);
  double min_back = 10.0;
  for (int k = 0; k < 160; ++k) {  // 8 s: there (2.5 s) and back
    crowd.Step(k * 0.05, 0.05, nullptr);
    if (k > 80) min_back = std::min(min_back, crowd.people()[0].position.norm());
  }
  EXPECT_LT(min_back, 0.35);
  EXPECT_FALSE(crowd.people()[0].arrived);
  EXPECT_TRUE(crowd.people()[1].arrived);
  EXPECT_LT((crowd.people()[1].position - Eigen::Vector2d(3, 5)).norm(), 0.35);
  EXPECT_LT(crowd.people()[1].velocity.norm(), 0.05);
}

// A wall across the way with a 1 m door: the walker goes through it.
double DoorPassTime(bool nearest_only) {
  World world;
  world.AddObstacle(Obstacle::Segment(0, -5, 0, -0.5));
  world.AddObstacle(Obstacle::Segment(0, 0.5, 0, 5));
  SocialForceParams params;
  params.noise_std = 0.0;
  params.wall_nearest_only = nearest_only;
  Crowd crowd(&world, {Walker(1, {-3, 0.1}, {3, 0.1}, 1.0)}, params, 1, 2);
  for (int k = 0; k < 400; ++k) {
    crowd.Step(k * 0.05, 0.05, nullptr);
    if (crowd.people()[0].arrived) return k * 0.05;
  }
  return -1.0;
}

TEST(SocialForceTest, PeopleWalkThroughAOneMetreDoor) {
  const double t = DoorPassTime(true);
  EXPECT_GT(t, 5.0);
  EXPECT_LT(t, 9.0);
  // Summing the repulsion of both frame ends stalls the walker (why the
  // default is the nearest obstacle only).
  EXPECT_LT(DoorPassTime(false), 0.0);
}

TEST(SocialForceTest, WallRepulsionKeepsPeopleOffAWallAlongTheirPath) {
  World world;
  world.AddObstacle(Obstacle::Segment(-5, 0.45, 5, 0.45));
  SocialForceParams params;
  params.noise_std = 0.0;
  Crowd crowd(&world, {Walker(1, {-4, 0}, {4, 0})}, params, 1, 2);
  double closest = 10.0;
  for (int k = 0; k < 200; ++k) {
    crowd.Step(k * 0.05, 0.05, nullptr);
    closest = std::min(closest, 0.45 - crowd.people()[0].position.y());
  }
  EXPECT_GT(closest, 0.3);  // the radius
  EXPECT_TRUE(crowd.people()[0].arrived);
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
