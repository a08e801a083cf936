// (Suite "scenarios" in lower case, so that `ctest -R scenarios` selects it.)
// Checks of the shipped sim scenarios, experiments/scenarios/*.yaml (see
// experiments/scenarios/README.md): they load and validate, the paper's four
// keep the paper's set-up, start and goal are free and connected, the people
// are there, and the people's scripted routes really cross the robot's way.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "gtest/gtest.h"
#include "sim/recording.h"
#include "sim/route_planner.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "sim/world.h"

namespace mpteb {
namespace sim {
namespace {

const std::string kDir = std::string(MPTEB_SOURCE_DIR) + "/experiments/scenarios";

// What each scenario promises.
struct Expected {
  bool paper = false;      // one of the paper's four
  int people = 0;          // how many
  bool interaction = false;  // a scripted person crosses the robot's way
  // A via point of the robot's nominal path (turn_right's corner), else
  // the nominal path is the straight start-goal line.
  std::vector<Eigen::Vector2d> via;
  // Robot speed for the space-time check (overtaking needs a robot faster
  // than the person).
  double check_speed = 0.5;
};

const std::map<std::string, Expected>& Scenarios() {
  static const std::map<std::string, Expected> kScenarios = {
      {"reverse_direction", {true, 1, true, {}, 0.5}},
      {"multi_persons", {true, 2, true, {}, 0.5}},
      {"corridor", {true, 1, true, {}, 0.5}},
      {"turn_right", {true, 1, true, {Eigen::Vector2d(4.7, 0.0)}, 0.5}},
      {"crossing_90", {false, 1, true, {}, 0.5}},
      {"overtaking", {false, 1, true, {}, 1.0}},
      {"group_of_three", {false, 3, true, {}, 0.5}},
      {"doorway", {false, 1, true, {}, 0.5}},
      {"crowd_5", {false, 5, false, {}, 0.5}},
      {"crowd_10", {false, 10, false, {}, 0.5}},
      {"crowd_20", {false, 20, false, {}, 0.5}},
  };
  return kScenarios;
}

std::string PathOf(const std::string& name) { return kDir + "/" + name + ".yaml"; }

std::vector<Eigen::Vector2d> NominalPath(const Scenario& s, const Expected& e) {
  std::vector<Eigen::Vector2d> path = {s.robot_start.position()};
  for (const Eigen::Vector2d& v : e.via) path.push_back(v);
  path.push_back(*s.goal);
  return path;
}

double PointSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                    const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Distance between two polylines (sampled at 1 cm along the first).
double PolylineDistance(const std::vector<Eigen::Vector2d>& a,
                        const std::vector<Eigen::Vector2d>& b) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    const int n = static_cast<int>(std::ceil((a[i + 1] - a[i]).norm() / 0.01)) + 1;
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a[i] + (a[i + 1] - a[i]) * (static_cast<double>(k) / n);
      for (size_t j = 0; j + 1 < b.size(); ++j) {
        best = std::min(best, PointSegment(p, b[j], b[j + 1]));
      }
    }
  }
  return best;
}

Eigen::Vector2d Along(const std::vector<Eigen::Vector2d>& path, double s) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double l = (path[i + 1] - path[i]).norm();
    if (s <= l && l > 0.0) return path[i] + (path[i + 1] - path[i]) * (s / l);
    s -= l;
  }
  return path.back();
}

std::vector<Eigen::Vector2d> PersonRoute(const PersonSpec& p) {
  std::vector<Eigen::Vector2d> route = {p.start};
  for (const Eigen::Vector2d& w : p.waypoints) route.push_back(w);
  return route;
}

TEST(scenarios, TheFolderHoldsExactlyTheListedScenarios) {
  std::set<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (entry.path().extension() == ".yaml") found.insert(entry.path().stem().string());
  }
  std::set<std::string> listed;
  for (const auto& [name, expected] : Scenarios()) listed.insert(name);
  EXPECT_EQ(found, listed);
}

TEST(scenarios, EveryFileLoadsValidatesAndKeepsTheCommonSetUp) {
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const Scenario s = LoadScenario(entry.path().string());
    EXPECT_NO_THROW(ValidateScenario(s));
    ASSERT_TRUE(s.goal.has_value());
    EXPECT_DOUBLE_EQ(s.simulation.duration, 60.0);
    EXPECT_DOUBLE_EQ(s.goal_tolerance, 0.2);  // the sim's default
    EXPECT_DOUBLE_EQ(s.robot.radius, 0.2);
    // The paper's set-up, kept for the others too.
    EXPECT_DOUBLE_EQ(s.robot.max_v, 1.0);
    EXPECT_DOUBLE_EQ(s.robot.max_omega, 0.5);
    EXPECT_DOUBLE_EQ(s.robot_start.v, 0.0);
    EXPECT_DOUBLE_EQ(s.robot_start.omega, 0.0);
    EXPECT_DOUBLE_EQ(s.lidar.range_max, 8.0);
    EXPECT_NEAR(s.camera.HorizontalFovDeg(), 87.0, 1e-6);
    // Start and goal are free, with the robot's radius.
    EXPECT_GE(s.world.Distance(s.robot_start.position()), s.robot.radius + 0.2);
    EXPECT_GE(s.world.Distance(*s.goal), s.robot.radius + 0.2);
    // The goal is reachable: a route keeping the robot's radius exists.
    Bounds bounds = s.world.bounds();
    bounds.Extend(s.robot_start.position() - Eigen::Vector2d::Constant(1.0));
    bounds.Extend(*s.goal + Eigen::Vector2d::Constant(1.0));
    const RoutePlanner planner(s.world, bounds, 0.05);
    std::vector<Eigen::Vector2d> route;
    EXPECT_TRUE(planner.Plan(s.robot_start.position(), *s.goal, s.robot.radius + 0.05,
                             s.robot.radius + 0.5, &route));
  }
}

TEST(scenarios, ThePapersFourKeepThePapersDistancesAndLimits) {
  int paper = 0;
  for (const auto& [name, expected] : Scenarios()) {
    if (!expected.paper) continue;
    SCOPED_TRACE(name);
    ++paper;
    const Scenario s = LoadScenario(PathOf(name));
    ASSERT_TRUE(s.goal.has_value());
    const double d = (*s.goal - s.robot_start.position()).norm();
    EXPECT_GE(d, 6.0);
    EXPECT_LE(d, 8.5);
    EXPECT_DOUBLE_EQ(s.robot.max_v, 1.0);
    EXPECT_DOUBLE_EQ(s.robot.max_omega, 0.5);
    // Social-force people that react to the robot.
    for (const PersonSpec& p : s.people) {
      const bool reacts = p.react_to_robot < 0 ? s.social_force.react_to_robot
                                               : p.react_to_robot == 1;
      EXPECT_TRUE(reacts) << "person " << p.id;
      EXPECT_GE(p.desired_speed, 0.9);
      EXPECT_LE(p.desired_speed, 1.3);
    }
  }
  EXPECT_EQ(paper, 4);
}

TEST(scenarios, PeopleArePresentAsPromised) {
  for (const auto& [name, expected] : Scenarios()) {
    SCOPED_TRACE(name);
    const Scenario s = LoadScenario(PathOf(name));
    EXPECT_EQ(static_cast<int>(s.people.size()), expected.people);
    if (name == "group_of_three") {
      for (const PersonSpec& p : s.people) EXPECT_EQ(p.group, s.people[0].group);
      EXPECT_GE(s.people[0].group, 0);
    }
    if (name == "overtaking") {
      ASSERT_EQ(s.people.size(), 1u);
      EXPECT_NEAR(s.people[0].desired_speed, 0.5, 1e-9);
      // Walks the robot's way.
      const Eigen::Vector2d walk = PersonRoute(s.people[0]).back() - s.people[0].start;
      EXPECT_GT(walk.normalized().dot((*s.goal - s.robot_start.position()).normalized()), 0.99);
    }
    if (name.rfind("crowd_", 0) == 0) {
      // Seeded: the same seed gives the same crowd.
      const Scenario again = LoadScenario(PathOf(name));
      ASSERT_EQ(again.people.size(), s.people.size());
      for (size_t i = 0; i < s.people.size(); ++i) {
        EXPECT_EQ(again.people[i].start, s.people[i].start);
      }
    }
  }
}

TEST(scenarios, ScriptedRoutesCrossTheRobotsWay) {
  for (const auto& [name, expected] : Scenarios()) {
    if (!expected.interaction) continue;
    SCOPED_TRACE(name);
    const Scenario s = LoadScenario(PathOf(name));
    const std::vector<Eigen::Vector2d> robot = NominalPath(s, expected);
    // The nominal path is free (the robot's radius from every wall).
    for (size_t i = 0; i + 1 < robot.size(); ++i) {
      EXPECT_TRUE(s.world.LineOfSight(robot[i], robot[i + 1]));
      for (double f = 0.0; f <= 1.0; f += 0.01) {
        EXPECT_GE(s.world.Distance(robot[i] + f * (robot[i + 1] - robot[i])), s.robot.radius);
      }
    }
    // Some person's scripted route passes within 1 m of it ...
    double nearest = std::numeric_limits<double>::infinity();
    for (const PersonSpec& p : s.people) {
      nearest = std::min(nearest, PolylineDistance(PersonRoute(p), robot));
    }
    EXPECT_LT(nearest, 1.0);
    // ... at the time a robot there would be: the robot from rest (max_acc)
    // to check_speed along the nominal path, each person at its desired
    // speed from its start time along its route, nobody reacting.
    double closest = std::numeric_limits<double>::infinity();
    double robot_length = 0.0;
    for (size_t i = 0; i + 1 < robot.size(); ++i) robot_length += (robot[i + 1] - robot[i]).norm();
    const double v = expected.check_speed;
    const double a = s.robot.max_acc;
    for (double t = 0.0; t <= s.simulation.duration; t += 0.05) {
      const double ta = v / a;
      const double along = t < ta ? 0.5 * a * t * t : 0.5 * a * ta * ta + v * (t - ta);
      if (along > robot_length) break;
      const Eigen::Vector2d r = Along(robot, along);
      for (const PersonSpec& p : s.people) {
        const double walked = std::max(0.0, t - p.start_time) * p.desired_speed;
        closest = std::min(closest, (Along(PersonRoute(p), walked) - r).norm());
      }
    }
    std::printf("%-18s route to nominal path %.2f m, space-time closest %.2f m\n",
                name.c_str(), nearest, closest);
    EXPECT_LT(closest, 0.5);
  }
}

// Drives the nominal path (straight, or through the via points) at `speed`
// with a proportional heading controller; ground-truth perception, no
// sensors.  Returns the minimum robot-person centre distance.
double DriveNominal(const std::string& name, double speed, bool* reached) {
  Scenario s = LoadScenario(PathOf(name));
  s.perception.mode = PerceptionOptions::Mode::kGroundTruth;
  s.lidar.enabled = false;
  s.camera.enabled = false;
  const std::vector<Eigen::Vector2d> path = NominalPath(s, Scenarios().at(name));
  Simulator sim(std::move(s));
  size_t target = 1;
  while (!sim.done()) {
    const RobotState& r = sim.robot();
    if (target + 1 < path.size() && (path[target] - r.position()).norm() < 0.5) ++target;
    const Eigen::Vector2d d = path[target] - r.position();
    const double error =
        std::remainder(std::atan2(d.y(), d.x()) - r.theta, 2.0 * M_PI);
    sim.Step(std::abs(error) > 1.0 ? 0.1 : speed, 2.0 * error);
  }
  const EpisodeMetrics m = sim.Metrics();
  *reached = m.reached_goal;
  return m.min_distance_centre;
}

TEST(scenarios, ReverseDirectionForcesAnInteraction) {
  // A robot that ignores the person, straight to the goal at 0.5 m/s, comes
  // within 1 m of the person although the person avoids it.
  bool reached = false;
  const double min_distance = DriveNominal("reverse_direction", 0.5, &reached);
  EXPECT_LT(min_distance, 1.0);
  EXPECT_TRUE(reached);
}

TEST(scenarios, BlindRobotMeetsThePeopleInEveryInteractionScenario) {
  // Informative for all scripted scenarios: the minimum centre distance for
  // a robot that ignores people.  Every one is within the personal zone
  // (1.2 m); overtaking is driven at 1.0 m/s (a 0.5 m/s robot never catches
  // the 0.5 m/s person).
  for (const auto& [name, expected] : Scenarios()) {
    if (!expected.interaction) continue;
    SCOPED_TRACE(name);
    bool reached = false;
    const double min_distance = DriveNominal(name, expected.check_speed, &reached);
    RecordProperty(name + "_min_distance_centre", std::to_string(min_distance));
    std::printf("%-18s min centre distance %.2f m, reached goal %d\n", name.c_str(),
                min_distance, reached ? 1 : 0);
    EXPECT_LT(min_distance, 1.2);
  }
}

// The replayed crowds, experiments/scenarios/replay/*.yaml (written by
// scripts/select_replay_windows.py, experiments/scenarios/replay/README.md).
const std::string kReplayDir = kDir + "/replay";

bool SegmentsIntersect(const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                       const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  };
  const double d1 = cross(b - a, p - a);
  const double d2 = cross(b - a, q - a);
  const double d3 = cross(q - p, a - p);
  const double d4 = cross(q - p, b - p);
  return d1 * d2 <= 0.0 && d3 * d4 <= 0.0;
}

// The figure the file's header states, e.g. "(\d+) people cross".
int HeaderFigure(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return -1;
  return std::stoi(m[1].str());
}

TEST(scenarios, EveryReplayLoadsWithTheCommonSetUpAndTheRulesFigures) {
  std::map<std::string, int> per_set;
  for (const auto& entry : std::filesystem::directory_iterator(kReplayDir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const Scenario s = LoadScenario(entry.path().string());
    EXPECT_NO_THROW(ValidateScenario(s));
    ASSERT_TRUE(s.replay.has_value());
    ASSERT_TRUE(s.goal.has_value());
    ++per_set[s.replay->dataset];
    // <set>_<start>, or <set>_<recording>_<start> for a set's other one.
    const std::string window = std::to_string(std::lround(s.replay->start_s));
    const bool default_recording =
        s.replay->recording == ReplayRecordings(s.replay->dataset).front();
    EXPECT_EQ(name, s.replay->dataset + "_" +
                        (default_recording ? "" : s.replay->recording + "_") +
                        window);
    EXPECT_DOUBLE_EQ(s.replay->duration_s, 40.0);
    EXPECT_DOUBLE_EQ(s.simulation.duration, 40.0);
    EXPECT_DOUBLE_EQ(s.goal_tolerance, 0.2);
    EXPECT_DOUBLE_EQ(s.robot.radius, 0.2);
    EXPECT_DOUBLE_EQ(s.robot.max_v, 1.0);
    EXPECT_DOUBLE_EQ(s.robot.min_v, -0.2);
    EXPECT_DOUBLE_EQ(s.robot.max_omega, 0.5);
    EXPECT_DOUBLE_EQ(s.robot.max_acc, 0.5);
    EXPECT_DOUBLE_EQ(s.robot.max_acc_omega, 0.5);
    EXPECT_DOUBLE_EQ(s.lidar.range_max, 8.0);
    EXPECT_NEAR(s.camera.HorizontalFovDeg(), 87.0, 1e-6);
    EXPECT_TRUE(s.world.obstacles().empty());
    const Eigen::Vector2d start = s.robot_start.position();
    const Eigen::Vector2d goal = *s.goal;
    // The world is the recorded place: start and goal lie in it (an
    // episode refuses a goal more than 1 m outside the world's bounds).
    const Bounds place = s.world.bounds();
    for (const Eigen::Vector2d& p : {start, goal}) {
      EXPECT_TRUE((p.array() >= place.min.array()).all() &&
                  (p.array() <= place.max.array()).all())
          << p.transpose();
    }
    // An 8 m line (hotel: its extent's 6.6 m) the robot starts facing.
    const double length = (goal - start).norm();
    EXPECT_GE(length, 6.5);
    EXPECT_LE(length, 8.01);
    EXPECT_NEAR(
        std::remainder(std::atan2(goal.y() - start.y(), goal.x() - start.x()) -
                           s.robot_start.theta,
                       2.0 * M_PI),
        0.0, 1e-3);
    // The rule's clearances: 1 m from everyone present at the window's
    // start (start) and end (goal).
    int crossing = 0;
    for (const PersonSpec& p : s.people) {
      ASSERT_NE(p.replay, nullptr);
      Eigen::Vector2d at;
      Eigen::Vector2d velocity;
      bool active = false;
      p.replay->StateAt(0.0, &at, &velocity, &active);
      if (active) {
        EXPECT_GE((at - start).norm(), 1.0) << "person " << p.id;
      }
      p.replay->StateAt(40.0, &at, &velocity, &active);
      if (active) {
        EXPECT_GE((at - goal).norm(), 1.0) << "person " << p.id;
      }
      // Crossing the robot's line while present.
      std::vector<Eigen::Vector2d> path;
      p.replay->StateAt(p.replay->appear(), &at, &velocity, &active);
      path.push_back(at);
      for (size_t k = 0; k < p.replay->times().size(); ++k) {
        const double t = p.replay->times()[k];
        if (t > p.replay->appear() && t < p.replay->leave()) {
          path.push_back(p.replay->positions()[k]);
        }
      }
      p.replay->StateAt(p.replay->leave(), &at, &velocity, &active);
      path.push_back(at);
      bool crosses = false;
      for (size_t k = 0; k + 1 < path.size() && !crosses; ++k) {
        crosses = SegmentsIntersect(path[k], path[k + 1], start, goal);
      }
      crossing += crosses;
    }
    // The header's figures are what the simulator replays.
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(
        HeaderFigure(text.str(), R"((\d+) people cross the robot's line)"),
        crossing);
    EXPECT_EQ(HeaderFigure(text.str(), R"((\d+) people present in it)"),
              static_cast<int>(s.people.size()));
    EXPECT_GE(crossing, 10);
  }
  for (const std::string& set : ReplayDatasets()) {
    EXPECT_GE(per_set[set], 4) << set;
  }
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
