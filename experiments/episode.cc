#include "experiments/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "framework/input_error.h"
#include "framework/obstacles.h"
#include "framework/options.h"
#include "framework/yaml_util.h"
#include "glog/logging.h"
#include "planners/planner_factory.h"
#include "predictors/oracle_predictor.h"
#include "predictors/predictor.h"
#include "predictors/predictor_factory.h"
#include "sim/people.h"
#include "sim/render.h"
#include "sim/route_planner.h"
#include "sim/scenario.h"
#include "sim/simulator.h"

namespace mpteb {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The robot's id as an agent of the predictor's scene (people's ids are
// >= 0 in the simulator and >= 1 from the tracker).
constexpr int kRobotAgentId = -1;

// A robot standing still with nobody within this distance of it or of its
// plan is freezing (the freezing robot problem: it stops where nothing
// stops it).
constexpr double kFreezingDistance = 1.5;  // m
// The released model the predictors README measures best on average among
// the pooling (interaction-aware) models; the paper used 20VP-20.
constexpr char kDefaultSganModel[] = "sgan-20vp-20_zara1_12_model.json";
// A track follows the true person nearest to it within this distance
// (Episode::NearestPerson): under simulated perception track ids are the
// tracker's, not the people's.
constexpr double kTrackMatchDistance = 1.0;  // m

double Milliseconds(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since)
      .count();
}

// Whether the parameters set teb key `key`: under TebLocalPlannerROS when
// the file has it (TebConfig::ApplyYaml reads nothing else then), else at
// the top level.
bool HasKeyAnywhere(const YAML::Node& params, const std::string& key) {
  if (!params || !params.IsMap()) return false;
  const YAML::Node ros = params["TebLocalPlannerROS"];
  if (ros) return ros.IsMap() && ros[key];
  return static_cast<bool>(params[key]);
}

// The merged scenario, parsed and checked; *seed (optional) receives the
// seed it was parsed with: options.seed, or the file's simulation.seed (0
// when it has none, as the parser's).
sim::Scenario LoadEpisodeScenario(const EpisodeOptions& options,
                                  uint64_t* seed = nullptr) {
  constexpr uint64_t kMaxSeed = 2147483647;
  if (options.seed && *options.seed > kMaxSeed) {
    throw InputError("seed " + std::to_string(*options.seed) +
                     " out of range [0, 2147483647]");
  }
  YAML::Node root = MergeYaml(LoadYamlFile(options.scenario_file),
                              options.scenario_overrides);
  // The seed goes in before parsing: a random crowd is placed while parsing.
  if (options.seed && root.IsMap() &&
      (!root["simulation"] || root["simulation"].IsMap())) {
    root["simulation"]["seed"] = static_cast<long long>(*options.seed);
  }
  const std::string base_dir =
      std::filesystem::path(options.scenario_file).parent_path().string();
  sim::Scenario scenario =
      sim::ParseScenario(root, options.scenario_file, base_dir);
  if (seed != nullptr) {
    // ParseScenario checked it: an integer in [0, kMaxSeed].
    // YAML::Node() is a null node, which tests true: a file without a
    // simulation section must not read it.
    const bool has_file_seed = root.IsMap() && root["simulation"] &&
                               root["simulation"].IsMap() &&
                               root["simulation"]["seed"];
    *seed = options.seed    ? *options.seed
            : has_file_seed ? root["simulation"]["seed"].as<uint64_t>()
                            : 0;
  }
  if (options.perception == "gt") {
    scenario.perception.mode = sim::PerceptionOptions::Mode::kGroundTruth;
  } else if (options.perception == "sim") {
    scenario.perception.mode = sim::PerceptionOptions::Mode::kSimulated;
  } else {
    throw InputError("perception '" + options.perception +
                     "': expected gt or sim");
  }
  sim::ValidateScenario(scenario);
  if (!scenario.goal) {
    throw InputError(options.scenario_file +
                     ": key 'robot.goal': an episode needs a goal");
  }
  return scenario;
}

// The predictor named on the command line; *oracle is set for "oracle".
std::unique_ptr<Predictor> MakePredictor(const std::string& spec,
                                         OraclePredictor** oracle) {
  *oracle = nullptr;
  if (spec == "cv" || spec == "linear") return CreatePredictor(spec);
  if (spec == "oracle") {
    auto predictor = std::make_unique<OraclePredictor>();
    *oracle = predictor.get();
    return predictor;
  }
  std::string path = spec;
  if (spec == "sgan") {
    if (!HaveSocialGan()) {
      throw InputError(
          "predictor 'sgan' needs a build with libtorch (MPTEB_WITH_TORCH=ON); "
          "this build has cv, linear and oracle");
    }
    path = DefaultSganModelDirectory() + "/" + kDefaultSganModel;
  }
  std::error_code error;  // a path that cannot be looked at is no file
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(path +
                     ": no such predictor model file (predictors: cv, linear, "
                     "sgan, oracle or a Social GAN model file)");
  }
  return CreatePredictor(path);
}

// Ground-truth futures for the oracle predictor.  sim::Crowd cannot be
// copied, so every cycle a fresh crowd is built from the scenario and
// replayed from the start with the robot states the log recorded: the
// social force model is deterministic given its seeds and the robot's
// states, so the replay reproduces the simulator's crowd exactly (checked;
// on a mismatch, e.g. a door changed, it falls back for the rest of the
// episode to constant velocity of the true state).  It is then run on for
// kPredLen * kPredictionStep seconds with the robot keeping its current
// (v, omega): the people's true reaction to that robot, their true noise.
// Cost: the replay grows with the episode (0.1-1 s per 30 s episode).
class CrowdOracle {
 public:
  explicit CrowdOracle(const sim::Simulator* sim) : sim_(sim) {}

  // Future positions by person id.
  std::map<int, std::vector<Eigen::Vector2d>> Futures() {
    const sim::Scenario& sc = sim_->scenario();
    const sim::EpisodeLog& log = sim_->log();
    const double dt = sc.simulation.dt;
    const int now_step = log.num_steps() - 1;
    std::map<int, std::vector<Eigen::Vector2d>> futures;
    if (exact_) {
      sim::Crowd crowd(&sim_->world(), sc.people, sim::PeopleOptionsOf(sc),
                       sc.simulation.population_seed,
                       sc.simulation.behaviour_seed);
      auto agent_of = [&sc](const sim::RobotState& r) {
        sim::RobotAgent agent;
        agent.position = r.position();
        agent.velocity = r.velocity();
        agent.radius = sc.robot.radius;
        return agent;
      };
      for (int i = 0; i < now_step; ++i) {
        const sim::RobotAgent agent = agent_of(log.robot[i]);
        crowd.Step(log.times[i], dt, &agent);
      }
      const std::vector<sim::Person>& truth = sim_->people();
      for (size_t j = 0; j < truth.size() && exact_; ++j) {
        if ((crowd.people()[j].position - truth[j].position).norm() > 1e-9) {
          exact_ = false;
          LOG(WARNING) << "oracle: the crowd replay diverged at t = "
                       << sim_->time()
                       << " s; constant velocity of the true state from now";
        }
      }
      if (exact_) {
        sim::RobotState r = sim_->robot();
        // A replayed person who leaves within the horizon walks on at its
        // last recorded velocity (the window ends its recording).
        std::vector<Eigen::Vector2d> last_position;
        std::vector<Eigen::Vector2d> last_velocity;
        for (const sim::Person& p : crowd.people()) {
          last_position.push_back(p.position);
          last_velocity.push_back(p.velocity);
        }
        std::vector<double> last_time(crowd.people().size(), 0.0);
        int next_sample = 0;
        for (int k = 1; next_sample < kPredLen; ++k) {
          const sim::RobotAgent agent = agent_of(r);
          crowd.Step((now_step + k - 1) * dt, dt, &agent);
          r = sim::IntegrateArc(r, r.v, r.omega, dt);
          for (size_t j = 0; j < crowd.people().size(); ++j) {
            const sim::Person& p = crowd.people()[j];
            if (!p.active) continue;
            last_position[j] = p.position;
            last_velocity[j] = p.velocity;
            last_time[j] = k * dt;
          }
          while (next_sample < kPredLen &&
                 k * dt >= (next_sample + 1) * kPredictionStep - 1e-9) {
            for (size_t j = 0; j < crowd.people().size(); ++j) {
              const sim::Person& p = crowd.people()[j];
              futures[p.id].push_back(
                  p.active ? p.position
                           : Eigen::Vector2d(last_position[j] +
                                             last_velocity[j] *
                                                 (k * dt - last_time[j])));
            }
            ++next_sample;
          }
        }
        return futures;
      }
    }
    for (const sim::Person& p : sim_->people()) {
      for (int j = 0; j < kPredLen; ++j) {
        futures[p.id].push_back(p.position +
                                p.velocity * (j + 1) * kPredictionStep);
      }
    }
    return futures;
  }

 private:
  const sim::Simulator* sim_;
  bool exact_ = true;
};

// A track's history as the predictor wants it (0.4 s apart, resampled when
// the scenario's history period differs).
AgentHistory TrackHistory(const sim::Track& track, double period) {
  AgentHistory h;
  h.id = track.id;
  h.positions = track.history;
  if (h.positions.empty()) h.positions.push_back(track.position);
  const int n = static_cast<int>(h.positions.size());
  for (int k = 0; k < n; ++k)
    h.stamps.push_back(track.stamp - (n - 1 - k) * period);
  if (std::abs(period - kPredictionStep) > 0.01 * kPredictionStep && n > 1) {
    h = ResampleHistory(h, kObsLen);
  }
  return h;
}

// The robot's own past from the log, 0.4 s apart, the last one now.
AgentHistory RobotHistory(const sim::EpisodeLog& log, double dt) {
  AgentHistory h;
  h.id = kRobotAgentId;
  const int now = log.num_steps() - 1;
  const int stride =
      std::max(1, static_cast<int>(std::lround(kPredictionStep / dt)));
  for (int k = kObsLen - 1; k >= 0; --k) {
    const int row = now - k * stride;
    if (row < 0) continue;
    h.positions.push_back(log.robot[row].position());
    h.stamps.push_back(log.times[row]);
  }
  return h;
}

// A forecast as a PredictedPerson with times relative to `now`.
PredictedPerson ToPredictedPerson(const AgentForecast& forecast, int id,
                                  const Eigen::Vector2d& position,
                                  const Eigen::Vector2d& velocity,
                                  double radius, double now) {
  PredictedPerson p;
  p.id = id;
  p.position = position;
  p.velocity = velocity;
  p.radius = radius;
  // A coasting track's stamps may lag; times must be > 0.
  int first = 0;
  while (first < static_cast<int>(forecast.stamps.size()) &&
         forecast.stamps[first] - now <= 1e-6) {
    ++first;
  }
  const int n = static_cast<int>(forecast.stamps.size()) - first;
  if (n <= 0 || forecast.samples.empty()) return p;
  for (int j = first; j < first + n; ++j)
    p.times.push_back(forecast.stamps[j] - now);
  for (const PredTrack& sample : forecast.samples) {
    std::vector<Eigen::Vector2d> points;
    for (int j = first; j < first + n; ++j) points.push_back(sample.col(j));
    p.samples.push_back(std::move(points));
  }
  p.weights.assign(p.samples.size(), 1.0 / p.samples.size());
  return p;
}

std::string JsonNumber(double x) {
  if (!std::isfinite(x)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.10g", x);
  return buffer;
}

// `text` as a JSON string, quotes included.
std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void WriteMetricsJson(const EpisodeResult& result, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  out << "{\n  \"planner\": " << JsonString(result.planner)
      << ",\n  \"scenario\": " << JsonString(result.scenario)
      << ",\n  \"seed\": " << result.seed;
  // The robot the planner drove: each limit with its unit and where it
  // came from, and where the parameters and the scenario disagree.
  out << ",\n  \"robot_limits\": {";
  const std::vector<RobotLimit>& limits = result.limits.limits;
  for (size_t i = 0; i < limits.size(); ++i) {
    out << (i == 0 ? "" : ",") << "\n    " << JsonString(limits[i].key)
        << ": {\"value\": " << JsonNumber(limits[i].value)
        << ", \"unit\": " << JsonString(limits[i].unit)
        << ", \"from\": " << JsonString(limits[i].from) << "}";
  }
  out << (limits.empty() ? "}" : "\n  }");
  out << ",\n  \"robot_limit_disagreements\": [";
  const std::vector<std::string>& notes = result.limits.disagreements;
  for (size_t i = 0; i < notes.size(); ++i) {
    out << (i == 0 ? "" : ",") << "\n    " << JsonString(notes[i]);
  }
  out << (notes.empty() ? "]" : "\n  ]");
  for (const auto& [name, value] : result.metrics) {
    out << ",\n  \"" << name << "\": " << JsonNumber(value);
  }
  out << "\n}\n";
}

void WriteTrajectoryCsv(const sim::EpisodeLog& log, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  out << "t,x,y,theta,v,omega";
  for (int id : log.person_ids) out << ",p" << id << "_x,p" << id << "_y";
  out << "\n";
  out.precision(9);
  for (int s = 0; s < log.num_steps(); ++s) {
    const sim::RobotState& r = log.robot[s];
    out << log.times[s] << "," << r.x << "," << r.y << "," << r.theta << ","
        << r.v << "," << r.omega;
    for (int i = 0; i < log.num_people(); ++i) {
      // An absent person (a replay's, before or after its recording) has
      // empty fields, not a held position.
      if (!log.PersonActive(s, i)) {
        out << ",,";
        continue;
      }
      const Eigen::Vector2d& p = log.PersonPosition(s, i);
      out << "," << p.x() << "," << p.y();
    }
    out << "\n";
  }
}

// The static world as the episode ran it, for `mpteb report`'s player: the
// obstacles (closed doors included), the doors, the robot's start, goal and
// radius and the people's radii.  Geometry rather than the scenario file,
// because a scenario names other files (world, map, recording) by paths
// that do not survive moving the folder to another machine.
void WriteWorldJson(const sim::Scenario& scenario, const sim::World& world,
                    const sim::EpisodeLog& log, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  const auto point = [](const Eigen::Vector2d& p) {
    return "[" + JsonNumber(p.x()) + ", " + JsonNumber(p.y()) + "]";
  };
  out << "{\n  \"scenario\": "
      << JsonString(std::filesystem::path(scenario.source).filename().string());
  const sim::Bounds bounds = world.bounds();
  if (!bounds.Empty()) {
    out << ",\n  \"bounds\": {\"min\": " << point(bounds.min)
        << ", \"max\": " << point(bounds.max) << "}";
  }
  const sim::RobotState& start = scenario.robot_start;
  out << ",\n  \"robot\": {\"start\": [" << JsonNumber(start.x) << ", "
      << JsonNumber(start.y) << ", " << JsonNumber(start.theta)
      << "], \"radius\": " << JsonNumber(log.robot_radius);
  if (scenario.goal) out << ", \"goal\": " << point(*scenario.goal);
  out << ", \"goal_tolerance\": " << JsonNumber(scenario.goal_tolerance) << "}";
  out << ",\n  \"people\": [";
  for (int i = 0; i < log.num_people(); ++i) {
    out << (i == 0 ? "" : ", ") << "{\"id\": " << log.person_ids[i]
        << ", \"radius\": " << JsonNumber(log.person_radii[i]) << "}";
  }
  out << "]";
  out << ",\n  \"obstacles\": [";
  const Obstacles& obstacles = world.obstacles();
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    out << (i == 0 ? "" : ",") << "\n    {\"type\": ";
    switch (o.type) {
      case Obstacle::Type::kPoint:
        out << "\"point\", \"position\": " << point(o.points[0]);
        break;
      case Obstacle::Type::kCircle:
        out << "\"circle\", \"position\": " << point(o.points[0])
            << ", \"radius\": " << JsonNumber(o.radius);
        break;
      case Obstacle::Type::kSegment:
        out << "\"segment\", \"from\": " << point(o.points[0])
            << ", \"to\": " << point(o.points[1]);
        break;
      case Obstacle::Type::kPolygon:
        out << "\"polygon\", \"vertices\": [";
        for (size_t j = 0; j < o.points.size(); ++j) {
          out << (j == 0 ? "" : ", ") << point(o.points[j]);
        }
        out << "]";
        break;
    }
    out << "}";
  }
  out << (obstacles.empty() ? "]" : "\n  ]");
  out << ",\n  \"doors\": [";
  const std::vector<sim::Door>& doors = world.doors();
  for (size_t i = 0; i < doors.size(); ++i) {
    out << (i == 0 ? "" : ", ") << "{\"name\": " << JsonString(doors[i].name)
        << ", \"from\": " << point(doors[i].a)
        << ", \"to\": " << point(doors[i].b)
        << ", \"open\": " << (doors[i].open ? "true" : "false") << "}";
  }
  out << "]\n}\n";
  if (!out) throw InputError(path + ": write failed");
}

// One row per control cycle: what the planner saw, said and commanded.
// The reason is quoted (it may hold commas).
void WriteCyclesCsv(const std::vector<CycleRecord>& cycles,
                    const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  out << "t,x,y,theta,v,omega,status,cmd_v,cmd_omega,planning_ms,"
         "prediction_ms,num_people,reason\n";
  out.precision(9);
  for (const CycleRecord& c : cycles) {
    std::string reason = c.reason;
    for (size_t i = reason.find('"'); i != std::string::npos;
         i = reason.find('"', i + 2)) {
      reason.insert(i, 1, '"');
    }
    out << c.t << "," << c.pose.x << "," << c.pose.y << "," << c.pose.theta
        << "," << c.v << "," << c.omega << "," << ToString(c.status) << ","
        << c.cmd_v << "," << c.cmd_omega << "," << c.planning_ms << ","
        << c.prediction_ms << "," << c.num_people << ",\"" << reason << "\"\n";
  }
}

// Moves the files of `from` into `to`: a rename of the folder when `to`
// does not exist (one step), else file by file (each replaced in one
// step); `from` is removed.
void PublishDirectory(const std::filesystem::path& from,
                      const std::filesystem::path& to) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(to)) {
    if (to.has_parent_path()) fs::create_directories(to.parent_path(), error);
    fs::rename(from, to, error);
  } else {
    for (const auto& entry : fs::directory_iterator(from)) {
      fs::rename(entry.path(), to / entry.path().filename(), error);
      if (error) break;
    }
    if (!error) fs::remove_all(from, error);
  }
  if (error) {
    throw InputError(to.string() +
                     ": cannot move the episode's files into "
                     "place (" +
                     error.message() + ")");
  }
}

}  // namespace

double EpisodeResult::Metric(const std::string& name) const {
  for (const auto& [n, value] : metrics) {
    if (n == name) return value;
  }
  LOG(FATAL) << "unknown metric '" << name << "'";
  return 0.0;
}

bool IsTimingMetric(const std::string& name) {
  return name.size() >= 3 && name.compare(name.size() - 3, 3, "_ms") == 0;
}

// The robot's global route, as move_base's global planner gives it to a
// local planner in ROS: A* on the static map from start to goal keeping the
// robot's radius (plus 5 cm) from walls and preferring 0.5 m more, thinned
// to points about 0.5 m apart.  Without a route (none found) the straight
// line, and *found is false.
std::vector<Eigen::Vector2d> GlobalRoute(const sim::World& world,
                                         const Eigen::Vector2d& start,
                                         const Eigen::Vector2d& goal,
                                         double radius, bool* found) {
  sim::Bounds bounds = world.bounds();
  bounds.Extend(start);
  bounds.Extend(goal);
  bounds.min -= Eigen::Vector2d::Constant(1.0);
  bounds.max += Eigen::Vector2d::Constant(1.0);
  const sim::RoutePlanner planner(world, bounds, 0.05);
  std::vector<Eigen::Vector2d> cells;
  *found = planner.Plan(start, goal, radius + 0.05, radius + 0.5, &cells);
  if (!*found || cells.size() < 2) {
    return {start, goal};
  }
  std::vector<Eigen::Vector2d> route = {cells.front()};
  for (size_t i = 1; i + 1 < cells.size(); ++i) {
    if ((cells[i] - route.back()).norm() >= 0.5) route.push_back(cells[i]);
  }
  route.push_back(goal);
  route.front() = start;
  return route;
}

// The rest of the route from the robot on: the route point closest to the
// robot at or after `*next` (which only moves forward) onwards, with
// headings along the path.
std::vector<Pose2d> RemainingRoute(const std::vector<Eigen::Vector2d>& route,
                                   const Pose2d& robot, size_t* next) {
  size_t best = *next;
  double best_distance = std::numeric_limits<double>::infinity();
  for (size_t i = *next; i < route.size(); ++i) {
    const double d = (route[i] - robot.position()).norm();
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  *next = best;
  std::vector<Pose2d> plan = {robot};
  for (size_t i = best + 1; i < route.size(); ++i) {
    const Eigen::Vector2d d = route[i] - plan.back().position();
    plan.push_back({route[i].x(), route[i].y(), std::atan2(d.y(), d.x())});
  }
  if (plan.size() < 2) plan.push_back(plan.front());
  return plan;
}

namespace {

std::string FormatPoint(const Eigen::Vector2d& p) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "[%.3g, %.3g]", p.x(), p.y());
  return buffer;
}

// The goal must lie within the world (the bounds of its static obstacles
// and doors, and of a replay's recorded place, grown by kGoalMargin; an
// empty world takes any goal): a goal outside it ran a whole episode of
// infeasible cycles.
constexpr double kGoalMargin = 1.0;  // m

void CheckGoalInWorld(const sim::World& world, const Eigen::Vector2d& goal,
                      const std::string& file) {
  const sim::Bounds bounds = world.bounds();
  if (bounds.Empty()) return;
  const Eigen::Vector2d lo =
      bounds.min - Eigen::Vector2d::Constant(kGoalMargin);
  const Eigen::Vector2d hi =
      bounds.max + Eigen::Vector2d::Constant(kGoalMargin);
  if ((goal.array() < lo.array()).any() || (goal.array() > hi.array()).any()) {
    throw InputError(file + ": key 'robot.goal': " + FormatPoint(goal) +
                     " lies outside the world (it spans " +
                     FormatPoint(bounds.min) + " to " +
                     FormatPoint(bounds.max) + "; allowed up to 1 m beyond)");
  }
}

void CheckRouteFound(bool found, const Eigen::Vector2d& start,
                     const Eigen::Vector2d& goal, double radius,
                     const std::string& file) {
  if (found) return;
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.3g", radius + 0.05);
  throw InputError(file +
                   ": key 'robot.goal': no route around the static "
                   "obstacles from the start " +
                   FormatPoint(start) + " to the goal " + FormatPoint(goal) +
                   " keeping " + buffer +
                   " m (the robot's radius + 0.05 m) "
                   "from them");
}

}  // namespace

namespace {

// The scenario's robot as the planner's, limit by limit unless the
// parameters set it; the parameters' value stays, and the disagreement is
// said, where they differ.  InputError for a scenario value that cannot be
// a planner's limit.
RobotLimits ApplyScenarioRobot(const sim::Scenario& scenario,
                               const EpisodeOptions& options, TebConfig* teb) {
  const sim::RobotOptions& robot = scenario.robot;
  const std::string& file = options.scenario_file;
  RobotLimits out;
  auto number = [](double x) { return FormatOptionValue(x); };
  // key: teb's; value: the planner's field; wanted: the scenario's value
  // (unset: it has none); min, max: teb's range.
  auto limit = [&](const char* key, double* value, const char* unit,
                   const char* scenario_key, std::optional<double> wanted,
                   double min, double max) {
    RobotLimit l;
    l.key = key;
    l.unit = unit;
    if (HasKeyAnywhere(options.params, key)) {
      l.from = "params";
      if (wanted && std::abs(*wanted - *value) > 1e-9) {
        out.disagreements.push_back(
            file + ": " + scenario_key + " is " + number(*wanted) + " " + unit +
            ", " + options.params_source + " sets " + key + " " +
            number(*value) + ": the planner plans with " + number(*value));
      }
    } else if (wanted) {
      if (!(*wanted >= min && *wanted <= max)) {
        throw InputError(file + ": key '" + scenario_key +
                         "': " + number(*wanted) + " " + unit +
                         " cannot be the planner's " + key + " (range " +
                         FormatOptionRange(min, max) + "); set " + key +
                         " in the parameters");
      }
      *value = *wanted;
      l.from = scenario_key;
    } else {
      l.from = "default";
    }
    l.value = *value;
    out.limits.push_back(l);
  };
  limit("max_vel_x", &teb->max_vel_x, "m/s", "robot.max_v", robot.max_v, 1e-3,
        100.0);
  // A robot that cannot reverse (min_v >= 0) gives no backward limit: teb
  // needs one > 0, and the robot clamps the planner's backward commands.
  const bool reverses = robot.min_v < 0.0;
  limit("max_vel_x_backwards", &teb->max_vel_x_backwards, "m/s", "robot.min_v",
        reverses ? std::optional<double>(-robot.min_v) : std::nullopt, 1e-3,
        100.0);
  if (!reverses) {
    out.disagreements.push_back(
        file + ": robot.min_v is " + number(robot.min_v) +
        " m/s (the robot does not reverse): the planner keeps "
        "max_vel_x_backwards " +
        number(teb->max_vel_x_backwards) +
        " m/s, and its backward commands are clamped");
  }
  limit("max_vel_theta", &teb->max_vel_theta, "rad/s", "robot.max_omega",
        robot.max_omega, 1e-3, 100.0);
  limit("acc_lim_x", &teb->acc_lim_x, "m/s^2", "robot.max_acc", robot.max_acc,
        1e-3, 1000.0);
  limit("acc_lim_theta", &teb->acc_lim_theta, "rad/s^2", "robot.max_acc_omega",
        robot.max_acc_omega, 1e-3, 1000.0);
  // The footprint: a circle of the scenario's radius unless the parameters
  // give a footprint_model (compared by its circumscribed radius).
  RobotLimit footprint;
  footprint.key = "footprint_radius";
  footprint.unit = "m";
  if (HasKeyAnywhere(options.params, "footprint_model")) {
    footprint.from = "params";
    const double radius = teb->footprint.CircumscribedRadius();
    if (std::abs(radius - robot.radius) > 1e-9) {
      out.disagreements.push_back(
          file + ": robot.radius is " + number(robot.radius) + " m, " +
          options.params_source +
          " sets a footprint_model of circumscribed radius " + number(radius) +
          " m: the planner plans with that footprint");
    }
  } else {
    teb->footprint = RobotFootprint::Circular(robot.radius);
    footprint.from = "robot.radius";
  }
  footprint.value = teb->footprint.CircumscribedRadius();
  out.limits.push_back(footprint);
  return out;
}

// The planner's parameters for an episode: the file's (with the program's
// own terms, if any), the scenario's robot (ApplyScenarioRobot, into
// *limits) and control period where the parameters leave them open.
PlannerParams EpisodePlannerParams(const EpisodeOptions& options,
                                   const sim::Scenario& scenario,
                                   RobotLimits* limits) {
  PlannerParams params =
      options.terms != nullptr
          ? ReadPlannerParams(options.params, options.params_source,
                              *options.terms)
          : ReadPlannerParams(options.params, options.params_source);
  params.threads = options.planner_threads;
  *limits = ApplyScenarioRobot(scenario, options, &params.teb);
  // DWA's dynamic window spans one control period.
  const YAML::Node dwa_section = options.params && options.params.IsMap()
                                     ? options.params["dwa"]
                                     : YAML::Node();
  if (!(dwa_section && dwa_section.IsMap() && dwa_section["sim_period"])) {
    params.dwa.sim_period = scenario.simulation.control_period;
  }
  // So do the crowd baselines' acceleration limits.
  for (const char* section : {"orca", "sf"}) {
    const YAML::Node node = options.params && options.params.IsMap()
                                ? options.params[section]
                                : YAML::Node();
    if (node && node.IsMap() && node["control_period"]) continue;
    (std::string(section) == "orca" ? params.orca.control_period
                                    : params.sf.control_period) =
        scenario.simulation.control_period;
  }
  return params;
}

}  // namespace

std::string RobotLimits::ToString() const {
  std::string text;
  for (const RobotLimit& l : limits) {
    text += (text.empty() ? "" : ", ") + l.key + " " +
            FormatOptionValue(l.value) + " " + l.unit + " (" + l.from + ")";
  }
  return text;
}

RobotLimits CheckEpisodeInput(const EpisodeOptions& options) {
  if (options.num_samples < 1 || options.num_samples > 1000) {
    throw InputError("num_samples " + std::to_string(options.num_samples) +
                     " out of range [1, 1000]");
  }
  const sim::Scenario scenario = LoadEpisodeScenario(options);
  RobotLimits limits;
  const PlannerParams params = EpisodePlannerParams(options, scenario, &limits);
  CreatePlanner(options.planner, params);
  OraclePredictor* oracle = nullptr;
  MakePredictor(options.predictor, &oracle);
  const sim::World& world = scenario.world;
  const Eigen::Vector2d start(scenario.robot_start.x, scenario.robot_start.y);
  CheckGoalInWorld(world, *scenario.goal, options.scenario_file);
  bool found = false;
  GlobalRoute(world, start, *scenario.goal, scenario.robot.radius, &found);
  CheckRouteFound(found, start, *scenario.goal, scenario.robot.radius,
                  options.scenario_file);
  return limits;
}

namespace {

// One closed-loop episode, as RunEpisode takes its steps: Load (everything
// that can be wrong with the input is checked before the first cycle), the
// loop (one Cycle() per control period: perceive, predict, plan, record,
// step), the metrics, the output files.  EpisodeStepper takes the same
// steps one at a time, with the caller's commands if it likes.
class Episode {
 public:
  explicit Episode(const EpisodeOptions& options) : options_(options) {
    Load();
  }

  void Loop() {
    while (!sim_->done()) Cycle();
  }
  // One control cycle with the episode's planner: PrepareRequest, Plan,
  // Apply.
  PlanResult Cycle();
  // This cycle's request (perception and prediction at the simulator's
  // time), made once per cycle.
  const PlanRequest& PrepareRequest();
  // Records this cycle with `plan` as what the planner said and steps the
  // simulator one control period with its command (CHECKs a finite one).
  void Apply(const PlanResult& plan, double planning_ms);

  bool Done() const { return sim_->done(); }
  const sim::Simulator& simulator() const { return *sim_; }
  LocalPlanner& planner() { return *planner_; }

  void ComputeMetrics();
  void WriteOutput() const;

  const EpisodeResult& result() const { return result_; }
  EpisodeResult TakeResult() { return std::move(result_); }

 private:
  void Load();
  PredictorOutput Predict(const std::vector<sim::Track>& tracks);
  PlanRequest Request(const sim::RobotState& robot,
                      const std::vector<sim::Track>& tracks,
                      const PredictorOutput& forecast, double now);
  void WriteBands(const PlanRequest& request, const PlanResult& plan,
                  double now);
  void KeepShown(const PlanRequest& request, const PlanResult& plan,
                 const sim::RobotState& robot, double now);
  void CountFreezing(const sim::RobotState& robot, const PlanResult& plan);
  // The id of the person present nearest to `position` within
  // kTrackMatchDistance, -1 for none.
  int NearestPerson(const Eigen::Vector2d& position) const;
  // The plan and the first sample of every prediction, as drawn.
  std::vector<sim::PredictedPath> ShownPaths(const PlanRequest& request,
                                             const PlanResult& plan) const;
  void WriteVideo(const std::string& path) const;

  const EpisodeOptions& options_;
  EpisodeResult result_;
  uint64_t seed_ = 0;
  // The planner's parameters, which must outlive it.
  PlannerParams params_;
  std::unique_ptr<LocalPlanner> planner_;
  OraclePredictor* oracle_ = nullptr;  // owned by predictor_
  std::unique_ptr<Predictor> predictor_;

  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  double goal_theta_ = 0.0;
  double sensor_range_ = 0.0;
  double history_period_ = 0.0;
  double person_radius_ = 0.0;
  bool ground_truth_ = true;

  std::unique_ptr<sim::Simulator> sim_;
  std::unique_ptr<CrowdOracle> crowd_oracle_;
  std::map<int, double> true_radius_;
  std::vector<Eigen::Vector2d> route_;
  size_t route_next_ = 0;

  // What episode.png shows dashed: the plan and predictions of the cycle of
  // closest approach to anyone (the last cycle without people).
  std::vector<sim::PredictedPath> shown_;
  double closest_ = std::numeric_limits<double>::infinity();
  double shown_time_ = -1.0;  // s, the cycle shown_ is of
  // episode.mp4's frames: a log row, what is drawn dashed, the status line.
  struct VideoFrame {
    int step = 0;
    std::vector<sim::PredictedPath> shown;
    std::string status;
  };
  std::vector<VideoFrame> video_;
  // bands.csv, kept in memory until the output directory is written.
  std::unique_ptr<std::ostringstream> bands_;

  // The cycle in progress between PrepareRequest and Apply.
  struct PendingCycle {
    double now = 0.0;
    sim::RobotState robot;
    int num_people = 0;
    double prediction_ms = 0.0;
    PlanRequest request;
  };
  std::optional<PendingCycle> pending_;

  int cycle_ = 0;
  double freezing_ = 0.0;  // s
};

void Episode::Load() {
  if (options_.num_samples < 1 || options_.num_samples > 1000) {
    throw InputError("num_samples " + std::to_string(options_.num_samples) +
                     " out of range [1, 1000]");
  }
  if (options_.planner_threads < 1 || options_.planner_threads > 256) {
    throw InputError("threads " + std::to_string(options_.planner_threads) +
                     " out of range [1, 256]");
  }
  sim::Scenario scenario = LoadEpisodeScenario(options_, &seed_);
  // The planner drives the scenario's robot (its limits and radius, unless
  // the parameters set them).
  params_ = EpisodePlannerParams(options_, scenario, &result_.limits);
  planner_ = CreatePlanner(options_.planner, params_);
  predictor_ = MakePredictor(options_.predictor, &oracle_);

  result_.planner = options_.planner;
  result_.scenario =
      std::filesystem::path(options_.scenario_file).stem().string();
  result_.seed = seed_;
  result_.max_vel_x = params_.teb.max_vel_x;
  result_.max_vel_x_backwards = params_.teb.max_vel_x_backwards;
  result_.max_vel_theta = params_.teb.max_vel_theta;

  goal_ = *scenario.goal;
  const Eigen::Vector2d start(scenario.robot_start.x, scenario.robot_start.y);
  // The scenario's goal has no yaw: arrive facing along start -> goal.
  goal_theta_ = (goal_ - start).norm() > 1e-9
                    ? std::atan2(goal_.y() - start.y(), goal_.x() - start.x())
                    : scenario.robot_start.theta;
  sensor_range_ = scenario.lidar.range_max;
  history_period_ = scenario.perception.tracker.history_period;
  person_radius_ = scenario.perception.lidar.person_radius;
  ground_truth_ =
      scenario.perception.mode == sim::PerceptionOptions::Mode::kGroundTruth;

  sim_ = std::make_unique<sim::Simulator>(std::move(scenario));
  planner_->Reset();
  crowd_oracle_ = std::make_unique<CrowdOracle>(sim_.get());
  for (const sim::Person& p : sim_->people()) true_radius_[p.id] = p.radius;

  CheckGoalInWorld(sim_->world(), goal_, options_.scenario_file);
  bool route_found = false;
  route_ = GlobalRoute(sim_->world(), start, goal_,
                       sim_->scenario().robot.radius, &route_found);
  CheckRouteFound(route_found, start, goal_, sim_->scenario().robot.radius,
                  options_.scenario_file);

  if (options_.write_bands && !options_.out_dir.empty()) {
    bands_ = std::make_unique<std::ostringstream>();
    bands_->precision(6);
    *bands_ << "cycle_t,kind,id,sample,t,x,y,theta,v,omega\n";
  }
}

// The tracks' histories (and the robot's own) forecast by the predictor;
// the oracle is first given the true futures of the people behind the
// tracks.
PredictorOutput Episode::Predict(const std::vector<sim::Track>& tracks) {
  PredictorInput input;
  for (const sim::Track& t : tracks) {
    input.people.push_back(TrackHistory(t, history_period_));
  }
  input.robot = RobotHistory(sim_->log(), sim_->scenario().simulation.dt);
  if (oracle_ != nullptr) {
    const std::map<int, std::vector<Eigen::Vector2d>> truth =
        crowd_oracle_->Futures();
    std::map<int, std::vector<Eigen::Vector2d>> futures;
    for (const sim::Track& t : tracks) {
      int person = t.id;
      if (!ground_truth_) {
        person = NearestPerson(t.position);
      }
      const auto it = truth.find(person);
      if (it != truth.end()) futures[t.id] = it->second;
    }
    oracle_->SetFutures(futures);
  }
  return predictor_->Predict(input, options_.num_samples,
                             MixSeed(seed_, cycle_));
}

PlanRequest Episode::Request(const sim::RobotState& robot,
                             const std::vector<sim::Track>& tracks,
                             const PredictorOutput& forecast, double now) {
  PlanRequest request;
  request.start = {robot.x, robot.y, robot.theta};
  request.start_v = robot.v;
  request.start_omega = robot.omega;
  request.goal = {goal_.x(), goal_.y(), goal_theta_};
  request.global_plan = RemainingRoute(route_, request.start, &route_next_);
  request.global_plan.back() = request.goal;
  for (const Obstacle& o : sim_->world().obstacles()) {
    if (o.Distance(robot.position()) <= sensor_range_) {
      request.obstacles.push_back(o);
    }
  }
  for (size_t i = 0; i < tracks.size(); ++i) {
    const sim::Track& t = tracks[i];
    const auto r = true_radius_.find(t.id);
    const double radius =
        ground_truth_ && r != true_radius_.end() ? r->second : person_radius_;
    request.people.push_back(ToPredictedPerson(
        forecast.people[i], t.id, t.position, t.velocity, radius, now));
  }
  if (forecast.robot) {
    request.robot_prediction =
        ToPredictedPerson(*forecast.robot, kRobotAgentId, robot.position(),
                          robot.velocity(), sim_->scenario().robot.radius, now);
  }
  return request;
}

const PlanRequest& Episode::PrepareRequest() {
  if (pending_) return pending_->request;
  PendingCycle cycle;
  cycle.now = sim_->time();
  cycle.robot = sim_->robot();
  const std::vector<sim::Track>& tracks = sim_->tracks();
  cycle.num_people = static_cast<int>(tracks.size());

  const auto prediction_start = Clock::now();
  const PredictorOutput forecast = Predict(tracks);
  cycle.prediction_ms = Milliseconds(prediction_start);
  cycle.request = Request(cycle.robot, tracks, forecast, cycle.now);
  pending_ = std::move(cycle);
  return pending_->request;
}

PlanResult Episode::Cycle() {
  const PlanRequest& request = PrepareRequest();
  const auto planning_start = Clock::now();
  PlanResult plan = planner_->Plan(request);
  const double planning_ms = Milliseconds(planning_start);
  Apply(plan, planning_ms);
  return plan;
}

void Episode::Apply(const PlanResult& plan, double planning_ms) {
  CHECK(std::isfinite(plan.v) && std::isfinite(plan.omega))
      << planner_->Name() << " gave a non-finite command";
  PrepareRequest();
  const PendingCycle& cycle = *pending_;
  const PlanRequest& request = cycle.request;
  const double now = cycle.now;
  const sim::RobotState& robot = cycle.robot;

  CycleRecord record;
  record.t = now;
  record.pose = request.start;
  record.v = robot.v;
  record.omega = robot.omega;
  record.status = plan.status;
  record.cmd_v = plan.v;
  record.cmd_omega = plan.omega;
  record.planning_ms = planning_ms;
  record.prediction_ms = cycle.prediction_ms;
  record.num_people = cycle.num_people;
  record.reason = plan.reason;
  record.edges_per_type = plan.edges_per_type;
  record.cost_per_edge_type = plan.cost_per_edge_type;
  result_.cycles.push_back(std::move(record));
  if (bands_ != nullptr) WriteBands(request, plan, now);
  if (options_.render && !options_.out_dir.empty()) {
    KeepShown(request, plan, robot, now);
  }
  if (options_.write_video && !options_.out_dir.empty()) {
    char status[160];
    std::snprintf(status, sizeof(status),
                  "cycle %d: %s, v %.2f m/s, omega %.2f rad/s%s%s", cycle_,
                  ToString(plan.status), plan.v, plan.omega,
                  plan.reason.empty() ? "" : "; ", plan.reason.c_str());
    video_.push_back(
        {sim_->log().num_steps() - 1, ShownPaths(request, plan), status});
  }
  CountFreezing(robot, plan);

  sim_->Step(plan.v, plan.omega);
  pending_.reset();
  ++cycle_;
  if (options_.progress) {
    options_.progress(sim_->time(), sim_->scenario().simulation.duration);
  }
}

void Episode::WriteBands(const PlanRequest& request, const PlanResult& plan,
                         double now) {
  for (const TrajectoryPoint& q : plan.trajectory) {
    *bands_ << now << ",band,,," << q.t << "," << q.x << "," << q.y << ","
            << q.theta << "," << q.v << "," << q.omega << "\n";
  }
  for (const PredictedPerson& p : request.people) {
    for (int k = 0; k < p.NumSamples(); ++k) {
      for (size_t j = 0; j < p.times.size(); ++j) {
        *bands_ << now << ",person," << p.id << "," << k << "," << p.times[j]
                << "," << p.samples[k][j].x() << "," << p.samples[k][j].y()
                << ",,,\n";
      }
    }
  }
}

int Episode::NearestPerson(const Eigen::Vector2d& position) const {
  int id = -1;
  double best = kTrackMatchDistance;
  for (const sim::Person& p : sim_->people()) {
    if (!p.active) continue;
    const double d = (p.position - position).norm();
    if (d < best) {
      best = d;
      id = p.id;
    }
  }
  return id;
}

void Episode::KeepShown(const PlanRequest& request, const PlanResult& plan,
                        const sim::RobotState& robot, double now) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const sim::Person& p : sim_->people()) {
    if (!p.active) continue;
    nearest = std::min(nearest, (p.position - robot.position()).norm());
  }
  if (!(nearest <= closest_ || sim_->people().empty())) return;
  closest_ = nearest;
  shown_time_ = now;
  shown_ = ShownPaths(request, plan);
}

std::vector<sim::PredictedPath> Episode::ShownPaths(
    const PlanRequest& request, const PlanResult& plan) const {
  std::vector<sim::PredictedPath> shown;
  sim::PredictedPath path;
  for (const TrajectoryPoint& q : plan.trajectory) {
    path.points.emplace_back(q.x, q.y);
  }
  shown.push_back(std::move(path));
  for (const PredictedPerson& p : request.people) {
    if (p.samples.empty()) continue;
    sim::PredictedPath predicted;
    // In the colour of the person the track follows; grey (-2) for none.
    const int person = NearestPerson(p.position);
    predicted.id = person >= 0 ? person : -2;
    predicted.points.push_back(p.position);
    for (const Eigen::Vector2d& q : p.samples[0]) {
      predicted.points.push_back(q);
    }
    shown.push_back(std::move(predicted));
  }
  return shown;
}

// Freezing: standing still, and told to stay, with nobody near the plan.
void Episode::CountFreezing(const sim::RobotState& robot,
                            const PlanResult& plan) {
  if (!(std::abs(robot.v) < sim::kStillSpeed && std::abs(robot.omega) < 0.01 &&
        std::abs(plan.v) < sim::kStillSpeed && std::abs(plan.omega) < 0.01 &&
        plan.status != PlanStatus::kGoalReached)) {
    return;
  }
  double nearest = std::numeric_limits<double>::infinity();
  for (const sim::Person& p : sim_->people()) {
    if (!p.active) continue;
    nearest = std::min(nearest, (p.position - robot.position()).norm());
    for (const TrajectoryPoint& q : plan.trajectory) {
      nearest =
          std::min(nearest, (p.position - Eigen::Vector2d(q.x, q.y)).norm());
    }
  }
  if (nearest > kFreezingDistance) {
    freezing_ += sim_->scenario().simulation.control_period;
  }
}

std::string DescribeOutcome(const sim::EpisodeMetrics& m,
                            const sim::EpisodeLog& log,
                            const Eigen::Vector2d& goal) {
  char buffer[192];
  std::string text;
  if (!log.collisions.empty()) {
    const sim::Collision& c = log.collisions.front();
    const std::string who = c.person_id >= 0
                                ? "person " + std::to_string(c.person_id) + ", "
                                : std::string();
    std::snprintf(
        buffer, sizeof(buffer), "collided at %.2f s (%s%s%s)", c.time,
        who.c_str(), sim::FaultName(c.fault).c_str(),
        log.collisions.size() > 1
            ? (", " + std::to_string(log.collisions.size()) + " contacts")
                  .c_str()
            : "");
    text = std::string(buffer) + ", then ";
  }
  const double left =
      log.robot.empty() ? 0.0 : (log.robot.back().position() - goal).norm();
  if (m.reached_goal) {
    std::snprintf(buffer, sizeof(buffer), "reached the goal at %.2f s",
                  m.time_to_goal);
  } else if (m.timeout) {
    std::snprintf(buffer, sizeof(buffer),
                  "timed out at %.2f s, %.2f m from the goal", m.duration,
                  left);
  } else {
    std::snprintf(buffer, sizeof(buffer),
                  "ended at %.2f s, %.2f m from the goal", m.duration, left);
  }
  return text + buffer;
}

void Episode::ComputeMetrics() {
  const sim::EpisodeMetrics m = sim_->Metrics();
  const sim::EpisodeLog& log = sim_->log();
  result_.outcome = DescribeOutcome(m, log, goal_);
  // People present at some step (a replay's slots include people who never
  // appeared before the episode ended).
  const bool people = m.people_present > 0;
  int ok = 0, goal_reached = 0, infeasible = 0, failed = 0;
  double planning_sum = 0.0, planning_max = 0.0;
  double prediction_sum = 0.0, prediction_max = 0.0;
  for (const CycleRecord& c : result_.cycles) {
    ok += c.status == PlanStatus::kOk;
    goal_reached += c.status == PlanStatus::kGoalReached;
    infeasible += c.status == PlanStatus::kInfeasible;
    failed += c.status == PlanStatus::kFailed;
    planning_sum += c.planning_ms;
    planning_max = std::max(planning_max, c.planning_ms);
    prediction_sum += c.prediction_ms;
    prediction_max = std::max(prediction_max, c.prediction_ms);
  }
  const double cycles = static_cast<double>(result_.cycles.size());
  double radius_sum = 0.0;
  for (int i = 0; i < log.num_people(); ++i) {
    for (int k = 0; k < log.num_steps(); ++k) {
      if (log.PersonActive(k, i)) {
        radius_sum += log.person_radii[i];
        break;
      }
    }
  }
  result_.metrics = {
      {"success", m.success ? 1.0 : 0.0},
      {"reached_goal", m.reached_goal ? 1.0 : 0.0},
      {"timeout", m.timeout ? 1.0 : 0.0},
      {"collisions",
       static_cast<double>(m.collisions_robot_on_person +
                           m.collisions_person_on_robot + m.collisions_world)},
      {"collisions_robot_on_person",
       static_cast<double>(m.collisions_robot_on_person)},
      {"collisions_person_on_robot",
       static_cast<double>(m.collisions_person_on_robot)},
      {"collisions_world", static_cast<double>(m.collisions_world)},
      {"total_time_s", m.time_to_goal},
      {"duration_s", m.duration},
      {"path_length_m", m.path_length},
      {"min_hr_center_m", people ? m.min_distance_centre : kNaN},
      {"min_hr_surface_m", people ? m.min_distance_surface : kNaN},
      {"mean_hr_center_m", people ? m.mean_distance_centre : kNaN},
      {"intimate_intrusions", static_cast<double>(m.intimate_intrusions)},
      {"intimate_time_s", m.intimate_time},
      {"personal_intrusions", static_cast<double>(m.personal_intrusions)},
      {"personal_time_s", m.personal_time},
      {"social_intrusions", static_cast<double>(m.social_intrusions)},
      {"social_time_s", m.social_time},
      {"path_irregularity_rad", m.path_irregularity},
      {"linear_jerk", m.mean_linear_jerk},
      {"angular_jerk", m.mean_angular_jerk},
      {"time_not_moving_s", m.time_not_moving},
      {"time_reversing_s", m.time_reversing},
      {"freezing_s", freezing_},
      {"robot_radius_m", log.robot_radius},
      {"person_radius_m", people ? radius_sum / m.people_present : kNaN},
      {"num_people", static_cast<double>(m.people_present)},
      {"cycles", cycles},
      {"cycles_ok", static_cast<double>(ok)},
      {"cycles_goal_reached", static_cast<double>(goal_reached)},
      {"cycles_infeasible", static_cast<double>(infeasible)},
      {"cycles_failed", static_cast<double>(failed)},
      {"mean_planning_ms", cycles > 0 ? planning_sum / cycles : 0.0},
      {"max_planning_ms", planning_max},
      {"mean_prediction_ms", cycles > 0 ? prediction_sum / cycles : 0.0},
      {"max_prediction_ms", prediction_max},
  };
  if (options_.keep_trajectory) {
    EpisodeTrajectory& out = result_.trajectory;
    out = EpisodeTrajectory();
    out.person_ids = log.person_ids;
    for (int s = 0; s < log.num_steps(); ++s) {
      const sim::RobotState& r = log.robot[s];
      out.t.push_back(log.times[s]);
      out.x.push_back(r.x);
      out.y.push_back(r.y);
      out.theta.push_back(r.theta);
      out.v.push_back(r.v);
      out.omega.push_back(r.omega);
      for (int i = 0; i < log.num_people(); ++i) {
        const bool active = log.PersonActive(s, i);
        const Eigen::Vector2d& p = log.PersonPosition(s, i);
        out.person_x.push_back(active ? p.x() : kNaN);
        out.person_y.push_back(active ? p.y() : kNaN);
      }
    }
  }
}

void Episode::WriteVideo(const std::string& path) const {
  const sim::EpisodeLog& log = sim_->log();
  sim::Bounds bounds = sim::EpisodeBounds(sim_->world(), log);
  bounds.Extend(goal_ - Eigen::Vector2d::Constant(0.5));
  bounds.Extend(goal_ + Eigen::Vector2d::Constant(0.5));
  sim::RenderOptions options;
  options.max_size_px = 1000;
  // Real time: one frame per control cycle.
  sim::VideoRecorder recorder(
      path, bounds, 1.0 / sim_->scenario().simulation.control_period, options);
  for (const VideoFrame& frame : video_) {
    recorder.AddFrame(sim_->world(), log, frame.step, {}, frame.shown,
                      frame.status);
  }
}

void Episode::WriteOutput() const {
  if (options_.out_dir.empty()) return;
  // Written into a temporary folder beside out_dir and moved into place
  // at the end, so that the files appear together or not at all (a
  // failure, e.g. writing episode.png, leaves nothing behind).
  namespace fs = std::filesystem;
  const fs::path out = options_.out_dir;
  const fs::path temporary = out.string() + ".partial";
  std::error_code error;
  fs::remove_all(temporary, error);
  fs::create_directories(temporary, error);
  if (error) {
    throw InputError(temporary.string() + ": cannot create directory (" +
                     error.message() + ")");
  }
  try {
    const std::string dir = temporary.string();
    WriteMetricsJson(result_, dir + "/metrics.json");
    WriteTrajectoryCsv(sim_->log(), dir + "/trajectory.csv");
    WriteCyclesCsv(result_.cycles, dir + "/cycles.csv");
    WriteWorldJson(sim_->scenario(), sim_->world(), sim_->log(),
                   dir + "/world.json");
    if (bands_ != nullptr) {
      const std::string path = dir + "/bands.csv";
      std::ofstream out_file(path);
      if (!out_file) throw InputError(path + ": cannot write file");
      out_file << bands_->str();
      if (!out_file) throw InputError(path + ": write failed");
    }
    if (options_.write_video) WriteVideo(dir + "/episode.mp4");
    if (options_.render) {
      sim::EpisodeNotes notes;
      char line[256];
      std::snprintf(line, sizeof(line), "%s, planner %s, seed %llu: %s",
                    result_.scenario.c_str(), result_.planner.c_str(),
                    static_cast<unsigned long long>(result_.seed),
                    result_.outcome.c_str());
      notes.caption.push_back(line);
      std::snprintf(line, sizeof(line),
                    "perception %s, predictor %s (%d samples); min distance "
                    "%.2f m surface, path %.2f m",
                    options_.perception.c_str(), options_.predictor.c_str(),
                    options_.num_samples, result_.Metric("min_hr_surface_m"),
                    result_.Metric("path_length_m"));
      notes.caption.push_back(line);
      notes.goal = goal_;
      notes.goal_tolerance = sim_->scenario().goal_tolerance;
      notes.shown_time = shown_time_;
      sim::WritePng(
          dir + "/episode.png",
          sim::RenderEpisode(sim_->world(), sim_->log(), shown_, notes));
    }
    PublishDirectory(temporary, out);
  } catch (...) {
    fs::remove_all(temporary, error);
    throw;
  }
}

}  // namespace

EpisodeResult RunEpisode(const EpisodeOptions& options) {
  Episode episode(options);
  episode.Loop();
  episode.ComputeMetrics();
  episode.WriteOutput();
  return episode.TakeResult();
}

struct EpisodeStepper::Impl {
  explicit Impl(EpisodeOptions o) : options(std::move(o)), episode(options) {}
  const EpisodeOptions options;  // the episode keeps a reference
  Episode episode;
};

namespace {

// yaml-cpp nodes share their memory between copies and are not safe to
// read from two threads (see RunExperiment): the stepper gets its own.
EpisodeOptions WithOwnYaml(EpisodeOptions options) {
  options.params = YAML::Clone(options.params);
  options.scenario_overrides = YAML::Clone(options.scenario_overrides);
  return options;
}

}  // namespace

EpisodeStepper::EpisodeStepper(EpisodeOptions options)
    : impl_(std::make_unique<Impl>(WithOwnYaml(std::move(options)))) {}

EpisodeStepper::~EpisodeStepper() = default;

bool EpisodeStepper::Done() const { return impl_->episode.Done(); }

const sim::Simulator& EpisodeStepper::Simulator() const {
  return impl_->episode.simulator();
}

const PlanRequest& EpisodeStepper::Request() {
  CHECK(!Done()) << "the episode is over";
  return impl_->episode.PrepareRequest();
}

PlanResult EpisodeStepper::Cycle() {
  CHECK(!Done()) << "the episode is over";
  return impl_->episode.Cycle();
}

void EpisodeStepper::Step(const PlanResult& plan) {
  CHECK(!Done()) << "the episode is over";
  impl_->episode.Apply(plan, 0.0);
}

LocalPlanner& EpisodeStepper::Planner() { return impl_->episode.planner(); }

EpisodeResult EpisodeStepper::Result() {
  impl_->episode.ComputeMetrics();
  return impl_->episode.result();
}

}  // namespace mpteb
