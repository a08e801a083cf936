#include "sim/simulator.h"

#include <cmath>
#include <memory>

#include "gtest/gtest.h"
#include "pcl/point_cloud.h"
#include "pcl/point_types.h"
#include "sim/recording.h"
#include "sim/scenario.h"

namespace mpteb {
namespace sim {
namespace {

// No sensors, ground-truth perception: the fastest episode.
Scenario Bare() {
  Scenario s;
  s.lidar.enabled = false;
  s.camera.enabled = false;
  s.perception.mode = PerceptionOptions::Mode::kGroundTruth;
  s.simulation.duration = 20.0;
  s.social_force.noise_std = 0.0;
  return s;
}

PersonSpec Standing(int id, double x, double y) {
  PersonSpec p;
  p.id = id;
  p.start = Eigen::Vector2d(x, y);
  p.react_to_robot = 0;
  return p;
}

TEST(SimulatorTest, RobotDrivingIntoAStandingPersonIsRobotOnPerson) {
  Scenario s = Bare();
  s.people = {Standing(4, 2.0, 0.0)};
  Simulator sim(std::move(s));
  // The robot pushes the person ahead for 4 s, the body force bouncing it
  // off and on: one collision.
  for (int k = 0; k < 80; ++k) sim.Step(0.5, 0.0);
  ASSERT_EQ(sim.log().collisions.size(), 1u);
  const Collision& c = sim.log().collisions[0];
  EXPECT_EQ(c.fault, Collision::Fault::kRobotOnPerson);
  EXPECT_EQ(c.person_id, 4);
  EXPECT_NEAR(c.robot_approach_speed, 0.5, 1e-9);
  EXPECT_NEAR(c.person_approach_speed, 0.0, 1e-9);
  // Contact at centre distance 0.5: the robot at x = 1.5, reached after the
  // 1 s ramp (0.25 m) and 2.5 s more at 0.5 m/s.
  EXPECT_NEAR(c.time, 3.5, 0.06);
  const EpisodeMetrics m = sim.Metrics();
  EXPECT_EQ(m.collisions_robot_on_person, 1);
  EXPECT_EQ(m.collisions_person_on_robot, 0);
  EXPECT_LT(m.min_distance_surface, 0.0);
  EXPECT_NEAR(m.min_distance_centre - m.min_distance_surface, 0.5, 1e-12);
}

TEST(SimulatorTest, PersonWalkingIntoAStandingRobotIsPersonOnRobot) {
  Scenario s = Bare();
  PersonSpec p = Standing(2, 3.0, 0.0);
  p.waypoints = {Eigen::Vector2d(-3.0, 0.0)};
  p.desired_speed = 1.2;
  s.people = {p};
  Simulator sim(std::move(s));
  for (int k = 0; k < 60; ++k) sim.Step(0.0, 0.0);
  ASSERT_EQ(sim.log().collisions.size(), 1u);
  const Collision& c = sim.log().collisions[0];
  EXPECT_EQ(c.fault, Collision::Fault::kPersonOnRobot);
  EXPECT_EQ(c.person_id, 2);
  EXPECT_NEAR(c.robot_approach_speed, 0.0, 1e-12);
  EXPECT_GT(c.person_approach_speed, 1.0);
  const EpisodeMetrics m = sim.Metrics();
  EXPECT_EQ(m.collisions_person_on_robot, 1);
  EXPECT_EQ(m.collisions_robot_on_person, 0);
}

// A replayed person whose recording starts inside the robot walked into
// it, however the robot was moving: it could not have seen them coming.
TEST(SimulatorTest, APersonAppearingInsideTheRobotIsPersonOnRobot) {
  Scenario s = Bare();
  RecordedPerson recorded;
  recorded.id = 7;
  // Appears 0.25 m ahead of where the robot will be at 1 s, walks away.
  recorded.times = {1.0, 2.0, 3.0};
  recorded.positions = {{0.5, 0.0}, {1.0, 0.0}, {1.5, 0.0}};
  PersonSpec p;
  p.id = 7;
  p.react_to_robot = 0;
  p.desired_speed = 0.0;
  p.replay = std::make_shared<const ReplayTrack>(recorded, 0.0, 3.0,
                                                 Eigen::Vector2d::Zero());
  p.start = recorded.positions[0];
  s.people = {p};
  s.robot.max_acc = 10.0;
  Simulator sim(std::move(s));
  for (int k = 0; k < 20; ++k) sim.Step(0.3, 0.0);
  ASSERT_EQ(sim.log().collisions.size(), 1u);
  const Collision& c = sim.log().collisions[0];
  EXPECT_NEAR(c.time, 1.0, 0.06);
  EXPECT_GT(c.robot_approach_speed, 0.2);  // the robot drove toward them
  EXPECT_EQ(c.fault, Collision::Fault::kPersonOnRobot);
}

TEST(SimulatorTest, ARobotStandingStillIsNeverAtFault) {
  using Fault = Collision::Fault;
  EXPECT_EQ(ClassifyPersonContact(0.0, 0.0), Fault::kPersonOnRobot);
  // Pushed into a robot that stands or turns on the spot.
  EXPECT_EQ(ClassifyPersonContact(0.005, -0.2), Fault::kPersonOnRobot);
  EXPECT_EQ(ClassifyPersonContact(0.5, 0.3), Fault::kRobotOnPerson);
  EXPECT_EQ(ClassifyPersonContact(0.3, 0.5), Fault::kPersonOnRobot);
  EXPECT_EQ(ClassifyPersonContact(0.5, 0.5), Fault::kRobotOnPerson);  // tie
}

TEST(SimulatorTest, BothMovingTheFasterIsAtFault) {
  Scenario s = Bare();
  PersonSpec p = Standing(1, 3.0, 0.0);
  p.waypoints = {Eigen::Vector2d(-3.0, 0.0)};
  p.desired_speed = 0.3;  // slower than the robot
  s.people = {p};
  s.robot.max_acc = 10.0;
  Simulator sim(std::move(s));
  for (int k = 0; k < 60 && sim.log().collisions.empty(); ++k) sim.Step(0.8, 0.0);
  ASSERT_EQ(sim.log().collisions.size(), 1u);
  EXPECT_EQ(sim.log().collisions[0].fault, Collision::Fault::kRobotOnPerson);
  EXPECT_GT(sim.log().collisions[0].person_approach_speed, 0.2);
}

TEST(SimulatorTest, WallCollisionIsRecordedAndCanEndTheEpisode) {
  Scenario s = Bare();
  s.world.AddObstacle(Obstacle::Circle(5.0, 5.0, 0.5));
  s.world.AddObstacle(Obstacle::Segment(1.5, -1.0, 1.5, 1.0));
  s.simulation.end_on_collision = true;
  Simulator sim(std::move(s));
  int steps = 0;
  while (!sim.done()) {
    sim.Step(0.5, 0.0);
    ++steps;
  }
  EXPECT_EQ(sim.end(), Simulator::End::kCollision);
  ASSERT_EQ(sim.log().collisions.size(), 1u);
  EXPECT_EQ(sim.log().collisions[0].fault, Collision::Fault::kRobotOnWorld);
  EXPECT_EQ(sim.log().collisions[0].obstacle_index, 1);
  EXPECT_NEAR(sim.robot().x, 1.3, 0.03);
  EXPECT_LT(steps, 40);
}

TEST(SimulatorTest, ReachingTheGoalEndsTheEpisodeWithSuccess) {
  Scenario s = Bare();
  s.goal = Eigen::Vector2d(2.0, 0.0);
  s.people = {Standing(1, 1.0, 3.0)};
  Simulator sim(std::move(s));
  while (!sim.done()) sim.Step(0.5, 0.0);
  EXPECT_EQ(sim.end(), Simulator::End::kGoal);
  const EpisodeMetrics m = sim.Metrics();
  EXPECT_TRUE(m.success);
  EXPECT_TRUE(m.reached_goal);
  EXPECT_FALSE(m.timeout);
  EXPECT_NEAR(m.path_length, 1.8, 0.06);
  // Sampled every 0.05 s: the closest sample is within 2.5 cm of x = 1.
  EXPECT_NEAR(m.min_distance_centre, 3.0, 1e-3);
  EXPECT_NEAR(m.min_distance_surface, 3.0 - 0.5, 1e-3);
  EXPECT_EQ(m.social_intrusions, 1);
  EXPECT_EQ(m.personal_intrusions, 0);
}

Scenario Crossing(uint64_t behaviour_seed, uint64_t sensor_seed) {
  Scenario s;
  s.source = "crossing";
  s.world.AddObstacle(Obstacle::Segment(-2, -6, 12, -6));
  s.world.AddObstacle(Obstacle::Segment(-2, 6, 12, 6));
  s.world.AddObstacle(Obstacle::Segment(12, -6, 12, 6));
  s.simulation.duration = 8.0;
  s.simulation.behaviour_seed = behaviour_seed;
  s.simulation.sensor_seed = sensor_seed;
  PersonSpec a;
  a.id = 1;
  a.start = Eigen::Vector2d(4.0, -3.0);
  a.waypoints = {Eigen::Vector2d(5.0, 4.0)};
  a.desired_speed = 1.0;
  PersonSpec b;
  b.id = 2;
  b.start = Eigen::Vector2d(5.0, 3.0);
  b.waypoints = {Eigen::Vector2d(4.0, -4.0)};
  b.desired_speed = 1.0;
  s.people = {a, b};
  ValidateScenario(s);
  return s;
}

void RunToEnd(Simulator* sim) {
  while (!sim->done()) sim->Step(0.2, 0.0);
}

TEST(SimulatorTest, SameSeedsIdenticalEpisodesOtherSeedsDiffer) {
  Simulator a(Crossing(1, 1));
  Simulator b(Crossing(1, 1));
  RunToEnd(&a);
  RunToEnd(&b);
  ASSERT_EQ(a.log().person_positions.size(), b.log().person_positions.size());
  for (size_t i = 0; i < a.log().person_positions.size(); ++i) {
    ASSERT_EQ(a.log().person_positions[i], b.log().person_positions[i]);
  }
  ASSERT_EQ(a.tracks().size(), b.tracks().size());
  for (size_t i = 0; i < a.tracks().size(); ++i) {
    EXPECT_EQ(a.tracks()[i].id, b.tracks()[i].id);
    EXPECT_EQ(a.tracks()[i].position, b.tracks()[i].position);
  }
  EXPECT_EQ(a.lidar_scan().ranges, b.lidar_scan().ranges);
  EXPECT_EQ(cv::norm(a.camera_frame().depth != b.camera_frame().depth), 0.0);

  // Other behaviour noise: other walks.
  Simulator c(Crossing(2, 1));
  RunToEnd(&c);
  double diff = 0.0;
  for (size_t i = 0; i < a.log().person_positions.size(); ++i) {
    diff = std::max(diff, (a.log().person_positions[i] - c.log().person_positions[i]).norm());
  }
  EXPECT_GT(diff, 0.01);
  // Other sensor noise: the same walks, other measurements.
  Simulator d(Crossing(1, 2));
  RunToEnd(&d);
  for (size_t i = 0; i < a.log().person_positions.size(); ++i) {
    ASSERT_EQ(a.log().person_positions[i], d.log().person_positions[i]);
  }
  EXPECT_NE(a.lidar_scan().ranges, d.lidar_scan().ranges);
}

TEST(SimulatorTest, SimulatedPerceptionTracksThePeopleLikeGroundTruth) {
  Scenario truth_scenario = Crossing(1, 1);
  truth_scenario.perception.mode = PerceptionOptions::Mode::kGroundTruth;
  Simulator truth(std::move(truth_scenario));
  Simulator simulated(Crossing(1, 1));
  for (int k = 0; k < 40; ++k) {  // 4 s: before the two meet
    truth.Step(0.2, 0.0);
    simulated.Step(0.2, 0.0);
  }
  ASSERT_EQ(truth.tracks().size(), 2u);
  ASSERT_EQ(simulated.tracks().size(), 2u);
  for (const Track& t : simulated.tracks()) {
    double best = 1e9;
    for (const Track& g : truth.tracks()) best = std::min(best, (t.position - g.position).norm());
    EXPECT_LT(best, 0.15);
    ASSERT_EQ(t.history.size(), 8u);  // 8 samples at 0.4 s: 2.8 s of history
    EXPECT_NEAR(t.velocity.norm(), 1.0, 0.3);
  }
  for (const Track& g : truth.tracks()) {
    ASSERT_EQ(g.history.size(), 8u);
    EXPECT_NEAR((g.history[7] - g.history[6]).norm(), 0.4, 0.05);
  }
  // The cloud is in the sensor frame and has the people's points.
  EXPECT_GT(simulated.lidar_cloud().size(), 100u);
  RunToEnd(&simulated);
  const PerceptionQuality q = simulated.perception_quality();
  EXPECT_EQ(q.frames, 81);
  EXPECT_GT(q.matches, 120);
  EXPECT_LT(q.position_rmse, 0.1);
  EXPECT_EQ(q.id_switches, 0);
  EXPECT_GT(q.mota, 0.8);
  EXPECT_LT(q.detection_rmse, 0.1);
  const Obstacles obstacles = simulated.TrackObstacles(0.3);
  ASSERT_EQ(obstacles.size(), simulated.tracks().size());
  EXPECT_EQ(obstacles[0].type, Obstacle::Type::kCircle);
  EXPECT_EQ(obstacles[0].id, simulated.tracks()[0].id);
  const SimulatorTimings t = simulated.timings();
  EXPECT_GT(t.camera, 0.0);
  EXPECT_GT(t.lidar, 0.0);
}

TEST(SimulatorTest, ClosingADoorMakesPeopleReplan) {
  Scenario s = Bare();
  s.world.AddObstacle(Obstacle::Segment(0, -5, 0, -0.5));
  s.world.AddObstacle(Obstacle::Segment(0, 0.5, 0, 5));
  Door door;
  door.name = "gate";
  door.a = Eigen::Vector2d(0, -0.5);
  door.b = Eigen::Vector2d(0, 0.5);
  door.open = true;
  s.world.AddDoor(door);
  s.robot_start.y = -8.0;
  PersonSpec p = Standing(1, -3.0, 0.0);
  p.waypoints = {Eigen::Vector2d(3.0, 0.0)};
  p.desired_speed = 1.0;
  s.people = {p};
  Simulator sim(std::move(s));
  EXPECT_EQ(sim.world().obstacles().size(), 2u);
  ASSERT_TRUE(sim.SetDoorOpen("gate", false));
  EXPECT_EQ(sim.world().obstacles().size(), 3u);
  // The route now goes around the 10 m wall's end.
  const std::vector<Eigen::Vector2d> route = sim.crowd().Route(0);
  double farthest = 0.0;
  for (const Eigen::Vector2d& q : route) farthest = std::max(farthest, std::abs(q.y()));
  EXPECT_GT(farthest, 5.0);
  for (int k = 0; k < 30; ++k) sim.Step(0.0, 0.0);
  EXPECT_LT(sim.people()[0].position.x(), -0.3);  // did not walk through
}

// Three people coming through a 1.0 m gap in a wall (x = 0, y in
// [-0.5, 0.5]) past a robot standing still just beside its exit, on their
// way to a goal the robot stands in front of: the people-robot closest
// centre distance over the episode.  Everyone must get through.
double GapPastStandingRobot(const PeopleOptions& people, uint64_t seed,
                            double goal_y) {
  Scenario s = Bare();
  s.people_model = people.model;
  s.social_force = people.social_force;
  s.orca = people.orca;
  s.simulation.behaviour_seed = seed;
  s.simulation.population_seed = seed + 100;
  s.world.AddObstacle(Obstacle::Segment(0.0, -4.0, 0.0, -0.5));
  s.world.AddObstacle(Obstacle::Segment(0.0, 0.5, 0.0, 4.0));
  s.robot_start.x = 0.45;
  s.robot_start.y = -0.5;
  s.robot.radius = 0.2;
  const double starts[3][2] = {{-3.0, -0.3}, {-4.2, 0.2}, {-5.4, -0.1}};
  for (int i = 0; i < 3; ++i) {
    PersonSpec p;
    p.id = i + 1;
    p.start = Eigen::Vector2d(starts[i][0], starts[i][1]);
    p.waypoints = {Eigen::Vector2d(4.0, goal_y)};
    p.desired_speed = 1.3;
    s.people.push_back(p);
  }
  s.simulation.duration = 15.0;
  ValidateScenario(s);
  Simulator sim(std::move(s));
  while (!sim.done()) sim.Step(0.0, 0.0);
  const EpisodeMetrics m = sim.Metrics();
  EXPECT_EQ(m.collisions_robot_on_person, 0);  // it stood still
  for (const Person& p : sim.people()) EXPECT_GT(p.position.x(), 2.0) << p.id;
  return m.min_distance_centre;
}

TEST(SimulatorTest, PeopleThroughAGapNeverTouchARobotStandingBesideIt) {
  PeopleOptions plain;
  plain.social_force.bodies = false;
  plain.social_force.slow_for_bodies = false;
  PeopleOptions orca;
  orca.model = PeopleModel::kOrca;
  for (const double goal_y : {-0.6, -1.2}) {
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      SCOPED_TRACE(testing::Message() << "goal y " << goal_y << " seed " << seed);
      EXPECT_GE(GapPastStandingRobot(PeopleOptions(), seed, goal_y), 0.3 + 0.2);
      EXPECT_GE(GapPastStandingRobot(orca, seed, goal_y), 0.3 + 0.2);
      // The model without bodies, kept for old results, brushes it.
      EXPECT_LT(GapPastStandingRobot(plain, seed, goal_y), 0.3 + 0.2);
    }
  }
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
