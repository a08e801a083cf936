#include "sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "glog/logging.h"
#include "pcl/point_cloud.h"
#include "pcl/point_types.h"

namespace mpteb {
namespace sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

constexpr double kTimeEpsilon = 1e-9;

}  // namespace

struct Simulator::Clouds {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<int> point_ids;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
};

Simulator::Simulator(Scenario scenario)
    : scenario_(std::move(scenario)),
      robot_(RobotOptions(), RobotState()),
      clouds_(std::make_unique<Clouds>()),
      sensor_rng_(scenario_.simulation.sensor_seed) {
  const SimulationOptions& sim = scenario_.simulation;
  CHECK_GT(sim.dt, 0.0);
  steps_per_control_ =
      std::max(1, static_cast<int>(std::lround(sim.control_period / sim.dt)));
  scenario_.robot.dt = sim.dt;
  RobotState start = scenario_.robot_start;
  start.v = 0.0;
  start.omega = 0.0;
  robot_ = Robot(scenario_.robot, start);
  crowd_ = std::make_unique<Crowd>(&scenario_.world, scenario_.people,
                                   PeopleOptionsOf(scenario_),
                                   sim.population_seed, sim.behaviour_seed);
  if (scenario_.lidar.enabled) lidar_ = std::make_unique<Lidar>(scenario_.lidar);
  if (scenario_.camera.enabled) {
    camera_ = std::make_unique<RgbdCamera>(scenario_.camera,
                                           DeriveSeed(sim.sensor_seed, 5));
  }
  perception_ = std::make_unique<Perception>(
      scenario_.perception, scenario_.camera, &scenario_.world);

  const std::vector<Person>& people = crowd_->people();
  in_contact_.assign(people.size(), 0);
  contact_end_.assign(people.size(), -std::numeric_limits<double>::infinity());
  SaveVelocities();
  for (const Person& p : people) {
    log_.person_ids.push_back(p.id);
    log_.person_radii.push_back(p.radius);
  }
  log_.robot_radius = scenario_.robot.radius;
  const size_t expected_steps =
      static_cast<size_t>(std::ceil(sim.duration / sim.dt)) + 2;
  log_.times.reserve(expected_steps);
  log_.robot.reserve(expected_steps);
  log_.person_positions.reserve(expected_steps * people.size());
  log_.person_velocities.reserve(expected_steps * people.size());
  log_.person_active.reserve(expected_steps * people.size());
  Record();
  CheckCollisions();
  RunSensors(true);
  RunPerception();
}

Simulator::~Simulator() = default;

const pcl::PointCloud<pcl::PointXYZ>& Simulator::lidar_cloud() const {
  return clouds_->cloud;
}

bool Simulator::SetDoorOpen(const std::string& name, bool open) {
  if (!scenario_.world.SetDoorOpen(name, open)) return false;
  crowd_->Replan();
  return true;
}

Obstacles Simulator::TrackObstacles(double radius) const {
  return TracksToObstacles(tracks(), radius);
}

void Simulator::UpdateBodies() {
  const std::vector<Person>& people = crowd_->people();
  bodies_.clear();
  for (const Person& p : people) {
    if (!p.active) continue;  // absent people are not in the scene
    Body& b = bodies_.emplace_back();
    b.position = p.position;
    b.radius = p.radius;
    b.height = p.height;
    b.id = p.id;
  }
}

void Simulator::RunSensors(bool force) {
  const RobotState& r = robot_.state();
  const Eigen::Vector3d robot_pose(r.x, r.y, r.theta);
  bool bodies_ready = false;
  if (lidar_ != nullptr && (force || time_ >= next_lidar_ - kTimeEpsilon)) {
    const auto start = Clock::now();
    UpdateBodies();
    bodies_ready = true;
    clouds_->pose = ComposePose(robot_pose, scenario_.lidar.pose);
    lidar_->Scan(scenario_.world, bodies_, clouds_->pose, time_, &sensor_rng_,
                 &scan_);
    Lidar::ToCloud(scan_, &clouds_->cloud, &clouds_->point_ids);
    new_scan_ = true;
    const double period = 1.0 / scenario_.lidar.rate;
    while (next_lidar_ <= time_ + kTimeEpsilon) next_lidar_ += period;
    timings_.lidar += Seconds(start);
  }
  if (camera_ != nullptr && (force || time_ >= next_camera_ - kTimeEpsilon)) {
    const auto start = Clock::now();
    if (!bodies_ready) UpdateBodies();
    const Eigen::Vector4d& p = scenario_.camera.pose;
    const Eigen::Vector3d pose =
        ComposePose(robot_pose, Eigen::Vector3d(p[0], p[1], p[3]));
    camera_->Render(scenario_.world, bodies_, pose, time_, &sensor_rng_, &frame_);
    new_frame_ = true;
    const double period = 1.0 / scenario_.camera.rate;
    while (next_camera_ <= time_ + kTimeEpsilon) next_camera_ += period;
    timings_.camera += Seconds(start);
  }
}

void Simulator::RunPerception() {
  const auto start = Clock::now();
  const PerceptionOptions& po = scenario_.perception;
  const bool use_camera = camera_ != nullptr &&
                          po.detector != PerceptionOptions::Detector::kLidar;
  const bool use_lidar = lidar_ != nullptr &&
                         po.detector != PerceptionOptions::Detector::kCamera;
  const std::vector<Person>& people = crowd_->people();
  // Absent people are no truth: no ground-truth track, no miss.
  truth_.clear();
  for (const Person& p : people) {
    if (!p.active) continue;
    TruthPerson& t = truth_.emplace_back();
    t.id = p.id;
    t.position = p.position;
    t.velocity = p.velocity;
    if (po.mode == PerceptionOptions::Mode::kGroundTruth) {
      t.observable = (t.position - robot_.state().position()).norm() <=
                     po.ground_truth_range;
      continue;
    }
    bool seen = false;
    if (use_camera) {
      seen = std::find(frame_.visible_ids.begin(), frame_.visible_ids.end(),
                       t.id) != frame_.visible_ids.end();
    }
    if (!seen && use_lidar) {
      const int hits = static_cast<int>(
          std::count(scan_.hit_ids.begin(), scan_.hit_ids.end(), t.id));
      seen = hits >= po.lidar.min_points;
    }
    t.observable = seen;
  }
  PerceptionInput input;
  input.stamp = time_;
  input.robot_position = robot_.state().position();
  input.camera = new_frame_ ? &frame_ : nullptr;
  input.cloud = new_scan_ ? &clouds_->cloud : nullptr;
  input.lidar_pose = clouds_->pose;
  const double before = perception_->timings().camera_detection +
                        perception_->timings().lidar_detection +
                        perception_->timings().tracking;
  perception_->Update(input, truth_);
  const double after = perception_->timings().camera_detection +
                       perception_->timings().lidar_detection +
                       perception_->timings().tracking;
  new_frame_ = false;
  new_scan_ = false;
  // What is not detection or tracking: the truth and evaluation.
  timings_.bookkeeping += Seconds(start) - (after - before);
}

void Simulator::Record() {
  log_.times.push_back(time_);
  log_.robot.push_back(robot_.state());
  for (const Person& p : crowd_->people()) {
    log_.person_positions.push_back(p.position);
    log_.person_velocities.push_back(p.velocity);
    log_.person_active.push_back(p.active ? 1 : 0);
  }
}

void Simulator::SaveVelocities() {
  const std::vector<Person>& people = crowd_->people();
  pre_step_velocities_.resize(people.size());
  pre_step_active_.resize(people.size());
  for (size_t i = 0; i < people.size(); ++i) {
    pre_step_velocities_[i] = people[i].velocity;
    pre_step_active_[i] = people[i].active ? 1 : 0;
  }
  pre_step_robot_velocity_ = robot_.state().velocity();
}

void Simulator::CheckCollisions() {
  const RobotState& r = robot_.state();
  const Eigen::Vector2d rp = r.position();
  const Eigen::Vector2d rv = r.velocity();
  const double rr = scenario_.robot.radius;
  const std::vector<Person>& people = crowd_->people();
  for (size_t i = 0; i < people.size(); ++i) {
    const Person& p = people[i];
    const Eigen::Vector2d diff = p.position - rp;
    const double d = diff.norm();
    const bool contact = p.active && d < rr + p.radius;
    if (contact && !in_contact_[i] &&
        time_ - contact_end_[i] > kContactMergeTime) {
      Collision c;
      c.time = time_;
      c.person_id = p.id;
      const Eigen::Vector2d n =
          d > 1e-9 ? Eigen::Vector2d(diff / d) : Eigen::Vector2d(1.0, 0.0);
      // The velocities from before the step: the body force of the contact
      // itself has already pushed the person within it.
      c.robot_approach_speed = pre_step_robot_velocity_.dot(n);
      c.person_approach_speed = -pre_step_velocities_[i].dot(n);
      // A replayed person who appears inside the robot (their recording
      // starts there) walked into it: nothing the robot did could avoid it,
      // and their velocity before the step (zero while absent) says nothing.
      c.fault = !pre_step_active_[i]
                    ? Collision::Fault::kPersonOnRobot
                    : ClassifyPersonContact(c.robot_approach_speed,
                                            c.person_approach_speed);
      log_.collisions.push_back(c);
    }
    if (!contact && in_contact_[i]) contact_end_[i] = time_;
    in_contact_[i] = contact;
  }
  double d = 0.0;
  const int index = scenario_.world.NearestObstacle(rp, &d);
  const bool contact = index >= 0 && d < rr;
  if (contact && !world_contact_) {
    Collision c;
    c.time = time_;
    c.fault = Collision::Fault::kRobotOnWorld;
    c.obstacle_index = index;
    const Eigen::Vector2d closest = scenario_.world.obstacles()[index].ClosestPoint(rp);
    const Eigen::Vector2d to = closest - rp;
    c.robot_approach_speed = to.norm() > 1e-9 ? rv.dot(to.normalized()) : rv.norm();
    log_.collisions.push_back(c);
  }
  world_contact_ = contact;
}

void Simulator::Step(double cmd_v, double cmd_omega) {
  CHECK(!done()) << "the episode has ended";
  const SimulationOptions& sim = scenario_.simulation;
  for (int k = 0; k < steps_per_control_; ++k) {
    const RobotState& r = robot_.state();
    RobotAgent agent;
    agent.position = r.position();
    agent.velocity = r.velocity();
    agent.radius = scenario_.robot.radius;
    SaveVelocities();
    auto start = Clock::now();
    crowd_->Step(time_, sim.dt, &agent);
    timings_.people += Seconds(start);
    robot_.Step(cmd_v, cmd_omega);
    ++step_;
    time_ = step_ * sim.dt;
    start = Clock::now();
    const size_t collisions_before = log_.collisions.size();
    CheckCollisions();
    Record();
    timings_.bookkeeping += Seconds(start);
    RunSensors(false);
    if (sim.end_on_collision && log_.collisions.size() > collisions_before) {
      end_ = End::kCollision;
      break;
    }
  }
  RunPerception();
  if (end_ != End::kRunning) return;
  if (scenario_.goal.has_value() && sim.stop_at_goal &&
      (robot_.state().position() - *scenario_.goal).norm() <=
          scenario_.goal_tolerance) {
    end_ = End::kGoal;
  } else if (time_ >= sim.duration - kTimeEpsilon) {
    end_ = End::kTimeout;
  }
}

EpisodeMetrics Simulator::Metrics() const {
  return ComputeMetrics(log_, scenario_.goal, scenario_.goal_tolerance,
                        end_ == End::kTimeout);
}

SimulatorTimings Simulator::timings() const {
  SimulatorTimings t = timings_;
  t.camera_detection = perception_->timings().camera_detection;
  t.lidar_detection = perception_->timings().lidar_detection;
  t.tracking = perception_->timings().tracking;
  return t;
}

}  // namespace sim
}  // namespace mpteb
