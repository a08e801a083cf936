// Simulator benchmarks: a whole 30 s episode with LiDAR + camera perception
// and tracking (BM_SimEpisode, with per-part counters), and its parts one at
// a time.

#include <vector>

#include "benchmark/benchmark.h"
#include "experiments/experiment.h"
#include "pcl/point_cloud.h"
#include "pcl/point_types.h"
#include "sim/camera.h"
#include "sim/detection.h"
#include "sim/lidar.h"
#include "sim/lidar_detector.h"
#include "sim/people.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "sim/tracker.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {
namespace sim {
namespace {

// A 14 m x 10 m hall with two boxes and two pillars, five people walking
// loops across it, the robot driving through at a fixed command.
Scenario BenchScenario() {
  Scenario s;
  s.source = "bench";
  World& w = s.world;
  w.AddObstacle(Obstacle::Segment(-1, -5, 13, -5));
  w.AddObstacle(Obstacle::Segment(13, -5, 13, 5));
  w.AddObstacle(Obstacle::Segment(13, 5, -1, 5));
  w.AddObstacle(Obstacle::Segment(-1, 5, -1, -5));
  w.AddObstacle(Obstacle::Polygon({{4, 2}, {5, 2}, {5, 3}, {4, 3}}));
  w.AddObstacle(Obstacle::Polygon({{8, -3}, {9.5, -3}, {9.5, -2.5}, {8, -2.5}}));
  w.AddObstacle(Obstacle::Circle(7, 2.5, 0.3));
  w.AddObstacle(Obstacle::Circle(2, -3, 0.3));
  s.simulation.duration = 30.0;
  s.simulation.population_seed = 1;
  s.simulation.behaviour_seed = 2;
  s.simulation.sensor_seed = 3;
  const Eigen::Vector2d starts[5] = {{3, -4}, {6, 4}, {11, 0}, {9, 3.5}, {1, 3}};
  const Eigen::Vector2d goals[5] = {{3, 4}, {6, -4}, {1, -1}, {10, -4}, {11, 3}};
  for (int i = 0; i < 5; ++i) {
    PersonSpec p;
    p.id = i + 1;
    p.start = starts[i];
    p.waypoints = {goals[i]};
    p.at_end = EndBehaviour::kReverse;
    s.people.push_back(p);
  }
  s.perception.mode = PerceptionOptions::Mode::kSimulated;
  s.perception.detector = PerceptionOptions::Detector::kFusion;
  ValidateScenario(s);
  return s;
}

constexpr double kCmdV = 0.3;
constexpr double kCmdOmega = 0.0;

// One 30 s episode, sensors, detection and tracking as configured, the
// robot at a fixed command, per-part counters.
void RunEpisodes(benchmark::State& state, const Scenario& scenario) {
  SimulatorTimings sum;
  int episodes = 0;
  size_t tracks = 0;
  for (auto _ : state) {
    Simulator sim(scenario);
    while (!sim.done()) sim.Step(kCmdV, kCmdOmega);
    tracks = sim.tracks().size();
    benchmark::DoNotOptimize(tracks);
    const SimulatorTimings t = sim.timings();
    sum.people += t.people;
    sum.lidar += t.lidar;
    sum.camera += t.camera;
    sum.camera_detection += t.camera_detection;
    sum.lidar_detection += t.lidar_detection;
    sum.tracking += t.tracking;
    sum.bookkeeping += t.bookkeeping;
    ++episodes;
  }
  const double ms = 1e3 / episodes;
  state.counters["people_ms"] = sum.people * ms;
  state.counters["lidar_ms"] = sum.lidar * ms;
  state.counters["depth_ms"] = sum.camera * ms;
  state.counters["cam_det_ms"] = sum.camera_detection * ms;
  state.counters["cluster_ms"] = sum.lidar_detection * ms;
  state.counters["track_ms"] = sum.tracking * ms;
  state.counters["other_ms"] = sum.bookkeeping * ms;
  state.counters["tracks"] = static_cast<double>(tracks);
  // Simulated seconds per wall-clock second.
  state.counters["realtime_x"] = benchmark::Counter(
      scenario.simulation.duration * episodes, benchmark::Counter::kIsRate);
}

// experiments/scenarios/crowd_20.yaml for 30 s: 20 people with bodies in a
// 14 m x 10 m hall, LiDAR and camera with fusion and tracking.
void BM_SimEpisode(benchmark::State& state) {
  Scenario scenario =
      LoadScenario(DefaultScenarioDirectory() + "/crowd_20.yaml");
  scenario.simulation.duration = 30.0;
  RunEpisodes(state, scenario);
}
BENCHMARK(BM_SimEpisode)->Unit(benchmark::kMillisecond)->UseRealTime();

// The 5-people hall above (BM_SimEpisode's scene before 2026-12-22).
void BM_SimEpisodeHall(benchmark::State& state) {
  RunEpisodes(state, BenchScenario());
}
BENCHMARK(BM_SimEpisodeHall)->Unit(benchmark::kMillisecond)->UseRealTime();

// One integration step (dt 0.05 s) of n people (the argument) walking loops
// at random in the bench hall, with the robot standing in its middle, after
// 10 s of walking so that they meet.
void BM_SimPeopleStep(benchmark::State& state, const char* model) {
  YAML::Node root = YAML::Load(
      "world:\n"
      "  walls: [{points: [[-1, -5], [13, -5], [13, 5], [-1, 5]], closed: true}]\n"
      "  boxes: [{min: [4, 2], max: [5, 3]}]\n"
      "  circles: [{center: [7, 2.5], radius: 0.3}]\n"
      "robot: {start: [6, -1, 0]}\n"
      "simulation: {seed: 7}\n"
      "crowd: {area: [-0.5, -4.5, 12.5, 4.5], waypoints: 3}\n");
  root["crowd"]["count"] = static_cast<int>(state.range(0));
  root["people_model"] = model;
  const Scenario s = ParseScenario(root, "bench", ".");
  Crowd people(&s.world, s.people, PeopleOptionsOf(s),
               s.simulation.population_seed, s.simulation.behaviour_seed);
  RobotAgent robot;
  robot.position = Eigen::Vector2d(6.0, -1.0);
  double t = 0.0;
  for (int k = 0; k < 200; ++k, t += 0.05) people.Step(t, 0.05, &robot);
  for (auto _ : state) {
    people.Step(t, 0.05, &robot);
    t += 0.05;
  }
}
BENCHMARK_CAPTURE(BM_SimPeopleStep, social_force, "social_force")
    ->Arg(20)
    ->Arg(50)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SimPeopleStep, orca, "orca")
    ->Arg(20)
    ->Arg(50)
    ->Unit(benchmark::kMicrosecond);

// The people's bodies half-way through the bench episode.
std::vector<Body> BenchBodies(Eigen::Vector3d* robot_pose) {
  Simulator sim(BenchScenario());
  for (int k = 0; k < 150; ++k) sim.Step(kCmdV, kCmdOmega);
  std::vector<Body> bodies;
  for (const Person& p : sim.people()) {
    Body b;
    b.position = p.position;
    b.radius = p.radius;
    b.height = p.height;
    b.id = p.id;
    bodies.push_back(b);
  }
  *robot_pose = Eigen::Vector3d(sim.robot().x, sim.robot().y, sim.robot().theta);
  return bodies;
}

void BM_SimSocialForceStep(benchmark::State& state) {
  const Scenario s = BenchScenario();
  Crowd crowd(&s.world, s.people, s.social_force, 1, 2);
  RobotAgent robot;
  double t = 0.0;
  for (auto _ : state) {
    crowd.Step(t, 0.05, &robot);
    t += 0.05;
  }
}
BENCHMARK(BM_SimSocialForceStep)->Unit(benchmark::kMicrosecond);

void BM_SimLidarScan(benchmark::State& state) {
  const Scenario s = BenchScenario();
  Eigen::Vector3d pose;
  const std::vector<Body> bodies = BenchBodies(&pose);
  Lidar lidar(s.lidar);
  std::mt19937_64 rng(1);
  LidarScan scan;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (auto _ : state) {
    lidar.Scan(s.world, bodies, pose, 0.0, &rng, &scan);
    Lidar::ToCloud(scan, &cloud);
    benchmark::DoNotOptimize(cloud.size());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
}
BENCHMARK(BM_SimLidarScan)->Unit(benchmark::kMicrosecond);

void BM_SimDepthRender(benchmark::State& state) {
  const Scenario s = BenchScenario();
  Eigen::Vector3d pose;
  const std::vector<Body> bodies = BenchBodies(&pose);
  RgbdCamera camera(s.camera, 1);
  std::mt19937_64 rng(1);
  CameraFrame frame;
  for (auto _ : state) {
    camera.Render(s.world, bodies, pose, 0.0, &rng, &frame);
    benchmark::DoNotOptimize(frame.depth.data);
  }
  state.counters["boxes"] = static_cast<double>(frame.boxes.size());
}
BENCHMARK(BM_SimDepthRender)->Unit(benchmark::kMicrosecond);

void BM_SimCameraDetection(benchmark::State& state) {
  const Scenario s = BenchScenario();
  Eigen::Vector3d pose;
  const std::vector<Body> bodies = BenchBodies(&pose);
  RgbdCamera camera(s.camera, 1);
  std::mt19937_64 rng(1);
  CameraFrame frame;
  camera.Render(s.world, bodies, pose, 0.0, &rng, &frame);
  CameraDetector detector(s.perception.camera);
  std::vector<Detection> detections;
  for (auto _ : state) {
    detections.clear();
    detector.Detect(frame, s.camera, &detections);
    benchmark::DoNotOptimize(detections.data());
  }
  state.counters["detections"] = static_cast<double>(detections.size());
}
BENCHMARK(BM_SimCameraDetection)->Unit(benchmark::kMicrosecond);

void BM_SimLidarClustering(benchmark::State& state) {
  const Scenario s = BenchScenario();
  Eigen::Vector3d pose;
  const std::vector<Body> bodies = BenchBodies(&pose);
  Lidar lidar(s.lidar);
  std::mt19937_64 rng(1);
  LidarScan scan;
  lidar.Scan(s.world, bodies, pose, 0.0, &rng, &scan);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  Lidar::ToCloud(scan, &cloud);
  LidarDetector detector(s.perception.lidar);
  std::vector<Detection> detections;
  for (auto _ : state) {
    detections.clear();
    detector.Detect(cloud, pose, &s.world, &detections);
    benchmark::DoNotOptimize(detections.data());
  }
  state.counters["detections"] = static_cast<double>(detections.size());
  state.counters["dynamic_points"] = detector.last_dynamic_points();
}
BENCHMARK(BM_SimLidarClustering)->Unit(benchmark::kMicrosecond);

void BM_SimTracking(benchmark::State& state) {
  Eigen::Vector3d pose;
  const std::vector<Body> bodies = BenchBodies(&pose);
  Tracker tracker{TrackerOptions()};
  std::vector<Detection> detections(bodies.size());
  double t = 0.0;
  for (auto _ : state) {
    for (size_t i = 0; i < bodies.size(); ++i) {
      detections[i].position = bodies[i].position + Eigen::Vector2d(0.3 * t, 0.0);
    }
    tracker.Update(t, detections);
    t += 0.1;
    benchmark::DoNotOptimize(tracker.tracks().data());
  }
}
BENCHMARK(BM_SimTracking)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sim
}  // namespace mpteb
