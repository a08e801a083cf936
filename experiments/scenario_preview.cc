// mpteb_scenario_preview FILE.yaml OUT.png [SECONDS]
//
// A top-down preview of a sim scenario (experiments/scenarios/README.md):
// the world, the robot's start footprint and goal, the robot's nominal path
// (the straight start-goal line, or an A* route around the walls when the
// straight line is blocked) with dots every 2 s for a robot at 0.5 m/s, the
// people at their starts with their ids, their waypoints, and the routes
// they walk over the first SECONDS (default 20, at most the scenario's
// duration) in a people-only simulation (the sim's social force model
// without a robot, so the routes are the scripted ones, not reactions), with
// dots every 2 s.  A replay (people: {replay: ...}) shows the recorded paths
// while present over its whole window (SECONDS, when given, shortens it).
// Axes in metres on the left and bottom, a legend below.  Drawn with
// sim/render.h (DrawFrame) plus annotations, framed by sim/figure.h.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "framework/input_error.h"
#include "opencv2/core.hpp"
#include "opencv2/imgproc.hpp"
#include "sim/metrics.h"
#include "sim/people.h"
#include "sim/render.h"
#include "sim/route_planner.h"
#include "sim/scenario.h"
#include "sim/world.h"

namespace mpteb {
namespace sim {
namespace {

constexpr double kRobotPreviewSpeed = 0.5;  // m/s, for the robot's time dots
constexpr double kDotPeriod = 2.0;          // s between time dots

// Point at arc length s along a polyline (clamped to its ends).
Eigen::Vector2d AlongPolyline(const std::vector<Eigen::Vector2d>& path,
                              double s) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double l = (path[i + 1] - path[i]).norm();
    if (s <= l && l > 0.0) return path[i] + (path[i + 1] - path[i]) * (s / l);
    s -= l;
  }
  return path.back();
}

double PolylineLength(const std::vector<Eigen::Vector2d>& path) {
  double l = 0.0;
  for (size_t i = 0; i + 1 < path.size(); ++i)
    l += (path[i + 1] - path[i]).norm();
  return l;
}

// The robot's nominal path: straight when the line keeps the robot's radius
// from every obstacle, else A* on the sim's route grid.
std::vector<Eigen::Vector2d> NominalRobotPath(const Scenario& s) {
  const Eigen::Vector2d a = s.robot_start.position();
  const Eigen::Vector2d b = *s.goal;
  bool straight = s.world.LineOfSight(a, b);
  const int samples = static_cast<int>(std::ceil((b - a).norm() / 0.05)) + 1;
  for (int k = 0; straight && k <= samples; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / samples);
    if (s.world.Distance(p) < s.robot.radius) straight = false;
  }
  if (straight) return {a, b};
  Bounds bounds = s.world.bounds();
  bounds.Extend(a);
  bounds.Extend(b);
  Bounds padded;
  padded.Extend(bounds.min - Eigen::Vector2d::Constant(1.0));
  padded.Extend(bounds.max + Eigen::Vector2d::Constant(1.0));
  const RoutePlanner planner(s.world, padded, 0.05);
  std::vector<Eigen::Vector2d> path;
  planner.Plan(a, b, s.robot.radius, s.robot.radius + 0.6, &path);
  return path;
}

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0,
                   double d = 0.0, double e = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c, d, e);
  return buffer;
}

int Run(const std::string& in, const std::string& out, double seconds) {
  const Scenario s = LoadScenario(in);
  const bool replay = s.replay.has_value();
  // A replay shows its whole window unless SECONDS says otherwise.
  if (seconds <= 0.0) seconds = replay ? s.simulation.duration : 20.0;

  // People only: the scripted routes without reactions to a robot (a
  // replay's people follow their recording).
  Crowd crowd(&s.world, s.people, PeopleOptionsOf(s),
              s.simulation.population_seed, s.simulation.behaviour_seed);
  const double dt = s.simulation.dt;
  const double horizon = std::min(seconds, s.simulation.duration);
  EpisodeLog log;
  log.robot_radius = s.robot.radius;
  for (const Person& p : crowd.people()) {
    log.person_ids.push_back(p.id);
    log.person_radii.push_back(p.radius);
  }
  auto record = [&](double t) {
    log.times.push_back(t);
    log.robot.push_back(s.robot_start);
    for (const Person& p : crowd.people()) {
      log.person_positions.push_back(p.position);
      log.person_velocities.push_back(p.velocity);
      log.person_active.push_back(p.active ? 1 : 0);
    }
  };
  double t = 0.0;
  record(t);
  const int steps = static_cast<int>(std::lround(horizon / dt));
  for (int k = 0; k < steps; ++k) {
    const bool all_arrived =
        std::all_of(crowd.people().begin(), crowd.people().end(),
                    [](const Person& p) { return p.arrived; });
    if (all_arrived && t > 0.0 && !replay) break;
    crowd.Step(t, dt, nullptr);
    t += dt;
    record(t);
  }
  const double simulated = t;

  std::vector<Eigen::Vector2d> robot_path;
  if (s.goal.has_value()) robot_path = NominalRobotPath(s);

  Bounds bounds = EpisodeBounds(s.world, log);
  auto extend = [&](const Eigen::Vector2d& p) {
    bounds.Extend(p - Eigen::Vector2d::Constant(0.5));
    bounds.Extend(p + Eigen::Vector2d::Constant(0.5));
  };
  if (s.goal.has_value()) extend(*s.goal);
  for (const PersonSpec& p : s.people) {
    for (const Eigen::Vector2d& w : p.waypoints) extend(w);
  }

  std::vector<PredictedPath> dashed;
  if (robot_path.size() >= 2) dashed.push_back({-1, robot_path});
  for (int i = 0; i < log.num_people(); ++i) {
    // One dashed piece per stretch of presence.
    PredictedPath path{log.person_ids[i], {}};
    for (int k = 0; k <= log.num_steps(); ++k) {
      if (k < log.num_steps() && log.PersonActive(k, i)) {
        path.points.push_back(log.PersonPosition(k, i));
        continue;
      }
      if (path.points.size() >= 2) dashed.push_back(path);
      path.points.clear();
    }
  }
  RenderOptions options;
  options.label_people = false;  // labelled below, with their start times
  Canvas map(bounds, options);
  DrawFrame(&map, s.world, log, 0, {}, dashed, options);
  cv::Mat& image = map.image();
  const bool few = s.people.size() <= 6;
  // Ids on a crowded replay would hide the paths.
  const bool label_ids = !replay || s.people.size() <= 30;
  int present_at_start = 0;
  for (int i = 0; i < log.num_people(); ++i) {
    present_at_start += log.PersonActive(0, i);
  }
  const int dot =
      std::max(2, static_cast<int>(std::lround(0.05 * map.scale())));

  // People: waypoints (squares), time dots, ids at the starts.
  for (size_t i = 0; i < s.people.size(); ++i) {
    const PersonSpec& p = s.people[i];
    const cv::Scalar c = PersonColour(p.id);
    for (const Eigen::Vector2d& w : p.waypoints) {
      cv::drawMarker(image, map.Px(w), c, cv::MARKER_SQUARE, 9, 2);
    }
    const int every = static_cast<int>(std::lround(kDotPeriod / dt));
    for (int k = every; k < log.num_steps(); k += every) {
      if (!log.PersonActive(k, static_cast<int>(i))) continue;
      const cv::Point q = map.Px(log.PersonPosition(k, static_cast<int>(i)));
      cv::circle(image, q, dot, kTextColour, cv::FILLED, cv::LINE_AA);
      if (few && (k / every) % 2 == 0) {
        map.Text(Format("%.0fs", log.times[k]), q + cv::Point(5, 12), c, 0.35);
      }
    }
    if (!label_ids) continue;
    std::string label = std::to_string(p.id);
    if (p.start_time > 0.0) label += Format(" (walks at %.1f s)", p.start_time);
    if (p.group >= 0 && few) label += " g" + std::to_string(p.group);
    map.Text(
        label,
        map.Px(p.start) + cv::Point(map.Px(Eigen::Vector2d(p.radius, 0)).x -
                                        map.Px(Eigen::Vector2d(0, 0)).x + 3,
                                    -4),
        c, 0.4);
  }
  // Robot: time dots along the nominal path at 0.5 m/s (from rest with
  // max_acc), the goal with its tolerance.
  if (robot_path.size() >= 2) {
    const double length = PolylineLength(robot_path);
    const double a = s.robot.max_acc;
    const double t_acc = kRobotPreviewSpeed / a;
    for (double tk = kDotPeriod;; tk += kDotPeriod) {
      const double along = tk < t_acc ? 0.5 * a * tk * tk
                                      : 0.5 * a * t_acc * t_acc +
                                            kRobotPreviewSpeed * (tk - t_acc);
      if (along > length) break;
      const cv::Point q = map.Px(AlongPolyline(robot_path, along));
      cv::circle(image, q, dot + 1, kRobotColour, cv::FILLED, cv::LINE_AA);
      if (static_cast<int>(std::lround(tk / kDotPeriod)) % 2 == 0) {
        map.Text(Format("%.0fs", tk), q + cv::Point(4, -6), kRobotColour, 0.35);
      }
    }
  }
  if (s.goal.has_value()) {
    const cv::Point g = map.Px(*s.goal);
    cv::drawMarker(image, g, kGoalColour, cv::MARKER_TILTED_CROSS, 14, 2);
    cv::circle(image, g,
               std::max(2, static_cast<int>(
                               std::lround(s.goal_tolerance * map.scale()))),
               kGoalColour, 1, cv::LINE_AA);
    map.Text("goal", g + cv::Point(8, -8), kGoalColour);
  }
  map.Text("start", map.Px(s.robot_start.position()) + cv::Point(-20, 22),
           kRobotColour);

  // Caption band above the picture.
  std::string name = in.substr(in.find_last_of('/') + 1);
  const double distance =
      s.goal.has_value() ? (*s.goal - s.robot_start.position()).norm() : 0.0;
  std::string line1 = name + Format(": robot (%.2f, %.2f) -> goal ",
                                    s.robot_start.x, s.robot_start.y);
  if (s.goal.has_value()) {
    line1 +=
        Format("(%.2f, %.2f), %.2f m; ", s.goal->x(), s.goal->y(), distance);
  }
  line1 += std::to_string(s.people.size()) + " people";
  std::string line2 = Format(
      "people walk alone (no robot) for %.1f s, dashed; dots every 2 s; "
      "robot dots at 0.5 m/s; squares: waypoints",
      simulated);
  if (replay) {
    const ReplaySource& r = *s.replay;
    line1 += Format(" (%.0f present at t = 0)", present_at_start);
    line2 = r.dataset + "/" + r.recording +
            Format(
                " replayed from %.1f s for %.1f s (shown: %.1f s); recorded "
                "paths dashed while present, dots every 2 s",
                r.start_s, r.duration_s, simulated);
  }

  // Legend: one sample of each mark.
  using Mark = LegendEntry::Mark;
  const cv::Scalar sample_person = PersonColour(1);
  std::vector<LegendEntry> legend = {
      {Mark::kRobotStart, kRobotColour, "robot start (footprint)"},
      {Mark::kGoal, kGoalColour, "goal (tolerance circle)"},
      {Mark::kDashed, kRobotColour,
       "robot nominal path, dots every 2 s at 0.5 m/s"},
  };
  if (replay) {
    legend.push_back({Mark::kDashed, sample_person,
                      "recorded path while present, dots every 2 s"});
    legend.push_back({Mark::kPerson, sample_person, "person present at t = 0"});
  } else {
    legend.push_back({Mark::kDashed, sample_person,
                      "person's route walked alone, dots every 2 s"});
    legend.push_back({Mark::kPerson, sample_person, "person at its start"});
  }
  bool any_waypoint = false;
  for (const PersonSpec& p : s.people) {
    any_waypoint = any_waypoint || !p.waypoints.empty();
  }
  if (any_waypoint)
    legend.push_back({Mark::kWaypoint, sample_person, "waypoint"});
  const cv::Mat framed = FrameFigure(map, {line1, line2}, legend);
  WritePng(out, framed);
  return 0;
}

}  // namespace
}  // namespace sim
}  // namespace mpteb

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s FILE.yaml OUT.png [SECONDS]\n", argv[0]);
    return 2;
  }
  // Absent: 20 s, a replay's whole window.
  const double seconds = argc == 4 ? std::atof(argv[3]) : 0.0;
  if (argc == 4 && !(seconds > 0.0)) {
    std::fprintf(stderr, "%s: SECONDS must be > 0\n", argv[0]);
    return 2;
  }
  try {
    return mpteb::sim::Run(argv[1], argv[2], seconds);
  } catch (const mpteb::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
