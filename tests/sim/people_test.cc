#include "sim/people.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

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
  // Steering alone: a body that ignores the robot is still pushed off it.
  params.bodies = false;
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

namespace mpteb {
namespace sim {
namespace {

// A walker overtaking a person who stands in the middle of a 2 m corridor
// (walls at y = +-1, no robot): the closest centre distance, and whether
// the walker got past within 30 s.
double Overtake(const PeopleOptions& params, uint64_t behaviour_seed,
                bool* passed, double width = 2.0) {
  World world;
  world.AddObstacle(Obstacle::Segment(-12, -0.5 * width, 12, -0.5 * width));
  world.AddObstacle(Obstacle::Segment(-12, 0.5 * width, 12, 0.5 * width));
  PersonSpec standing;
  standing.id = 1;
  standing.start = Eigen::Vector2d(0.0, 0.0);
  Crowd crowd(&world, {standing, Walker(2, {-6.0, 0.0}, {8.0, 0.0}, 1.3)},
              params, 1, behaviour_seed);
  double closest = std::numeric_limits<double>::infinity();
  *passed = false;
  for (int k = 0; k < 600; ++k) {
    crowd.Step(k * 0.05, 0.05, nullptr);
    const std::vector<Person>& p = crowd.people();
    closest = std::min(closest, (p[0].position - p[1].position).norm());
    if (p[1].position.x() > p[0].position.x() + 1.0) *passed = true;
  }
  return closest;
}

TEST(BodiesTest, OvertakingAStandingPersonInANarrowCorridorKeepsBodiesApart) {
  const double touch = 0.3 + 0.3;
  PeopleOptions bodies;
  PeopleOptions orca;
  orca.model = PeopleModel::kOrca;
  PeopleOptions plain;
  plain.social_force.bodies = false;
  plain.social_force.slow_for_bodies = false;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    for (const PeopleOptions& model : {bodies, orca}) {
      // 2 m leaves 0.7 m beside the standing person for a 0.6 m body: the
      // walker waits behind (social force) or squeezes by (ORCA, whose
      // standing person steps aside) without walking into it.
      bool passed = false;
      EXPECT_GE(Overtake(model, seed, &passed), touch - 0.05);
      // With room to pass, the walker gets by without touching.
      EXPECT_GE(Overtake(model, seed, &passed, 3.0), touch - 0.01);
      EXPECT_TRUE(passed);
    }
    // The model without bodies, kept for old results, walks through.
    bool passed = false;
    EXPECT_LT(Overtake(plain, seed, &passed), touch - 0.05);
  }
}

}  // namespace
}  // namespace sim
}  // namespace mpteb

namespace mpteb {
namespace sim {
namespace {

TEST(BodiesTest, OverlappingPeoplePushApartEquallyAndOpposite) {
  World world;
  SocialForceParams params;
  params.noise_std = 0.0;
  params.strength = 0.0;  // the body force alone
  PersonSpec a;
  a.id = 1;
  a.start = Eigen::Vector2d(0.0, 0.0);
  a.desired_speed = 1.3;  // the same speed cap for both
  PersonSpec b = a;
  b.id = 2;
  b.start = Eigen::Vector2d(0.5, 0.0);  // 0.1 m overlap
  Crowd crowd(&world, {a, b}, params, 1, 2);
  crowd.Step(0.0, 0.05, nullptr);
  const std::vector<Person>& p = crowd.people();
  EXPECT_LT(p[0].velocity.x(), -0.1);
  EXPECT_NEAR(p[0].velocity.x(), -p[1].velocity.x(), 1e-12);
  EXPECT_NEAR(p[0].velocity.y(), 0.0, 1e-12);
  for (int k = 1; k < 40; ++k) crowd.Step(k * 0.05, 0.05, nullptr);
  EXPECT_GE((p[0].position - p[1].position).norm(), 0.6);
  EXPECT_NEAR(p[0].position.x() + p[1].position.x(), 0.5, 1e-9);
  // Without bodies nothing pushes them apart.
  params.bodies = false;
  Crowd plain(&world, {a, b}, params, 1, 2);
  plain.Step(0.0, 0.05, nullptr);
  EXPECT_EQ(plain.people()[0].velocity, Eigen::Vector2d::Zero());
}

// A person who ignores the robot walks into it standing still: the robot's
// body stops it (the robot is not pushed: its state is not the crowd's).
TEST(BodiesTest, APersonIgnoringTheRobotIsStoppedByItsBody) {
  World world;
  SocialForceParams params;
  params.noise_std = 0.0;
  PersonSpec p = Walker(1, {-4.0, 0.0}, {4.0, 0.0}, 1.3);
  p.react_to_robot = 0;
  RobotAgent robot;
  robot.radius = 0.2;
  for (bool bodies : {true, false}) {
    params.bodies = bodies;
    Crowd crowd(&world, {p}, params, 1, 2);
    double closest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 200; ++k) {
      crowd.Step(k * 0.05, 0.05, &robot);
      closest = std::min(closest, crowd.people()[0].position.norm());
    }
    if (bodies) {
      EXPECT_GE(closest, 0.5 - 0.05);
      EXPECT_LT(crowd.people()[0].position.x(), 0.0);  // held behind it
    } else {
      EXPECT_LT(closest, 0.1);  // straight through
    }
  }
}

}  // namespace
}  // namespace sim
}  // namespace mpteb

namespace mpteb {
namespace sim {
namespace {

// CrowdNav's circle crossing: n people on a circle, each walking to the
// point opposite, starts jittered by up to 1 cm (seeded) as CrowdNav's
// scenario generator does, since ORCA agents placed exactly symmetrically
// lock.
TEST(OrcaPeopleTest, TwentyPeopleSwapPlacesAcrossACircleWithoutOverlap) {
  World world;
  PeopleOptions options;
  options.model = PeopleModel::kOrca;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.01, 0.01);
    std::vector<PersonSpec> specs;
    constexpr int kPeople = 20;
    constexpr double kCircle = 4.0;  // m, radius
    for (int i = 0; i < kPeople; ++i) {
      const double a = 2.0 * M_PI * i / kPeople;
      const Eigen::Vector2d start(kCircle * std::cos(a) + jitter(rng),
                                  kCircle * std::sin(a) + jitter(rng));
      specs.push_back(Walker(i + 1, start, -start, -1.0));
    }
    Crowd crowd(&world, specs, options, 1, 2);
    double worst = std::numeric_limits<double>::infinity();
    int arrived_at = -1;
    for (int k = 0; k < 600 && arrived_at < 0; ++k) {
      crowd.Step(k * 0.05, 0.05, nullptr);
      const std::vector<Person>& p = crowd.people();
      bool all = true;
      for (int i = 0; i < kPeople; ++i) {
        all = all && p[i].arrived;
        for (int j = i + 1; j < kPeople; ++j) {
          worst = std::min(worst, (p[i].position - p[j].position).norm() -
                                      p[i].radius - p[j].radius);
        }
      }
      if (all) arrived_at = k;
    }
    EXPECT_GE(worst, -0.01);
    EXPECT_GE(arrived_at, 0) << "not everyone arrived in 30 s";
    // Preferred speed 1 m/s (CrowdNav's) for people without their own.
    EXPECT_DOUBLE_EQ(crowd.people()[0].desired_speed, 1.0);
  }
}

// The robot, visible or not: ORCA people who see it avoid it in full (it
// does not run ORCA); people who do not walk through it (CrowdNav's
// invisible robot: ORCA people have no bodies).
TEST(OrcaPeopleTest, PeopleAvoidTheRobotOnlyWhenTheySeeIt) {
  World world;
  PeopleOptions options;
  options.model = PeopleModel::kOrca;
  RobotAgent robot;
  robot.radius = 0.3;
  for (const bool visible : {true, false}) {
    PersonSpec p = Walker(1, {-4.0, 0.02}, {4.0, 0.02}, 1.0);
    p.react_to_robot = visible ? 1 : 0;
    Crowd crowd(&world, {p}, options, 1, 2);
    double closest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 200; ++k) {
      crowd.Step(k * 0.05, 0.05, &robot);
      closest = std::min(closest, crowd.people()[0].position.norm());
    }
    EXPECT_TRUE(crowd.people()[0].arrived);
    if (visible) {
      EXPECT_GE(closest, 0.6 - 0.01);
    } else {
      EXPECT_LT(closest, 0.1);
    }
  }
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
