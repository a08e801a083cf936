#include "sim/scenario.h"

#include <string>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "sim/simulator.h"
#include "tests/sim/test_util.h"

namespace mpteb {
namespace sim {
namespace {

using ::testing::HasSubstr;

const char kGood[] = R"(
simulation: {duration: 5, seed: 4}
world:
  walls:
    - {points: [[-1, -3], [8, -3], [8, 3], [-1, 3]], closed: true}
robot: {start: [0, 0, 0], goal: [6, 0], max_v: 0.8}
people:
  - {id: 1, start: [5, 1], goal: [1, 1], desired_speed: 1.1}
)";

// Loads `text` from a file and returns the InputError's message ("" when
// it loads).
std::string LoadError(const ScopedTempDir& dir, const std::string& name,
                      const std::string& text, std::string* path = nullptr) {
  const std::string p = dir.Write(name, text);
  if (path != nullptr) *path = p;
  try {
    LoadScenario(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioTest, LoadsAGoodFile) {
  ScopedTempDir dir;
  const Scenario s = LoadScenario(dir.Write("good.yaml", kGood));
  EXPECT_DOUBLE_EQ(s.simulation.duration, 5.0);
  EXPECT_EQ(s.simulation.population_seed, DeriveSeed(4, 1));
  EXPECT_NE(s.simulation.population_seed, s.simulation.behaviour_seed);
  EXPECT_DOUBLE_EQ(s.robot.max_v, 0.8);
  ASSERT_TRUE(s.goal.has_value());
  EXPECT_DOUBLE_EQ(s.goal->x(), 6.0);
  ASSERT_EQ(s.people.size(), 1u);
  EXPECT_DOUBLE_EQ(s.people[0].desired_speed, 1.1);
  EXPECT_EQ(s.people[0].waypoints.size(), 1u);
  EXPECT_EQ(s.world.obstacles().size(), 4u);
  EXPECT_NEAR(s.camera.HorizontalFovDeg(), 87.0, 0.05);
}

TEST(ScenarioTest, UnknownKeysAreRejectedWithFileAndKey) {
  ScopedTempDir dir;
  std::string path;
  std::string error = LoadError(dir, "top.yaml", std::string(kGood) + "robto: {}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'robto': unknown key (did you mean 'robot'?)"));
  error = LoadError(dir, "nested.yaml",
                    "robot: {max_vel: 1.0}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'robot.max_vel': unknown key"));
  error = LoadError(dir, "person.yaml",
                    "people:\n  - {start: [0, 0], speed: 1.0}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'people[0].speed': unknown key"));
  error = LoadError(dir, "tracker.yaml",
                    "perception: {tracker: {gating: 3}}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'perception.tracker.gating': unknown key"));
}

TEST(ScenarioTest, PersonInsideAWallIsRejected) {
  ScopedTempDir dir;
  std::string path;
  const std::string error = LoadError(dir, "wall.yaml", R"(
world:
  boxes: [{min: [2, -1], max: [4, 1]}]
robot: {start: [0, 0, 0]}
people:
  - {id: 1, start: [6, 0], goal: [8, 0]}
  - {id: 2, start: [3, 0.5], goal: [8, 2]}
)", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'people[1].start': person inside an obstacle"));
  // Touching is inside too: 0.2 m from the box with a 0.3 m radius.
  const std::string touching = LoadError(dir, "touch.yaml", R"(
world:
  boxes: [{min: [2, -1], max: [4, 1]}]
people:
  - {id: 1, start: [4.2, 0], radius: 0.3}
)", &path);
  EXPECT_THAT(touching, HasSubstr(path + ": key 'people[0].start'"));
  const std::string waypoint = LoadError(dir, "waypoint.yaml", R"(
world:
  boxes: [{min: [2, -1], max: [4, 1]}]
people:
  - {id: 1, start: [6, 0], waypoints: [[8, 0], [3, 0]]}
)", &path);
  EXPECT_THAT(waypoint, HasSubstr(path + ": key 'people[0].waypoints': waypoint 1"));
}

TEST(ScenarioTest, NegativeSpeedsAreRejected) {
  ScopedTempDir dir;
  std::string path;
  std::string error = LoadError(dir, "person_speed.yaml",
                                "people:\n  - {start: [3, 0], desired_speed: -1.2}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'people[0].desired_speed': expected a number in [0, 10], got -1.2"));
  error = LoadError(dir, "robot_speed.yaml", "robot: {max_v: -0.5}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'robot.max_v'"));
  error = LoadError(dir, "sf_speed.yaml", "social_force: {desired_speed_mean: -1}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'social_force.desired_speed_mean'"));
}

TEST(ScenarioTest, OtherBadInput) {
  ScopedTempDir dir;
  std::string path;
  std::string error;
  error = LoadError(dir, "period.yaml", "simulation: {dt: 0.05, control_period: 0.12}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'simulation.control_period': must be a whole multiple"));
  error = LoadError(dir, "dup.yaml",
                        "people:\n  - {id: 3, start: [3, 0]}\n  - {id: 3, start: [5, 0]}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'people[1].id': duplicate person id 3"));
  error = LoadError(dir, "cam.yaml", "camera: {fx: 300, hfov_deg: 80}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'camera.hfov_deg'"));
  error = LoadError(dir, "high.yaml", "camera: {pose: [0, 0, 3.0, 0]}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'camera.pose'"));
  error = LoadError(dir, "det.yaml", "camera: {enabled: false}\nperception: {detector: camera}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'perception.detector'"));
  error = LoadError(dir, "enum.yaml", "perception: {mode: perfect}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'perception.mode': expected one of {ground_truth, simulated}"));
  error = LoadError(dir, "world.yaml", "world_file: nowhere.yaml\n", &path);
  EXPECT_THAT(error, HasSubstr("nowhere.yaml: cannot open file"));
  error = LoadError(dir, "syntax.yaml", "robot: {max_v: [1\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": YAML syntax error"));
}

TEST(ScenarioTest, PeopleModelsAndTheRobotsVisibility) {
  ScopedTempDir dir;
  const Scenario plain = LoadScenario(dir.Write("plain.yaml", kGood));
  EXPECT_EQ(plain.people_model, PeopleModel::kSocialForce);
  EXPECT_TRUE(plain.social_force.bodies);
  EXPECT_TRUE(plain.social_force.react_to_robot);
  const Scenario orca = LoadScenario(dir.Write(
      "orca.yaml", std::string(kGood) +
                       "people_model: orca\n"
                       "orca: {neighbor_dist: 6, max_neighbors: 4, time_horizon: 2,"
                       " time_horizon_obst: 1.5, preferred_speed: 1.2}\n"
                       "robot_visible_to_people: false\n"));
  EXPECT_EQ(orca.people_model, PeopleModel::kOrca);
  EXPECT_EQ(orca.orca.orca.neighbor_dist, 6.0);
  EXPECT_EQ(orca.orca.orca.max_neighbors, 4);
  EXPECT_EQ(orca.orca.orca.time_horizon, 2.0);
  EXPECT_EQ(orca.orca.orca.time_horizon_obst, 1.5);
  EXPECT_EQ(orca.orca.preferred_speed, 1.2);
  EXPECT_FALSE(orca.social_force.react_to_robot);
  const Scenario bodies = LoadScenario(dir.Write(
      "bodies.yaml", std::string(kGood) +
                         "social_force: {bodies: false, slow_for_bodies: false,"
                         " body_stiffness: 1e5, body_friction: 2e5, mass: 70,"
                         " collision_time: 0.8, react_to_robot: false}\n"
                         "robot_visible_to_people: false\n"));
  EXPECT_FALSE(bodies.social_force.bodies);
  EXPECT_FALSE(bodies.social_force.slow_for_bodies);
  EXPECT_EQ(bodies.social_force.mass, 70.0);
  EXPECT_EQ(bodies.social_force.collision_time, 0.8);

  std::string path;
  std::string error = LoadError(dir, "horizon.yaml", "orca: {time_horizon: -1}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'orca.time_horizon': expected a number in [0.001, 1000], got -1"));
  error = LoadError(dir, "model.yaml", "people_model: rvo\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'people_model': expected one of {social_force, orca}"));
  error = LoadError(dir, "both.yaml",
                    "social_force: {react_to_robot: true}\nrobot_visible_to_people: false\n",
                    &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'robot_visible_to_people': disagrees with "
                                      "social_force.react_to_robot"));
  error = LoadError(dir, "mass.yaml", "social_force: {mass: 0}\n", &path);
  EXPECT_THAT(error, HasSubstr(path + ": key 'social_force.mass'"));
}

TEST(ScenarioTest, RandomCrowdIsSeededByThePopulationSeed) {
  ScopedTempDir dir;
  const std::string text = R"(
world: {boxes: [{min: [3, 3], max: [4, 4]}]}
crowd: {count: 6, area: [-5, -5, 5, 5], waypoints: 2}
)";
  const Scenario a = LoadScenario(dir.Write("a.yaml", "simulation: {seed: 1}\n" + std::string(text)));
  const Scenario b = LoadScenario(dir.Write("b.yaml", "simulation: {seed: 1}\n" + std::string(text)));
  const Scenario c = LoadScenario(dir.Write("c.yaml", "simulation: {seed: 2}\n" + std::string(text)));
  ASSERT_EQ(a.people.size(), 6u);
  for (size_t i = 0; i < a.people.size(); ++i) {
    EXPECT_EQ(a.people[i].start, b.people[i].start);
    EXPECT_GE(a.world.Distance(a.people[i].start), a.people[i].radius);
    EXPECT_EQ(a.people[i].waypoints.size(), 2u);
  }
  EXPECT_NE(a.people[0].start, c.people[0].start);
}

TEST(ScenarioTest, ExampleScenariosLoadAndRun) {
  const std::string dir =
      std::string(MPTEB_SOURCE_DIR) + "/experiments/scenarios/sim_examples/";
  for (const char* name : {"corridor.yaml", "crossing.yaml", "map_room.yaml",
                           "hall_crowd.yaml"}) {
    SCOPED_TRACE(name);
    Scenario s = LoadScenario(dir + name);
    EXPECT_FALSE(s.world.obstacles().empty());
    Simulator sim(std::move(s));
    for (int k = 0; k < 20 && !sim.done(); ++k) sim.Step(0.3, 0.0);
    EXPECT_NEAR(sim.time(), 2.0, 1e-9);
    EXPECT_GT(sim.robot().x, -1.5);
  }
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
