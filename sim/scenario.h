#ifndef MPTEB_SIM_SCENARIO_H_
#define MPTEB_SIM_SCENARIO_H_

// Everything an episode needs, read from one YAML file (format in
// sim/README.md) or filled in by code.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "sim/camera.h"
#include "sim/lidar.h"
#include "sim/people.h"
#include "sim/perception.h"
#include "sim/robot.h"
#include "sim/world.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {
namespace sim {

struct SimulationOptions {
  double dt = 0.05;              // s, integration step
  double control_period = 0.1;   // s, a multiple of dt (10 Hz control)
  double duration = 60.0;        // s, then the episode times out
  // Population (desired speeds, random crowds), behaviour noise and sensor
  // noise have separate generators.
  uint64_t population_seed = 1;
  uint64_t behaviour_seed = 2;
  uint64_t sensor_seed = 3;
  bool end_on_collision = false;
  bool stop_at_goal = true;
};

// Where a scenario's replayed people come from (`people: {replay: ...}`,
// sim/README.md): a window of an ETH/UCY recording.
struct ReplaySource {
  std::string dataset;    // eth | hotel | univ | zara1 | zara2
  std::string recording;  // the recording's name, e.g. students001
  std::string file;       // the file read
  double start_s = 0.0;   // window start, s on the recording's clock
  double duration_s = 0.0;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // recording -> scenario
  double recording_length = 0.0;                     // s
  // Every position of the window's people while present, scenario frame.
  // The world's bounds hold it and every position of the whole recording.
  Bounds extent;
};

struct Scenario {
  std::string source = "<code>";  // file name, for messages
  SimulationOptions simulation;
  World world;
  RobotOptions robot;
  RobotState robot_start;
  std::optional<Eigen::Vector2d> goal;
  double goal_tolerance = 0.2;  // m
  std::vector<PersonSpec> people;
  // Set for a replay; its people are in `people` with PersonSpec::replay.
  std::optional<ReplaySource> replay;
  PeopleModel people_model = PeopleModel::kSocialForce;
  SocialForceParams social_force;
  OrcaPeopleParams orca;
  LidarOptions lidar;
  CameraOptions camera;
  PerceptionOptions perception;
};

// The people model and its parameters, for sim::Crowd.
PeopleOptions PeopleOptionsOf(const Scenario& scenario);

// Seeds for the three generators derived from one (SplitMix64).
uint64_t DeriveSeed(uint64_t seed, uint64_t stream);

// Throws InputError naming the file and key.
Scenario LoadScenario(const std::string& path);
Scenario ParseScenario(const YAML::Node& root, const std::string& source,
                       const std::string& base_dir);

// Cross-section checks (people inside obstacles or each other, goals in
// obstacles, camera above the walls, ...).  ParseScenario calls it; code
// that builds a Scenario by hand may too.  Messages name `source` and the
// key path (e.g. "people[1].start").
void ValidateScenario(const Scenario& scenario);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_SCENARIO_H_
