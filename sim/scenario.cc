#include "sim/scenario.h"

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <sstream>

#include "framework/input_error.h"
#include "framework/yaml_util.h"
#include "sim/recording.h"
#include "sim/yaml_helpers.h"

namespace mpteb {
namespace sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxSeed = std::numeric_limits<int>::max();

EndBehaviour ParseEnd(const YamlMap& map, const std::string& key,
                      EndBehaviour fallback) {
  if (!map.Has(key)) return fallback;
  const std::string s = map.GetEnum(key, {"stop", "loop", "reverse"});
  if (s == "loop") return EndBehaviour::kLoop;
  if (s == "reverse") return EndBehaviour::kReverse;
  return EndBehaviour::kStop;
}

void ParseSimulation(const YamlMap& map, SimulationOptions* o) {
  map.CheckKeys({"dt", "control_period", "duration", "seed", "population_seed",
                 "behaviour_seed", "sensor_seed", "end_on_collision",
                 "stop_at_goal"});
  o->dt = map.GetDouble("dt", o->dt, 1e-4, 0.5);
  o->control_period = map.GetDouble("control_period", o->control_period, 1e-4, 10.0);
  const double ratio = o->control_period / o->dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || std::round(ratio) < 1) {
    map.Fail("control_period", "must be a whole multiple of dt (" +
                                   std::to_string(o->dt) + " s)");
  }
  o->duration = map.GetDouble("duration", o->duration, 0.0, 1e6);
  const uint64_t seed = static_cast<uint64_t>(map.GetInt("seed", 0, 0, kMaxSeed));
  o->population_seed = map.Has("population_seed")
                           ? static_cast<uint64_t>(map.GetInt("population_seed", 0, kMaxSeed))
                           : DeriveSeed(seed, 1);
  o->behaviour_seed = map.Has("behaviour_seed")
                          ? static_cast<uint64_t>(map.GetInt("behaviour_seed", 0, kMaxSeed))
                          : DeriveSeed(seed, 2);
  o->sensor_seed = map.Has("sensor_seed")
                       ? static_cast<uint64_t>(map.GetInt("sensor_seed", 0, kMaxSeed))
                       : DeriveSeed(seed, 3);
  o->end_on_collision = map.GetBool("end_on_collision", o->end_on_collision);
  o->stop_at_goal = map.GetBool("stop_at_goal", o->stop_at_goal);
}

void ParseRobot(const YamlMap& map, Scenario* s) {
  map.CheckKeys({"start", "goal", "goal_tolerance", "radius", "wheel_base",
                 "max_v", "min_v", "max_omega", "max_acc", "max_acc_omega",
                 "max_wheel_speed"});
  RobotOptions& o = s->robot;
  if (map.Has("start")) {
    const std::vector<double> start = map.GetDoubles("start", 3);
    s->robot_start.x = start[0];
    s->robot_start.y = start[1];
    s->robot_start.theta = start[2];
  }
  if (map.Has("goal")) s->goal = GetPoint(map, "goal");
  s->goal_tolerance = map.GetDouble("goal_tolerance", s->goal_tolerance, 1e-3, 100.0);
  o.radius = map.GetDouble("radius", o.radius, 0.01, 10.0);
  o.wheel_base = map.GetDouble("wheel_base", o.wheel_base, 0.01, 10.0);
  o.max_v = map.GetDouble("max_v", o.max_v, 0.0, 20.0);
  o.min_v = map.GetDouble("min_v", o.min_v, -20.0, 20.0);
  if (o.min_v > o.max_v) map.Fail("min_v", "must not exceed max_v");
  o.max_omega = map.GetDouble("max_omega", o.max_omega, 0.0, 50.0);
  o.max_acc = map.GetDouble("max_acc", o.max_acc, 1e-3, 1e3);
  o.max_acc_omega = map.GetDouble("max_acc_omega", o.max_acc_omega, 1e-3, 1e3);
  o.max_wheel_speed = map.GetDouble("max_wheel_speed", o.max_wheel_speed, 1e-3, kInf);
}

void ParseSocialForce(const YamlMap& map, SocialForceParams* p) {
  map.CheckKeys({"tau", "strength", "lambda", "gamma", "n", "n_prime",
                 "reference_radius", "interaction_range", "fov_deg",
                 "behind_weight", "wall_strength", "wall_range", "wall_cutoff", "wall_nearest_only",
                 "max_speed_factor", "desired_speed_mean", "desired_speed_std",
                 "desired_speed_min", "desired_speed_max", "noise_std",
                 "group_strength", "react_to_robot", "robot_factor",
                 "goal_tolerance", "plan_routes", "route_resolution",
                 "route_clearance", "bodies", "body_stiffness", "body_friction",
                 "mass", "slow_for_bodies", "collision_time"});
  p->tau = map.GetDouble("tau", p->tau, 1e-3, 100.0);
  p->strength = map.GetDouble("strength", p->strength, 0.0, 1e3);
  p->lambda = map.GetDouble("lambda", p->lambda, 0.0, 100.0);
  p->gamma = map.GetDouble("gamma", p->gamma, 1e-3, 100.0);
  p->n = map.GetDouble("n", p->n, 0.0, 100.0);
  p->n_prime = map.GetDouble("n_prime", p->n_prime, 0.0, 100.0);
  p->reference_radius = map.GetDouble("reference_radius", p->reference_radius, 0.0, 5.0);
  p->interaction_range = map.GetDouble("interaction_range", p->interaction_range, 0.0, 1e3);
  p->fov_deg = map.GetDouble("fov_deg", p->fov_deg, 0.0, 360.0);
  p->behind_weight = map.GetDouble("behind_weight", p->behind_weight, 0.0, 1.0);
  p->wall_strength = map.GetDouble("wall_strength", p->wall_strength, 0.0, 1e4);
  p->wall_range = map.GetDouble("wall_range", p->wall_range, 1e-3, 10.0);
  p->wall_cutoff = map.GetDouble("wall_cutoff", p->wall_cutoff, 0.0, 100.0);
  p->wall_nearest_only = map.GetBool("wall_nearest_only", p->wall_nearest_only);
  p->max_speed_factor = map.GetDouble("max_speed_factor", p->max_speed_factor, 1.0, 10.0);
  p->desired_speed_mean = map.GetDouble("desired_speed_mean", p->desired_speed_mean, 0.0, 10.0);
  p->desired_speed_std = map.GetDouble("desired_speed_std", p->desired_speed_std, 0.0, 10.0);
  p->desired_speed_min = map.GetDouble("desired_speed_min", p->desired_speed_min, 0.0, 10.0);
  p->desired_speed_max = map.GetDouble("desired_speed_max", p->desired_speed_max, 0.0, 10.0);
  if (p->desired_speed_min > p->desired_speed_max) {
    map.Fail("desired_speed_min", "must not exceed desired_speed_max");
  }
  p->noise_std = map.GetDouble("noise_std", p->noise_std, 0.0, 100.0);
  p->group_strength = map.GetDouble("group_strength", p->group_strength, 0.0, 100.0);
  p->react_to_robot = map.GetBool("react_to_robot", p->react_to_robot);
  p->robot_factor = map.GetDouble("robot_factor", p->robot_factor, 0.0, 100.0);
  p->goal_tolerance = map.GetDouble("goal_tolerance", p->goal_tolerance, 0.01, 10.0);
  p->plan_routes = map.GetBool("plan_routes", p->plan_routes);
  p->route_resolution = map.GetDouble("route_resolution", p->route_resolution, 0.01, 1.0);
  p->route_clearance = map.GetDouble("route_clearance", p->route_clearance, 0.0, 5.0);
  p->bodies = map.GetBool("bodies", p->bodies);
  p->body_stiffness = map.GetDouble("body_stiffness", p->body_stiffness, 0.0, 1e7);
  p->body_friction = map.GetDouble("body_friction", p->body_friction, 0.0, 1e7);
  p->mass = map.GetDouble("mass", p->mass, 1.0, 1e3);
  p->slow_for_bodies = map.GetBool("slow_for_bodies", p->slow_for_bodies);
  p->collision_time = map.GetDouble("collision_time", p->collision_time, 1e-3, 10.0);
}

void ParseOrca(const YamlMap& map, OrcaPeopleParams* p) {
  map.CheckKeys({"neighbor_dist", "max_neighbors", "time_horizon",
                 "time_horizon_obst", "preferred_speed"});
  agents::OrcaParams& o = p->orca;
  o.neighbor_dist = map.GetDouble("neighbor_dist", o.neighbor_dist, 0.0, 1e3);
  o.max_neighbors = map.GetInt("max_neighbors", o.max_neighbors, 0, 10000);
  o.time_horizon = map.GetDouble("time_horizon", o.time_horizon, 1e-3, 1e3);
  o.time_horizon_obst =
      map.GetDouble("time_horizon_obst", o.time_horizon_obst, 1e-3, 1e3);
  p->preferred_speed = map.GetDouble("preferred_speed", p->preferred_speed, 0.0, 10.0);
}

PersonSpec ParsePerson(const YamlMap& map, int index) {
  map.CheckKeys({"id", "start", "waypoints", "goal", "at_end", "desired_speed",
                 "radius", "height", "group", "react_to_robot", "start_time"});
  PersonSpec p;
  p.id = map.GetInt("id", index + 1, 0, kMaxSeed);
  p.start = GetPoint(map, "start");
  if (map.Has("waypoints")) p.waypoints = GetPoints(map, "waypoints", 1);
  if (map.Has("goal")) p.waypoints.push_back(GetPoint(map, "goal"));
  p.at_end = ParseEnd(map, "at_end", EndBehaviour::kStop);
  p.desired_speed = map.Has("desired_speed")
                        ? map.GetDouble("desired_speed", 0.0, 10.0)
                        : -1.0;
  p.radius = map.GetDouble("radius", p.radius, 0.05, 2.0);
  p.height = map.GetDouble("height", p.height, 0.1, 3.0);
  p.group = map.GetInt("group", -1, -1, kMaxSeed);
  if (map.Has("react_to_robot")) p.react_to_robot = map.GetBool("react_to_robot") ? 1 : 0;
  p.start_time = map.GetDouble("start_time", 0.0, 0.0, 1e6);
  return p;
}

// People placed at random in an area, free of obstacles and each other.
void ParseCrowd(const YamlMap& map, const World& world, uint64_t seed,
                const Eigen::Vector2d& robot, double robot_radius,
                std::vector<PersonSpec>* people) {
  map.CheckKeys({"count", "area", "waypoints", "at_end", "radius", "height",
                 "first_id", "react_to_robot"});
  const int count = map.GetInt("count", 0, 1000);
  const std::vector<double> area = map.GetDoubles("area", 4);
  if (!(area[2] > area[0] && area[3] > area[1])) {
    map.Fail("area", "expected [x_min, y_min, x_max, y_max] with max > min");
  }
  const int waypoints = map.GetInt("waypoints", 1, 0, 100);
  const EndBehaviour at_end = ParseEnd(map, "at_end", EndBehaviour::kLoop);
  const double radius = map.GetDouble("radius", 0.3, 0.05, 2.0);
  const double height = map.GetDouble("height", 1.75, 0.1, 3.0);
  int next_id = map.GetInt("first_id", 1000, 0, kMaxSeed);
  const int react = map.Has("react_to_robot") ? (map.GetBool("react_to_robot") ? 1 : 0) : -1;
  // Its own stream of the population seed: adding a crowd does not change
  // the desired speeds drawn for the listed people.
  std::mt19937_64 rng(DeriveSeed(seed, 17));
  std::uniform_real_distribution<double> ux(area[0], area[2]);
  std::uniform_real_distribution<double> uy(area[1], area[3]);
  auto sample_free = [&](bool check_people, Eigen::Vector2d* out) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const Eigen::Vector2d p(ux(rng), uy(rng));
      if (world.Distance(p) < radius + 0.05) continue;
      bool clear = (p - robot).norm() >= radius + robot_radius + 0.1;
      if (check_people) {
        for (const PersonSpec& other : *people) {
          if ((other.start - p).norm() < radius + other.radius + 0.1) clear = false;
        }
      }
      if (!clear) continue;
      *out = p;
      return true;
    }
    return false;
  };
  for (int i = 0; i < count; ++i) {
    PersonSpec p;
    p.id = next_id++;
    p.radius = radius;
    p.height = height;
    p.at_end = at_end;
    p.react_to_robot = react;
    if (!sample_free(true, &p.start)) {
      map.Fail("count", "cannot place person " + std::to_string(i) +
                            " in the free part of 'area'");
    }
    for (int k = 0; k < waypoints; ++k) {
      Eigen::Vector2d w;
      if (!sample_free(false, &w)) map.Fail("area", "no free space for waypoints");
      p.waypoints.push_back(w);
    }
    people->push_back(std::move(p));
  }
}

void ParseLidar(const YamlMap& map, LidarOptions* o) {
  map.CheckKeys({"enabled", "pose", "beams", "fov_deg", "range_min",
                 "range_max", "noise_std", "rate"});
  o->enabled = map.GetBool("enabled", o->enabled);
  if (map.Has("pose")) {
    const std::vector<double> pose = map.GetDoubles("pose", 3);
    o->pose = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  }
  o->beams = map.GetInt("beams", o->beams, 1, 100000);
  o->fov_deg = map.GetDouble("fov_deg", o->fov_deg, 1e-3, 360.0);
  o->range_min = map.GetDouble("range_min", o->range_min, 0.0, 1e3);
  o->range_max = map.GetDouble("range_max", o->range_max, 1e-3, 1e3);
  if (o->range_max <= o->range_min) map.Fail("range_max", "must exceed range_min");
  o->noise_std = map.GetDouble("noise_std", o->noise_std, 0.0, 10.0);
  o->rate = map.GetDouble("rate", o->rate, 1e-3, 1e4);
}

void ParseCamera(const YamlMap& map, CameraOptions* o) {
  map.CheckKeys({"enabled", "pose", "width", "height", "hfov_deg", "fx", "fy",
                 "cx", "cy", "min_depth", "max_depth", "depth_noise", "rate",
                 "box_noise_px", "miss_probability", "false_positive_rate",
                 "min_visible_fraction", "min_box_pixels"});
  o->enabled = map.GetBool("enabled", o->enabled);
  if (map.Has("pose")) {
    const std::vector<double> pose = map.GetDoubles("pose", 4);
    o->pose = Eigen::Vector4d(pose[0], pose[1], pose[2], pose[3]);
    if (pose[2] <= 0.0) map.Fail("pose", "the camera height (third value) must be > 0");
  }
  o->width = map.GetInt("width", o->width, 1, 10000);
  o->height = map.GetInt("height", o->height, 1, 10000);
  if (map.Has("fx") && map.Has("hfov_deg")) {
    map.Fail("hfov_deg", "give either fx or hfov_deg, not both");
  }
  const double hfov = map.GetDouble("hfov_deg", 87.0, 1.0, 179.0);
  o->fx = map.Has("fx") ? map.GetDouble("fx", 1e-3, 1e6)
                        : 0.5 * o->width / std::tan(0.5 * hfov * M_PI / 180.0);
  o->fy = map.GetDouble("fy", o->fx, 1e-3, 1e6);
  o->cx = map.GetDouble("cx", 0.5 * (o->width - 1), -1e5, 1e5);
  o->cy = map.GetDouble("cy", 0.5 * (o->height - 1), -1e5, 1e5);
  o->min_depth = map.GetDouble("min_depth", o->min_depth, 0.0, 1e3);
  o->max_depth = map.GetDouble("max_depth", o->max_depth, 1e-3, 1e3);
  if (o->max_depth <= o->min_depth) map.Fail("max_depth", "must exceed min_depth");
  o->depth_noise = map.GetDouble("depth_noise", o->depth_noise, 0.0, 1.0);
  o->rate = map.GetDouble("rate", o->rate, 1e-3, 1e4);
  o->box_noise_px = map.GetDouble("box_noise_px", o->box_noise_px, 0.0, 1e3);
  o->miss_probability = map.GetDouble("miss_probability", o->miss_probability, 0.0, 1.0);
  o->false_positive_rate =
      map.GetDouble("false_positive_rate", o->false_positive_rate, 0.0, 100.0);
  o->min_visible_fraction =
      map.GetDouble("min_visible_fraction", o->min_visible_fraction, 0.0, 1.0);
  o->min_box_pixels = map.GetInt("min_box_pixels", o->min_box_pixels, 1, 100000000);
}

void ParsePerception(const YamlMap& map, PerceptionOptions* o) {
  map.CheckKeys({"mode", "detector", "ground_truth_range", "match_distance",
                 "history_period", "history_length", "camera_detector",
                 "lidar_detector", "fusion", "tracker"});
  o->mode = map.GetEnum("mode", {"ground_truth", "simulated"}, "simulated") ==
                    "ground_truth"
                ? PerceptionOptions::Mode::kGroundTruth
                : PerceptionOptions::Mode::kSimulated;
  const std::string detector =
      map.GetEnum("detector", {"camera", "lidar", "fusion"}, "fusion");
  o->detector = detector == "camera"  ? PerceptionOptions::Detector::kCamera
                : detector == "lidar" ? PerceptionOptions::Detector::kLidar
                                      : PerceptionOptions::Detector::kFusion;
  o->ground_truth_range = map.GetDouble("ground_truth_range", kInf, 0.0, kInf);
  o->match_distance = map.GetDouble("match_distance", o->match_distance, 1e-3, 10.0);
  TrackerOptions& t = o->tracker;
  t.history_period = map.GetDouble("history_period", t.history_period, 1e-3, 10.0);
  t.history_length = map.GetInt("history_length", t.history_length, 1, 1000);
  if (map.Has("camera_detector")) {
    const YamlMap c = map.GetMap("camera_detector");
    c.CheckKeys({"person_radius", "depth_window", "reject_truncated",
                 "max_range", "min_valid_pixels"});
    CameraDetectorOptions& d = o->camera;
    d.person_radius = c.GetDouble("person_radius", d.person_radius, 0.0, 2.0);
    d.depth_window = c.GetDouble("depth_window", d.depth_window, 0.01, 1.0);
    d.reject_truncated = c.GetBool("reject_truncated", d.reject_truncated);
    d.max_range = c.GetDouble("max_range", d.max_range, 0.0, 1e3);
    d.min_valid_pixels = c.GetInt("min_valid_pixels", d.min_valid_pixels, 1, 100000000);
  }
  if (map.Has("lidar_detector")) {
    const YamlMap l = map.GetMap("lidar_detector");
    l.CheckKeys({"cluster_tolerance", "min_points", "max_points", "min_width",
                 "max_width", "person_radius", "remove_static", "static_margin",
                 "max_range", "brute_force_below"});
    LidarDetectorOptions& d = o->lidar;
    d.cluster_tolerance = l.GetDouble("cluster_tolerance", d.cluster_tolerance, 1e-3, 10.0);
    d.min_points = l.GetInt("min_points", d.min_points, 1, 100000);
    d.max_points = l.GetInt("max_points", d.max_points, 1, 100000);
    if (d.max_points < d.min_points) l.Fail("max_points", "must be >= min_points");
    d.min_width = l.GetDouble("min_width", d.min_width, 0.0, 100.0);
    d.max_width = l.GetDouble("max_width", d.max_width, 0.0, 100.0);
    if (d.max_width < d.min_width) l.Fail("max_width", "must be >= min_width");
    d.person_radius = l.GetDouble("person_radius", d.person_radius, 0.0, 2.0);
    d.remove_static = l.GetBool("remove_static", d.remove_static);
    d.static_margin = l.GetDouble("static_margin", d.static_margin, 0.0, 10.0);
    d.max_range = l.GetDouble("max_range", d.max_range, 0.0, 1e3);
    d.brute_force_below =
        l.GetInt("brute_force_below", d.brute_force_below, 0, 1000000);
  }
  if (map.Has("fusion")) {
    const YamlMap f = map.GetMap("fusion");
    f.CheckKeys({"distance", "camera_weight", "keep_unconfirmed_lidar"});
    o->fusion.distance = f.GetDouble("distance", o->fusion.distance, 0.0, 10.0);
    o->fusion.camera_weight = f.GetDouble("camera_weight", o->fusion.camera_weight, 0.0, 1.0);
    o->fusion.keep_unconfirmed_lidar =
        f.GetBool("keep_unconfirmed_lidar", o->fusion.keep_unconfirmed_lidar);
  }
  if (map.Has("tracker")) {
    const YamlMap k = map.GetMap("tracker");
    k.CheckKeys({"process_noise", "measurement_noise", "initial_velocity_std",
                 "gate", "max_distance", "confirm_hits", "max_coast_time",
                 "tentative_coast_time"});
    t.process_noise = k.GetDouble("process_noise", t.process_noise, 0.0, 100.0);
    t.measurement_noise = k.GetDouble("measurement_noise", t.measurement_noise, 1e-4, 10.0);
    t.initial_velocity_std =
        k.GetDouble("initial_velocity_std", t.initial_velocity_std, 0.0, 100.0);
    t.gate = k.GetDouble("gate", t.gate, 1e-3, 1e6);
    t.max_distance = k.GetDouble("max_distance", t.max_distance, 1e-3, 100.0);
    t.confirm_hits = k.GetInt("confirm_hits", t.confirm_hits, 1, 1000);
    t.max_coast_time = k.GetDouble("max_coast_time", t.max_coast_time, 0.0, 100.0);
    t.tentative_coast_time =
        k.GetDouble("tentative_coast_time", t.tentative_coast_time, 0.0, 100.0);
  }
}

[[noreturn]] void FailAt(const Scenario& s, const std::string& key,
                         const std::string& what) {
  throw InputError(s.source + ": key '" + key + "': " + what);
}

std::string Format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// people: {replay: {...}}: every person of the recording window as a
// replayed PersonSpec, in ascending id.
void ParseReplay(const YamlMap& map, Scenario* s) {
  map.CheckKeys({"dataset", "recording", "start_s", "duration_s", "offset",
                 "radius", "height"});
  ReplaySource r;
  r.dataset = map.GetEnum("dataset", ReplayDatasets());
  const std::vector<std::string> recordings = ReplayRecordings(r.dataset);
  r.recording = map.GetEnum("recording", recordings, recordings.front());
  r.file = ReplayRecordingPath(r.dataset, r.recording);
  Recording recording;
  try {
    recording = LoadRecording(r.file);
  } catch (const InputError& e) {
    map.Fail("dataset", std::string("cannot read its recording: ") + e.what());
  }
  r.recording_length = recording.length;
  const double length = recording.length;
  const std::string span =
      "the recording " + r.recording + " is " + Format(length) + " s long";
  r.start_s = map.GetDouble("start_s", 0.0, -kInf, kInf);
  if (r.start_s < 0.0 || r.start_s >= length) {
    map.Fail("start_s", "expected a number in [0, " + Format(length) + ") (" +
                            span + "), got " + Format(r.start_s));
  }
  r.duration_s = map.GetDouble("duration_s", length - r.start_s, -kInf, kInf);
  if (!(r.duration_s > 0.0) || r.start_s + r.duration_s > length + 1e-9) {
    map.Fail("duration_s",
             "expected a number in (0, " + Format(length - r.start_s) +
                 "]: the window [start_s, start_s + duration_s] must lie "
                 "within the recording (" +
                 span + "), got " + Format(r.duration_s));
  }
  if (map.Has("offset")) r.offset = GetPoint(map, "offset");
  const double radius = map.GetDouble("radius", 0.3, 0.05, 2.0);
  const double height = map.GetDouble("height", 1.75, 0.1, 3.0);
  for (const RecordedPerson& person : recording.people) {
    if (!ReplayTrack::Overlaps(person, r.start_s, r.duration_s)) continue;
    PersonSpec p;
    p.id = person.id;
    p.radius = radius;
    p.height = height;
    p.react_to_robot = 0;
    p.desired_speed = 0.0;
    p.replay = std::make_shared<const ReplayTrack>(person, r.start_s,
                                                   r.duration_s, r.offset);
    Eigen::Vector2d velocity;
    bool active = false;
    p.replay->StateAt(p.replay->appear(), &p.start, &velocity, &active);
    p.replay->ExtendBounds(&r.extent);
    s->people.push_back(std::move(p));
  }
  // The world is the recorded place, not only where the window's people
  // walk: a window whose people keep to one side still has the robot's
  // start and goal in it (they were chosen inside the recording's extent).
  Bounds place = r.extent;
  for (const RecordedPerson& person : recording.people) {
    for (const Eigen::Vector2d& q : person.positions) {
      place.Extend(q + r.offset);
    }
  }
  s->world.ExtendBounds(place);
  s->replay = std::move(r);
}

}  // namespace

uint64_t DeriveSeed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void ValidateScenario(const Scenario& s) {
  const World& world = s.world;
  std::set<int> ids;
  for (size_t i = 0; i < s.people.size(); ++i) {
    const PersonSpec& p = s.people[i];
    const std::string key = "people[" + std::to_string(i) + "]";
    if (!ids.insert(p.id).second) {
      FailAt(s, key + ".id", "duplicate person id " + std::to_string(p.id));
    }
    if (p.replay != nullptr) {
      // A recorded person neither sees walls nor keeps clear of others (real
      // people walk closer than two radii); only the robot must start clear
      // of the people present at t = 0.
      const double d = (p.start - s.robot_start.position()).norm();
      if (p.replay->ActiveAt(0.0) && d < p.radius + s.robot.radius) {
        FailAt(s, "robot.start",
               "overlaps recorded person " + std::to_string(p.id) +
                   " at t = 0 (at [" + Format(p.start.x()) + ", " +
                   Format(p.start.y()) + "], " + Format(d) +
                   " m from the robot, less than the radii's sum " +
                   Format(p.radius + s.robot.radius) + " m)");
      }
      continue;
    }
    const double d = world.Distance(p.start);
    if (d < p.radius) {
      FailAt(s, key + ".start",
             "person inside an obstacle: [" + Format(p.start.x()) + ", " +
                 Format(p.start.y()) + "] is " + Format(d) +
                 " m from the nearest obstacle, less than the radius " +
                 Format(p.radius) + " m");
    }
    for (size_t k = 0; k < p.waypoints.size(); ++k) {
      const double dw = world.Distance(p.waypoints[k]);
      if (dw < p.radius) {
        FailAt(s, key + ".waypoints",
               "waypoint " + std::to_string(k) + " [" + Format(p.waypoints[k].x()) +
                   ", " + Format(p.waypoints[k].y()) + "] is inside an obstacle (" +
                   Format(dw) + " m from it, radius " + Format(p.radius) + " m)");
      }
    }
    for (size_t j = 0; j < i; ++j) {
      const PersonSpec& q = s.people[j];
      if (q.replay == nullptr &&
          (p.start - q.start).norm() < p.radius + q.radius) {
        FailAt(s, key + ".start",
               "overlaps person " + std::to_string(q.id) + " at the start");
      }
    }
    if ((p.start - s.robot_start.position()).norm() < p.radius + s.robot.radius) {
      FailAt(s, key + ".start", "overlaps the robot at the start");
    }
  }
  if (world.Distance(s.robot_start.position()) < s.robot.radius) {
    FailAt(s, "robot.start", "robot inside an obstacle");
  }
  if (s.goal.has_value() && world.Distance(*s.goal) < s.robot.radius) {
    FailAt(s, "robot.goal", "goal inside an obstacle");
  }
  if (s.camera.enabled && s.camera.pose[2] >= world.wall_height()) {
    FailAt(s, "camera.pose",
           "the camera must be below the walls' height (" +
               Format(world.wall_height()) + " m): the depth renderer assumes it");
  }
  const bool needs_camera =
      s.perception.mode == PerceptionOptions::Mode::kSimulated &&
      s.perception.detector != PerceptionOptions::Detector::kLidar;
  const bool needs_lidar =
      s.perception.mode == PerceptionOptions::Mode::kSimulated &&
      s.perception.detector != PerceptionOptions::Detector::kCamera;
  if (needs_camera && !s.camera.enabled) {
    FailAt(s, "perception.detector", "uses the camera, which is disabled");
  }
  if (needs_lidar && !s.lidar.enabled) {
    FailAt(s, "perception.detector", "uses the LiDAR, which is disabled");
  }
}

Scenario ParseScenario(const YAML::Node& root, const std::string& source,
                       const std::string& base_dir) {
  const YamlMap map(root, source);
  map.CheckKeys({"simulation", "world", "world_file", "robot", "social_force",
                 "people_model", "orca", "robot_visible_to_people", "people",
                 "crowd", "lidar", "camera", "perception"});
  Scenario s;
  s.source = source;
  if (map.Has("simulation")) ParseSimulation(map.GetMap("simulation"), &s.simulation);
  if (map.Has("world") && map.Has("world_file")) {
    map.Fail("world_file", "give either 'world' or 'world_file', not both");
  }
  if (map.Has("world")) s.world = ParseWorld(map.GetMap("world"), base_dir);
  if (map.Has("world_file")) {
    s.world = LoadWorld(ResolvePath(base_dir, map.GetString("world_file")));
  }
  if (map.Has("robot")) ParseRobot(map.GetMap("robot"), &s);
  s.robot.dt = s.simulation.dt;
  if (map.Has("people_model")) {
    s.people_model = map.GetEnum("people_model", {"social_force", "orca"}) == "orca"
                         ? PeopleModel::kOrca
                         : PeopleModel::kSocialForce;
  }
  if (map.Has("social_force")) ParseSocialForce(map.GetMap("social_force"), &s.social_force);
  if (map.Has("orca")) ParseOrca(map.GetMap("orca"), &s.orca);
  // The default for people without their own react_to_robot, in every
  // people model; social_force.react_to_robot is the older name of it.
  if (map.Has("robot_visible_to_people")) {
    const bool visible = map.GetBool("robot_visible_to_people");
    if (map.Has("social_force") && map.GetMap("social_force").Has("react_to_robot") &&
        s.social_force.react_to_robot != visible) {
      map.Fail("robot_visible_to_people",
               "disagrees with social_force.react_to_robot, its other name; give one");
    }
    s.social_force.react_to_robot = visible;
  }
  if (map.Has("people") && map.node()["people"].IsMap()) {
    // people: {replay: {...}} instead of the list.
    const YamlMap people = map.GetMap("people");
    people.CheckKeys({"replay"});
    ParseReplay(people.GetMap("replay"), &s);
    const bool duration_given =
        map.Has("simulation") && map.GetMap("simulation").Has("duration");
    if (!duration_given) s.simulation.duration = s.replay->duration_s;
  } else if (map.Has("people")) {
    const std::vector<YamlMap> people = map.GetMapSequence("people");
    for (size_t i = 0; i < people.size(); ++i) {
      if (people[i].Has("replay")) {
        people[i].Fail("replay",
                       "a replay is not a person of the list: give either a "
                       "list of people or people: {replay: {...}}, not both");
      }
      s.people.push_back(ParsePerson(people[i], static_cast<int>(i)));
    }
  }
  if (map.Has("crowd") && s.replay.has_value()) {
    map.Fail("crowd",
             "cannot be combined with people.replay (a replay's people are "
             "the recording's only)");
  }
  if (map.Has("crowd")) {
    ParseCrowd(map.GetMap("crowd"), s.world, s.simulation.population_seed,
               s.robot_start.position(), s.robot.radius, &s.people);
  }
  if (map.Has("lidar")) ParseLidar(map.GetMap("lidar"), &s.lidar);
  if (map.Has("camera")) ParseCamera(map.GetMap("camera"), &s.camera);
  if (map.Has("perception")) ParsePerception(map.GetMap("perception"), &s.perception);
  ValidateScenario(s);
  return s;
}

PeopleOptions PeopleOptionsOf(const Scenario& scenario) {
  PeopleOptions options;
  options.model = scenario.people_model;
  options.social_force = scenario.social_force;
  options.orca = scenario.orca;
  return options;
}

Scenario LoadScenario(const std::string& path) {
  return ParseScenario(LoadYamlFile(path), path, DirectoryOf(path));
}

}  // namespace sim
}  // namespace mpteb
