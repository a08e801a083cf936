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
// sim/render.h (RenderFrame) plus annotations.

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

// The world -> pixel mapping of render.cc's canvas for `bounds` (checked
// against the rendered image's size below).
struct Mapping {
  Mapping(const Bounds& b, const RenderOptions& o) : bounds(b), margin(o.margin_px) {
    const Eigen::Vector2d size = bounds.max - bounds.min;
    scale = o.pixels_per_meter;
    const double largest = std::max(size.x(), size.y()) * scale;
    if (largest > o.max_size_px) scale *= o.max_size_px / largest;
    width = static_cast<int>(std::ceil(size.x() * scale)) + 2 * margin;
    height = static_cast<int>(std::ceil(size.y() * scale)) + 2 * margin;
  }
  cv::Point Px(const Eigen::Vector2d& p) const {
    return cv::Point(
        static_cast<int>(std::lround(margin + (p.x() - bounds.min.x()) * scale)),
        static_cast<int>(std::lround(height - margin - (p.y() - bounds.min.y()) * scale)));
  }
  Bounds bounds;
  int margin;
  double scale = 1.0;
  int width = 0;
  int height = 0;
};

// render.cc's person palette (BGR), so that annotations match the people.
cv::Scalar PersonColour(int id) {
  static const cv::Scalar kPalette[] = {
      {40, 160, 40},  {30, 120, 230}, {160, 40, 160}, {20, 170, 200},
      {120, 90, 30},  {90, 30, 200},  {60, 200, 120}, {200, 140, 60},
  };
  const int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((id % n) + n) % n];
}
const cv::Scalar kRobotColour(200, 80, 20);
const cv::Scalar kGoalColour(0, 0, 200);
const cv::Scalar kText(0, 0, 0);

// Point at arc length s along a polyline (clamped to its ends).
Eigen::Vector2d AlongPolyline(const std::vector<Eigen::Vector2d>& path, double s) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double l = (path[i + 1] - path[i]).norm();
    if (s <= l && l > 0.0) return path[i] + (path[i + 1] - path[i]) * (s / l);
    s -= l;
  }
  return path.back();
}

double PolylineLength(const std::vector<Eigen::Vector2d>& path) {
  double l = 0.0;
  for (size_t i = 0; i + 1 < path.size(); ++i) l += (path[i + 1] - path[i]).norm();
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

void Text(cv::Mat* image, const std::string& text, const cv::Point& at,
          const cv::Scalar& colour, double scale = 0.4) {
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1,
              cv::LINE_AA);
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
  const RenderOptions options;
  cv::Mat image = RenderFrame(s.world, bounds, log, 0, {}, dashed, options);
  const Mapping map(bounds, options);
  if (image.cols != map.width || image.rows != map.height) {
    std::fprintf(stderr,
                 "mpteb_scenario_preview: the renderer's canvas (%dx%d) no longer "
                 "matches this tool's mapping (%dx%d): update Mapping\n",
                 image.cols, image.rows, map.width, map.height);
    return 1;
  }
  const bool few = s.people.size() <= 6;
  // Ids on a crowded replay would hide the paths.
  const bool label_ids = !replay || s.people.size() <= 30;
  int present_at_start = 0;
  for (int i = 0; i < log.num_people(); ++i) {
    present_at_start += log.PersonActive(0, i);
  }
  const int dot = std::max(2, static_cast<int>(std::lround(0.05 * map.scale)));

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
      cv::circle(image, q, dot, kText, cv::FILLED, cv::LINE_AA);
      if (few && (k / every) % 2 == 0) {
        Text(&image, Format("%.0fs", log.times[k]), q + cv::Point(5, 12), c, 0.35);
      }
    }
    if (!label_ids) continue;
    std::string label = std::to_string(p.id);
    if (p.start_time > 0.0) label += Format(" (walks at %.1f s)", p.start_time);
    if (p.group >= 0 && few) label += " g" + std::to_string(p.group);
    Text(&image, label, map.Px(p.start) + cv::Point(map.Px(Eigen::Vector2d(p.radius, 0)).x -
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
        Text(&image, Format("%.0fs", tk), q + cv::Point(4, -6), kRobotColour, 0.35);
      }
    }
  }
  if (s.goal.has_value()) {
    const cv::Point g = map.Px(*s.goal);
    cv::drawMarker(image, g, kGoalColour, cv::MARKER_TILTED_CROSS, 14, 2);
    cv::circle(image, g, std::max(2, static_cast<int>(std::lround(s.goal_tolerance * map.scale))),
               kGoalColour, 1, cv::LINE_AA);
    Text(&image, "goal", g + cv::Point(8, -8), kGoalColour);
  }
  Text(&image, "start", map.Px(s.robot_start.position()) + cv::Point(-20, 22), kRobotColour);

  // Caption band above the picture.
  std::string name = in.substr(in.find_last_of('/') + 1);
  const double distance =
      s.goal.has_value() ? (*s.goal - s.robot_start.position()).norm() : 0.0;
  std::string line1 = name + Format(": robot (%.2f, %.2f) -> goal ", s.robot_start.x,
                                    s.robot_start.y);
  if (s.goal.has_value()) {
    line1 += Format("(%.2f, %.2f), %.2f m; ", s.goal->x(), s.goal->y(), distance);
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

  // Axes in metres along the left and bottom edges, ticks every 1, 2 or 5 m
  // (at least 40 px apart).
  const int left = 46;
  const int top = 16;  // room for the y axis' label
  const int bottom = 34;
  double step = 50.0;
  for (double candidate : {20.0, 10.0, 5.0, 2.0, 1.0}) {
    if (candidate * map.scale >= 40.0) step = candidate;
  }
  cv::Mat plot;
  cv::copyMakeBorder(image, plot, top, bottom, left, 0, cv::BORDER_CONSTANT,
                     cv::Scalar(255, 255, 255));
  const int axis_y = top + image.rows - 1;
  cv::line(plot, cv::Point(left, top), cv::Point(left, axis_y), kText, 1);
  cv::line(plot, cv::Point(left, axis_y), cv::Point(plot.cols - 1, axis_y),
           kText, 1);
  // The visible world: the bounds plus the canvas margin.
  const double pad = map.margin / map.scale;
  const double x_lo = bounds.min.x() - pad;
  const double x_hi = bounds.min.x() + (image.cols - map.margin) / map.scale;
  const double y_lo = bounds.min.y() - pad;
  const double y_hi = bounds.min.y() + (image.rows - map.margin) / map.scale;
  for (double x = std::ceil(x_lo / step) * step; x <= x_hi; x += step) {
    const int u = map.Px(Eigen::Vector2d(x, bounds.min.y())).x + left;
    cv::line(plot, cv::Point(u, axis_y), cv::Point(u, axis_y + 5), kText, 1);
    const std::string label = Format("%g", std::abs(x) < 1e-9 ? 0.0 : x);
    int baseline = 0;
    const int w =
        cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.35, 1, &baseline)
            .width;
    cv::putText(plot, label, cv::Point(u - w / 2, axis_y + 17),
                cv::FONT_HERSHEY_SIMPLEX, 0.35, kText, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(y_lo / step) * step; y <= y_hi; y += step) {
    const int v = top + map.Px(Eigen::Vector2d(bounds.min.x(), y)).y;
    cv::line(plot, cv::Point(left - 5, v), cv::Point(left, v), kText, 1);
    const std::string label = Format("%g", std::abs(y) < 1e-9 ? 0.0 : y);
    int baseline = 0;
    const int w =
        cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.35, 1, &baseline)
            .width;
    cv::putText(plot, label, cv::Point(left - 8 - w, v + 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.35, kText, 1, cv::LINE_AA);
  }
  cv::putText(plot, "x [m]", cv::Point(plot.cols - 44, axis_y + 30),
              cv::FONT_HERSHEY_SIMPLEX, 0.4, kText, 1, cv::LINE_AA);
  cv::putText(plot, "y [m]", cv::Point(2, 12), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              kText, 1, cv::LINE_AA);

  // Legend below the axes: one sample of each mark.
  // kind: 0 start, 1 goal, 2 robot path, 3 person path, 4 person, 5 waypoint.
  struct Entry {
    int kind;
    std::string text;
  };
  std::vector<Entry> entries = {
      {0, "robot start (footprint)"},
      {1, "goal (tolerance circle)"},
      {2, "robot nominal path, dots every 2 s at 0.5 m/s"},
  };
  if (replay) {
    entries.push_back({3, "recorded path while present, dots every 2 s"});
    entries.push_back({4, "person present at t = 0"});
  } else {
    entries.push_back({3, "person's route walked alone, dots every 2 s"});
    entries.push_back({4, "person at its start"});
  }
  bool any_waypoint = false;
  for (const PersonSpec& p : s.people) {
    any_waypoint = any_waypoint || !p.waypoints.empty();
  }
  if (any_waypoint) entries.push_back({5, "waypoint"});
  const int legend_row = 18;
  const int per_row = 2;
  const int legend_rows =
      (static_cast<int>(entries.size()) + per_row - 1) / per_row;
  const int legend_height = 8 + legend_rows * legend_row;
  int column = 0;
  for (const Entry& e : entries) {
    int b = 0;
    column = std::max(
        column,
        48 + cv::getTextSize(e.text, cv::FONT_HERSHEY_SIMPLEX, 0.38, 3, &b)
                 .width);
  }

  // Wide enough for the caption and the legend.
  int baseline = 0;
  const int text_width =
      16 +
      std::max(
          {cv::getTextSize(line1, cv::FONT_HERSHEY_SIMPLEX, 0.45, 3, &baseline)
               .width,
           cv::getTextSize(line2, cv::FONT_HERSHEY_SIMPLEX, 0.38, 3, &baseline)
               .width,
           per_row * column});
  const int extra = std::max(0, text_width - plot.cols);
  cv::Mat framed;
  const int band = 40;
  cv::copyMakeBorder(plot, framed, band, legend_height, extra / 2,
                     extra - extra / 2, cv::BORDER_CONSTANT,
                     cv::Scalar(255, 255, 255));
  Text(&framed, line1, cv::Point(8, 16), kText, 0.45);
  Text(&framed, line2, cv::Point(8, 33), kText, 0.38);
  const cv::Scalar sample_person = PersonColour(1);
  for (size_t e = 0; e < entries.size(); ++e) {
    const int row = static_cast<int>(e) / per_row;
    const int col = static_cast<int>(e) % per_row;
    const cv::Point at(12 + col * column,
                       band + plot.rows + 8 + row * legend_row + 6);
    const cv::Point mid = at + cv::Point(14, 0);
    switch (entries[e].kind) {
      case 0:
        cv::circle(framed, mid, 7, kRobotColour, 2, cv::LINE_AA);
        cv::line(framed, mid, mid + cv::Point(7, 0), kRobotColour, 2,
                 cv::LINE_AA);
        break;
      case 1:
        cv::drawMarker(framed, mid, kGoalColour, cv::MARKER_TILTED_CROSS, 14,
                       2);
        cv::circle(framed, mid, 7, kGoalColour, 1, cv::LINE_AA);
        break;
      case 2:
      case 3: {
        const cv::Scalar c =
            entries[e].kind == 2 ? kRobotColour : sample_person;
        for (int d = 0; d < 28; d += 8) {
          cv::line(framed, at + cv::Point(d, 0), at + cv::Point(d + 4, 0), c, 2,
                   cv::LINE_AA);
        }
        cv::circle(framed, mid, entries[e].kind == 2 ? dot + 1 : dot,
                   entries[e].kind == 2 ? kRobotColour : kText, cv::FILLED,
                   cv::LINE_AA);
        break;
      }
      case 4:
        cv::circle(framed, mid, 6, sample_person, cv::FILLED, cv::LINE_AA);
        break;
      case 5:
        cv::drawMarker(framed, mid, sample_person, cv::MARKER_SQUARE, 9, 2);
        break;
    }
    Text(&framed, entries[e].text, at + cv::Point(36, 4), kText, 0.38);
  }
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
