#include "experiments/episode.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "planners/planner_factory.h"
#include "predictors/predictor_factory.h"
#include "sim/recording.h"
#include "sim/scenario.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

std::string Fixture(const std::string& name) {
  return std::string(MPTEB_SOURCE_DIR) + "/tests/experiments/fixtures/" + name;
}

EpisodeOptions Options(const std::string& scenario, const std::string& planner,
                       uint64_t seed = 1) {
  EpisodeOptions o;
  o.scenario_file = Fixture(scenario);
  o.planner = planner;
  o.seed = seed;
  return o;
}

std::string ErrorOf(const EpisodeOptions& options) {
  try {
    RunEpisode(options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Episode, DwaReachesTheGoalInAnEmptyWorld) {
  const EpisodeResult r = RunEpisode(Options("empty_world.yaml", "dwa"));
  EXPECT_EQ(r.Metric("success"), 1.0);
  EXPECT_EQ(r.Metric("collisions"), 0.0);
  EXPECT_EQ(r.Metric("timeout"), 0.0);
  // 4 m minus the 0.2 m goal tolerance, nearly straight.
  EXPECT_NEAR(r.Metric("path_length_m"), 3.8, 0.1);
  EXPECT_LT(r.Metric("total_time_s"), 15.0);
  EXPECT_TRUE(std::isnan(r.Metric("min_hr_center_m")));
  EXPECT_EQ(r.Metric("num_people"), 0.0);
  EXPECT_EQ(r.Metric("cycles"), static_cast<double>(r.cycles.size()));
  EXPECT_EQ(r.Metric("cycles_infeasible") + r.Metric("cycles_failed"), 0.0);
  EXPECT_EQ(r.planner, "dwa");
  EXPECT_EQ(r.scenario, "empty_world");
}

// A robot the simulator holds still (max_v and max_omega 0) freezes: with
// nobody near it for the whole episode; not with a person standing beside
// it.  A robot driven backwards reverses.
TEST(Episode, FreezingAndReversingAreTimed) {
  EpisodeOptions still = Options("empty_world.yaml", "teb");
  still.scenario_overrides =
      YAML::Load("robot: {max_v: 0, max_omega: 0}\nsimulation: {duration: 3}");
  still.params = YAML::Load("max_vel_x: 0.01\nmax_vel_theta: 0.01");
  const EpisodeResult frozen = RunEpisode(still);
  EXPECT_GT(frozen.Metric("freezing_s"), 2.5);
  EXPECT_EQ(frozen.Metric("time_reversing_s"), 0.0);
  still.scenario_overrides["people"] = YAML::Load("[{start: [0, 1.2]}]");
  EXPECT_EQ(RunEpisode(still).Metric("freezing_s"), 0.0);

  // The goal behind the robot and a planner that may reverse (and does not
  // start its band with a turn on the spot).
  EpisodeOptions back = Options("empty_world.yaml", "teb");
  back.scenario_overrides = YAML::Load(
      "robot: {start: [0, 0, 0], goal: [-1.0, 0], min_v: -0.3}\n"
      "simulation: {duration: 8}");
  back.params = YAML::Load(
      "max_vel_x_backwards: 0.3\nweight_kinematics_forward_drive: 0\n"
      "init_turn_on_the_spot: false");
  const EpisodeResult reversed = RunEpisode(back);
  EXPECT_GT(reversed.Metric("time_reversing_s"), 1.0);
  EXPECT_EQ(reversed.Metric("freezing_s"), 0.0);
}

// The outcome line says what happened and when: reached, timed out (with
// the distance left), or a collision first.
TEST(Episode, OutcomeSaysReachedTimedOutOrCollidedAndWhen) {
  const EpisodeResult reached = RunEpisode(Options("empty_world.yaml", "dwa"));
  char expected[64];
  std::snprintf(expected, sizeof(expected), "reached the goal at %.2f s",
                reached.Metric("total_time_s"));
  EXPECT_EQ(reached.outcome, expected);

  EpisodeOptions still = Options("empty_world.yaml", "teb");
  still.scenario_overrides =
      YAML::Load("robot: {max_v: 0, max_omega: 0}\nsimulation: {duration: 3}");
  still.params = YAML::Load("max_vel_x: 0.01\nmax_vel_theta: 0.01");
  EXPECT_THAT(RunEpisode(still).outcome,
              ::testing::MatchesRegex("timed out at 3\\.[0-9]+ s, 4\\.00 m "
                                      "from the goal"));

  // A person walking into the robot standing still.
  still.scenario_overrides["people"] =
      YAML::Load("[{start: [1.5, 0], waypoints: [[-1.5, 0]]}]");
  still.scenario_overrides["social_force"] =
      YAML::Load("{react_to_robot: false}");
  EXPECT_THAT(RunEpisode(still).outcome, ::testing::StartsWith("collided at "));
}

// The progress callback sees every cycle, in time order, with the
// episode's time limit.
TEST(Episode, ProgressIsCalledAfterEveryCycle) {
  EpisodeOptions o = Options("empty_world.yaml", "dwa");
  std::vector<double> times;
  double limit = 0.0;
  o.progress = [&](double t, double duration) {
    times.push_back(t);
    limit = duration;
  };
  const EpisodeResult r = RunEpisode(o);
  ASSERT_EQ(times.size(), r.cycles.size());
  EXPECT_EQ(limit, 20.0);  // the fixture's simulation.duration
  for (size_t i = 0; i < times.size(); ++i) {
    EXPECT_NEAR(times[i], r.cycles[i].t + 0.1, 1e-9) << i;
  }
}

// No planner stops, turns on the spot or reverses before the goal without
// saying why (cycles.csv's reason): with a person coming head-on, and with
// the goal behind the robot.
TEST(Episode, EveryStopAndReverseHasAReason) {
  for (const char* planner : {"dwa", "teb", "hteb", "mpteb", "orca", "sf"}) {
    EpisodeOptions oncoming = Options("oncoming.yaml", planner);
    EpisodeOptions back = Options("empty_world.yaml", planner);
    back.scenario_overrides = YAML::Load(
        "robot: {start: [0, 0, 0], goal: [-1.0, 0], min_v: -0.3}\n"
        "simulation: {duration: 6}");
    back.params = YAML::Load("max_vel_x_backwards: 0.3");
    int held = 0;
    for (const EpisodeOptions& options : {oncoming, back}) {
      const EpisodeResult r = RunEpisode(options);
      for (const CycleRecord& c : r.cycles) {
        if (c.status != PlanStatus::kOk || c.cmd_v > 0.01) continue;
        ++held;
        EXPECT_FALSE(c.reason.empty())
            << planner << " " << r.scenario << " t " << c.t << " v " << c.cmd_v
            << " omega " << c.cmd_omega;
      }
    }
    // The goal behind makes every planner turn or back up at least once.
    EXPECT_GT(held, 0) << planner;
  }
}

TEST(Episode, TebPassesAnOncomingPerson) {
  const EpisodeResult r = RunEpisode(Options("oncoming.yaml", "teb"));
  EXPECT_EQ(r.Metric("success"), 1.0);
  EXPECT_EQ(r.Metric("collisions"), 0.0);
  EXPECT_GT(r.Metric("min_hr_surface_m"), 0.2);
  EXPECT_NEAR(r.Metric("min_hr_surface_m"),
              r.Metric("min_hr_center_m") - r.Metric("robot_radius_m") -
                  r.Metric("person_radius_m"),
              1e-9);
  EXPECT_GT(r.Metric("mean_planning_ms"), 0.0);
  EXPECT_GE(r.Metric("max_planning_ms"), r.Metric("mean_planning_ms"));
}

// Every command of every cycle is finite and within the planner's limits.
void ExpectCommandsWithinLimits(const EpisodeResult& r) {
  ASSERT_FALSE(r.cycles.empty());
  for (const CycleRecord& c : r.cycles) {
    ASSERT_TRUE(std::isfinite(c.cmd_v) && std::isfinite(c.cmd_omega))
        << r.planner << " t " << c.t;
    EXPECT_LE(c.cmd_v, r.max_vel_x + 1e-9) << r.planner << " t " << c.t;
    EXPECT_GE(c.cmd_v, -r.max_vel_x_backwards - 1e-9)
        << r.planner << " t " << c.t;
    EXPECT_LE(std::abs(c.cmd_omega), r.max_vel_theta + 1e-9)
        << r.planner << " t " << c.t;
    if (c.status != PlanStatus::kOk) {
      EXPECT_EQ(c.cmd_v, 0.0);
      EXPECT_EQ(c.cmd_omega, 0.0);
    }
  }
}

TEST(Episode, EveryPlannersCommandsStayWithinTheLimitsInACrowd) {
  for (const std::string& planner : PlannerNames()) {
    for (uint64_t seed : {1, 2}) {
      SCOPED_TRACE(planner + " seed " + std::to_string(seed));
      const EpisodeResult r = RunEpisode(Options("crowd.yaml", planner, seed));
      EXPECT_EQ(r.Metric("num_people"), 4.0);
      ExpectCommandsWithinLimits(r);
    }
  }
}

TEST(Episode, SimulatedPerceptionAndOracleRun) {
  EpisodeOptions o = Options("crowd.yaml", "dwa", 3);
  o.perception = "sim";
  o.predictor = "oracle";
  const EpisodeResult r = RunEpisode(o);
  ExpectCommandsWithinLimits(r);
  EXPECT_GT(r.Metric("cycles"), 30.0);
}

std::vector<std::pair<std::string, double>> NonTiming(const EpisodeResult& r) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& m : r.metrics) {
    if (!IsTimingMetric(m.first)) out.push_back(m);
  }
  return out;
}

TEST(Episode, SameSeedSameMetrics) {
  for (const std::string planner : {"dwa", "teb"}) {
    const EpisodeResult a = RunEpisode(Options("crowd.yaml", planner, 5));
    const EpisodeResult b = RunEpisode(Options("crowd.yaml", planner, 5));
    const auto ma = NonTiming(a), mb = NonTiming(b);
    ASSERT_EQ(ma.size(), mb.size());
    for (size_t i = 0; i < ma.size(); ++i) {
      EXPECT_EQ(ma[i].first, mb[i].first);
      // NaN == NaN for this purpose.
      if (std::isnan(ma[i].second) && std::isnan(mb[i].second)) continue;
      EXPECT_EQ(ma[i].second, mb[i].second) << planner << " " << ma[i].first;
    }
    EXPECT_TRUE(IsTimingMetric("mean_planning_ms"));
    EXPECT_FALSE(IsTimingMetric("path_length_m"));
  }
}

TEST(Episode, DifferentSeedsDiffer) {
  const EpisodeResult a = RunEpisode(Options("crowd.yaml", "dwa", 1));
  const EpisodeResult b = RunEpisode(Options("crowd.yaml", "dwa", 2));
  // A different random crowd: the closest approach is not the same.
  EXPECT_NE(a.Metric("mean_hr_center_m"), b.Metric("mean_hr_center_m"));
}

TEST(Episode, WritesMetricsTrajectoryAndPicture) {
  EpisodeOptions o = Options("oncoming.yaml", "dwa");
  o.out_dir = ::testing::TempDir() + "/episode_test_out";
  o.render = true;
  o.write_video = true;
  const EpisodeResult r = RunEpisode(o);
  std::ifstream json(o.out_dir + "/metrics.json");
  ASSERT_TRUE(json.good());
  std::stringstream text;
  text << json.rdbuf();
  for (const auto& [name, value] : r.metrics) {
    EXPECT_THAT(text.str(), HasSubstr("\"" + name + "\": ")) << name;
  }
  EXPECT_THAT(text.str(), HasSubstr("\"planner\": \"dwa\""));
  std::ifstream csv(o.out_dir + "/trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,x,y,theta,v,omega,p1_x,p1_y");
  std::ifstream png(o.out_dir + "/episode.png", std::ios::binary);
  char magic[4] = {0};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  // One frame per cycle.
  EXPECT_GT(std::filesystem::file_size(o.out_dir + "/episode.mp4"),
            static_cast<uintmax_t>(r.cycles.size()) * 100);
}

// The head-on check in the closed loop: MP-TEB passes the oncoming
// person on the priority side (the person on the robot's left, right-hand
// traffic) and keeps more distance than TEB without the social edges, on
// the same seeds, with people who do not yield (so that the robot has to).
// Over three seeds: one episode's closest approach moves by 0.1-0.3 m
// with small changes of the weights (seed 1: 0.80 m with the defaults
// before 2026-12-22, 0.71 m with those of 2026-12-22).
TEST(Episode, ClosedLoopHeadOnKeepsMoreDistance) {
  auto run = [](const std::string& planner, uint64_t seed) {
    EpisodeOptions o = Options("oncoming.yaml", planner, seed);
    o.scenario_overrides =
        YAML::Load("{social_force: {react_to_robot: false}}");
    o.out_dir = ::testing::TempDir() + "/episode_test_head_on_" + planner +
                "_" + std::to_string(seed);
    return RunEpisode(o);
  };
  double teb_sum = 0.0;
  double mpteb_sum = 0.0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const EpisodeResult teb = run("teb", seed);
    const EpisodeResult mpteb = run("mpteb", seed);
    teb_sum += teb.Metric("min_hr_center_m");
    mpteb_sum += mpteb.Metric("min_hr_center_m");
    EXPECT_EQ(mpteb.Metric("collisions"), 0.0) << "seed " << seed;

    // The person's lateral offset in the robot's frame at the closest
    // approach, from trajectory.csv (t,x,y,theta,v,omega,p1_x,p1_y).
    std::ifstream csv(::testing::TempDir() + "/episode_test_head_on_mpteb_" +
                      std::to_string(seed) + "/trajectory.csv");
    std::string line;
    std::getline(csv, line);
    double closest = 1e9;
    double lateral = 0.0;
    while (std::getline(csv, line)) {
      std::vector<double> v;
      std::stringstream fields(line);
      for (std::string f; std::getline(fields, f, ',');)
        v.push_back(std::stod(f));
      ASSERT_EQ(v.size(), 8u) << line;
      const double dx = v[6] - v[1];
      const double dy = v[7] - v[2];
      if (std::hypot(dx, dy) < closest) {
        closest = std::hypot(dx, dy);
        lateral = std::cos(v[3]) * dy - std::sin(v[3]) * dx;
      }
    }
    EXPECT_NEAR(closest, mpteb.Metric("min_hr_center_m"), 1e-6);
    EXPECT_GT(lateral, 0.0)
        << "seed " << seed << ": the person passed on the robot's right";
  }
  // Measured 0.64 m (teb) and 0.90 m (mpteb) on average; every run times
  // out at the fixture's 16 s.
  EXPECT_GT(mpteb_sum / 3.0, teb_sum / 3.0 + 0.1);
}

// cycles.csv has one row per planner call, matching EpisodeResult::cycles;
// bands.csv (on request) every cycle's band and predictions.
TEST(Episode, WritesCyclesAndBands) {
  EpisodeOptions o = Options("oncoming.yaml", "teb");
  o.out_dir = ::testing::TempDir() + "/episode_test_cycles";
  o.write_bands = true;
  const EpisodeResult r = RunEpisode(o);
  ASSERT_FALSE(r.cycles.empty());
  std::ifstream cycles(o.out_dir + "/cycles.csv");
  std::string line;
  std::getline(cycles, line);
  EXPECT_EQ(line,
            "t,x,y,theta,v,omega,status,cmd_v,cmd_omega,planning_ms,"
            "prediction_ms,num_people,reason");
  std::vector<std::string> rows;
  while (std::getline(cycles, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), r.cycles.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_THAT(rows[i], HasSubstr(std::string(",") +
                                   ToString(r.cycles[i].status) + ","))
        << i;
    EXPECT_THAT(rows[i], HasSubstr("\"" + r.cycles[i].reason + "\"")) << i;
  }

  std::ifstream bands(o.out_dir + "/bands.csv");
  std::getline(bands, line);
  EXPECT_EQ(line, "cycle_t,kind,id,sample,t,x,y,theta,v,omega");
  int band_rows = 0;
  int person_rows = 0;
  std::set<std::string> cycle_times;
  while (std::getline(bands, line)) {
    const size_t comma = line.find(',');
    cycle_times.insert(line.substr(0, comma));
    if (line.compare(comma + 1, 5, "band,") == 0) ++band_rows;
    if (line.compare(comma + 1, 7, "person,") == 0) ++person_rows;
  }
  EXPECT_GT(band_rows, static_cast<int>(r.cycles.size()));
  EXPECT_GT(person_rows, 0);  // the oncoming person is seen
  EXPECT_GT(cycle_times.size(), r.cycles.size() / 2);
  // Off by default.
  EpisodeOptions plain = Options("oncoming.yaml", "teb");
  plain.out_dir = ::testing::TempDir() + "/episode_test_no_bands";
  RunEpisode(plain);
  EXPECT_FALSE(std::ifstream(plain.out_dir + "/bands.csv").good());
  EXPECT_TRUE(std::ifstream(plain.out_dir + "/cycles.csv").good());
}

// Each cycle keeps the optimiser's per-edge-type breakdown of its band: the
// terms MP-TEB's config lists are in it, a term switched off is not, and
// dwa (no optimiser) has none.
TEST(Episode, CyclesHoldTheBandsEdgesPerType) {
  // The edges of `type` summed over the cycles; every cycle's costs are of
  // the types it counts.
  const auto edges_of = [](const EpisodeResult& r, const std::string& type) {
    int edges = 0;
    for (const CycleRecord& c : r.cycles) {
      EXPECT_EQ(c.edges_per_type.size(), c.cost_per_edge_type.size());
      for (const auto& [name, count] : c.edges_per_type) {
        EXPECT_EQ(c.cost_per_edge_type.count(name), 1u) << name;
        EXPECT_GT(count, 0) << name;
      }
      const auto it = c.edges_per_type.find(type);
      if (it != c.edges_per_type.end()) edges += it->second;
    }
    return edges;
  };
  EpisodeOptions on = Options("oncoming.yaml", "mpteb");
  const EpisodeResult with = RunEpisode(on);
  EXPECT_GT(edges_of(with, "predicted_human"), 0);
  EXPECT_GT(edges_of(with, "velocity"), 0);
  EXPECT_EQ(edges_of(with, "personal_space"), 0);  // not in mpteb.terms
  EpisodeOptions off = on;
  off.params = YAML::Load("mpteb: {predicted_human: {enabled: false}}");
  const EpisodeResult without = RunEpisode(off);
  EXPECT_EQ(edges_of(without, "predicted_human"), 0);
  EXPECT_GT(edges_of(without, "velocity"), 0);
  const EpisodeResult dwa = RunEpisode(Options("oncoming.yaml", "dwa"));
  ASSERT_FALSE(dwa.cycles.empty());
  for (const CycleRecord& c : dwa.cycles) EXPECT_TRUE(c.edges_per_type.empty());
}

std::string ReplayScenario() {
  return std::string(MPTEB_SOURCE_DIR) +
         "/experiments/scenarios/replay/zara1_120.yaml";
}

// Splits a CSV line (no quoting) into its fields, empty ones kept.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// A few seconds of a recorded crowd with teb and ground truth: it runs, the
// metrics are finite, and absent people leave empty trajectory fields.
TEST(Episode, TebRunsAReplayedCrowd) {
  EpisodeOptions o;
  o.scenario_file = ReplayScenario();
  o.planner = "teb";
  o.seed = 101;
  o.scenario_overrides = YAML::Load("{simulation: {duration: 4}}");
  o.out_dir = ::testing::TempDir() + "/episode_test_replay";
  const EpisodeResult r = RunEpisode(o);
  EXPECT_NEAR(r.Metric("duration_s"), 4.0, 1e-9);
  EXPECT_GT(r.Metric("path_length_m"), 0.5);
  for (const auto& [name, value] : r.metrics) {
    EXPECT_TRUE(std::isfinite(value)) << name;
  }
  // zara1 from 120 s: 3 people at the start, more come within 4 s; the
  // scenario's slots hold the window's 25.
  const sim::Scenario scenario = sim::LoadScenario(ReplayScenario());
  ASSERT_EQ(scenario.people.size(), 25u);
  int present = 0;
  int present_at_start = 0;
  for (const sim::PersonSpec& p : scenario.people) {
    present += p.replay->appear() <= 4.0 + 1e-9;
    present_at_start += p.replay->ActiveAt(0.0);
  }
  EXPECT_EQ(present_at_start, 3);
  EXPECT_GT(present, present_at_start);
  EXPECT_EQ(r.Metric("num_people"), present);
  EXPECT_GT(r.Metric("min_hr_center_m"), 0.0);
  std::ifstream csv(o.out_dir + "/trajectory.csv");
  std::string header, first;
  ASSERT_TRUE(std::getline(csv, header));
  ASSERT_TRUE(std::getline(csv, first));
  const std::vector<std::string> names = Fields(header);
  const std::vector<std::string> row = Fields(first);
  ASSERT_EQ(names.size(), 6 + 2 * scenario.people.size());
  ASSERT_EQ(row.size(), names.size());
  for (size_t i = 0; i < scenario.people.size(); ++i) {
    const sim::PersonSpec& p = scenario.people[i];
    EXPECT_EQ(names[6 + 2 * i], "p" + std::to_string(p.id) + "_x");
    EXPECT_EQ(row[6 + 2 * i].empty(), !p.replay->ActiveAt(0.0)) << p.id;
    EXPECT_EQ(row[7 + 2 * i].empty(), !p.replay->ActiveAt(0.0)) << p.id;
  }
}

// The oracle rebuilds the crowd every cycle: a replayed person's predicted
// future is its recording.
TEST(Episode, TheOraclesFutureOfAReplayedPersonIsTheRecording) {
  EpisodeOptions o;
  o.scenario_file = ReplayScenario();
  o.planner = "teb";
  o.seed = 101;
  o.predictor = "oracle";
  o.num_samples = 1;
  o.scenario_overrides = YAML::Load("{simulation: {duration: 3}}");
  o.out_dir = ::testing::TempDir() + "/episode_test_replay_oracle";
  o.write_bands = true;
  RunEpisode(o);
  const sim::Scenario scenario = sim::LoadScenario(ReplayScenario());
  std::map<int, const sim::ReplayTrack*> tracks;
  for (const sim::PersonSpec& p : scenario.people) {
    tracks[p.id] = p.replay.get();
  }
  std::ifstream bands(o.out_dir + "/bands.csv");
  std::string line;
  ASSERT_TRUE(std::getline(bands, line));
  int compared = 0;
  while (std::getline(bands, line)) {
    const std::vector<std::string> f = Fields(line);
    ASSERT_GE(f.size(), 7u);
    if (f[1] != "person") continue;
    const int id = std::stoi(f[2]);
    ASSERT_EQ(tracks.count(id), 1u) << id;
    const double t = std::stod(f[0]) + std::stod(f[4]);
    Eigen::Vector2d expected, velocity;
    bool active = false;
    tracks[id]->StateAt(t, &expected, &velocity, &active);
    if (!active) continue;
    const Eigen::Vector2d predicted(std::stod(f[5]), std::stod(f[6]));
    EXPECT_LT((predicted - expected).norm(), 1e-3)
        << "person " << id << " at " << t << " s";
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

// The limit `key` of `r`'s robot; fails the test when it has none.
RobotLimit LimitOf(const EpisodeResult& r, const std::string& key) {
  for (const RobotLimit& l : r.limits.limits) {
    if (l.key == key) return l;
  }
  ADD_FAILURE() << "no limit " << key;
  return RobotLimit();
}

// With no parameters the planner drives the scenario's robot: its limits
// and radius, all from the robot block, and commands beyond teb's default
// 0.4 m/s.
TEST(Episode, ThePlannerDrivesTheScenariosRobot) {
  for (const std::string planner : {"teb", "dwa"}) {
    SCOPED_TRACE(planner);
    EpisodeOptions o = Options("empty_world.yaml", planner);
    o.scenario_overrides = YAML::Load(
        "{robot: {max_v: 0.7, min_v: -0.1, max_omega: 0.4, "
        "max_acc: 0.8, max_acc_omega: 0.9, radius: 0.25}}");
    const EpisodeResult r = RunEpisode(o);
    EXPECT_EQ(r.Metric("success"), 1.0);
    EXPECT_TRUE(r.limits.disagreements.empty())
        << r.limits.disagreements.front();
    const std::vector<std::pair<std::string, double>> want = {
        {"max_vel_x", 0.7},     {"max_vel_x_backwards", 0.1},
        {"max_vel_theta", 0.4}, {"acc_lim_x", 0.8},
        {"acc_lim_theta", 0.9}, {"footprint_radius", 0.25}};
    ASSERT_EQ(r.limits.limits.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
      EXPECT_EQ(r.limits.limits[i].key, want[i].first);
      EXPECT_DOUBLE_EQ(r.limits.limits[i].value, want[i].second)
          << want[i].first;
      EXPECT_EQ(r.limits.limits[i].from.compare(0, 6, "robot."), 0)
          << want[i].first << ": " << r.limits.limits[i].from;
    }
    EXPECT_EQ(LimitOf(r, "max_vel_x").from, "robot.max_v");
    EXPECT_EQ(LimitOf(r, "max_vel_x_backwards").from, "robot.min_v");
    EXPECT_DOUBLE_EQ(r.max_vel_x, 0.7);
    ExpectCommandsWithinLimits(r);
    double top = 0.0;
    for (const CycleRecord& c : r.cycles) top = std::max(top, c.cmd_v);
    EXPECT_GT(top, 0.5);
    // CheckEpisodeInput (the grid check) gives the planner the same robot.
    EXPECT_EQ(CheckEpisodeInput(o).ToString(), r.limits.ToString());
  }
}

// A limit the parameters set stays theirs (flat, or under
// TebLocalPlannerROS in teb's ROS form), and the episode says where it differs
// from the scenario's robot; so for a robot that cannot reverse.
TEST(Episode, ParametersThatSetALimitKeepItAndSayWhereItDisagrees) {
  EpisodeOptions o = Options("empty_world.yaml", "teb");
  o.params = YAML::Load(
      "{max_vel_x: 0.4, acc_lim_theta: 0.5, "
      "footprint_model: {type: circular, radius: 0.3}}");
  o.params_source = "slow.yaml";
  const EpisodeResult r = RunEpisode(o);
  EXPECT_DOUBLE_EQ(LimitOf(r, "max_vel_x").value, 0.4);
  EXPECT_EQ(LimitOf(r, "max_vel_x").from, "params");
  EXPECT_EQ(LimitOf(r, "acc_lim_theta").from, "params");
  EXPECT_DOUBLE_EQ(LimitOf(r, "footprint_radius").value, 0.3);
  EXPECT_EQ(LimitOf(r, "max_vel_theta").from, "robot.max_omega");
  // empty_world's robot: the defaults (1 m/s, 0.5 rad/s^2, r 0.2 m, no
  // reversing); acc_lim_theta agrees.
  EXPECT_EQ(LimitOf(r, "max_vel_x_backwards").from, "default");
  ASSERT_EQ(r.limits.disagreements.size(), 3u)
      << ::testing::PrintToString(r.limits.disagreements);
  EXPECT_THAT(r.limits.disagreements[0],
              HasSubstr("empty_world.yaml: robot.max_v is 1 m/s, slow.yaml "
                        "sets max_vel_x 0.4: the planner plans with 0.4"));
  EXPECT_THAT(r.limits.disagreements[1],
              HasSubstr("robot.min_v is 0 m/s (the robot does not reverse)"));
  EXPECT_THAT(r.limits.disagreements[2],
              HasSubstr("robot.radius is 0.2 m, slow.yaml sets a "
                        "footprint_model of circumscribed radius 0.3 m"));
  for (const CycleRecord& c : r.cycles) EXPECT_LE(c.cmd_v, 0.4 + 1e-9);
  // teb's ROS form: the keys under TebLocalPlannerROS.
  o.params = YAML::Load("{TebLocalPlannerROS: {max_vel_x: 0.3}}");
  const EpisodeResult ros = RunEpisode(o);
  EXPECT_DOUBLE_EQ(LimitOf(ros, "max_vel_x").value, 0.3);
  EXPECT_EQ(LimitOf(ros, "max_vel_x").from, "params");
  EXPECT_EQ(LimitOf(ros, "footprint_radius").from, "robot.radius");
  EXPECT_DOUBLE_EQ(LimitOf(ros, "footprint_radius").value, 0.2);
}

TEST(Episode, AScenarioLimitNoPlannerCanTakeIsAnInputError) {
  EpisodeOptions o = Options("empty_world.yaml", "teb");
  o.scenario_overrides = YAML::Load("{robot: {max_v: 0}}");
  EXPECT_THAT(ErrorOf(o),
              HasSubstr("empty_world.yaml: key 'robot.max_v': 0 m/s cannot be "
                        "the planner's max_vel_x (range [0.001, 100]); set "
                        "max_vel_x in the parameters"));
  // Which the parameters may do.
  o.params = YAML::Load("{max_vel_x: 0.3}");
  EXPECT_EQ(ErrorOf(o), "");
}

// Without a seed the episode runs with the scenario file's
// simulation.seed, and says so.
TEST(Episode, WithoutASeedTheFilesSeed) {
  EpisodeOptions unset = Options("crowd.yaml", "dwa");
  unset.seed.reset();
  const EpisodeResult a = RunEpisode(unset);
  EXPECT_EQ(a.seed, 1u);  // crowd.yaml's simulation.seed
  const EpisodeResult b = RunEpisode(Options("crowd.yaml", "dwa", 1));
  EXPECT_EQ(NonTiming(a), NonTiming(b));
  const EpisodeResult c = RunEpisode(Options("crowd.yaml", "dwa", 2));
  EXPECT_EQ(c.seed, 2u);
  EXPECT_NE(NonTiming(a), NonTiming(c));
}

// A file without a simulation section (the replays) and no seed: seed 0,
// the parser's default, not an error.
TEST(Episode, WithoutASeedOrASimulationSectionSeedZero) {
  const std::string file =
      ::testing::TempDir() + "/episode_test_no_simulation.yaml";
  {
    std::ofstream out(file);
    out << "world: {walls: [{points: [[-2, -3], [7, -3], [7, 3], [-2, 3]], "
           "closed: true}]}\n"
           "robot: {start: [0, 0, 0], goal: [4, 0]}\n";
  }
  EpisodeOptions o;
  o.scenario_file = file;
  o.planner = "dwa";
  EXPECT_EQ(RunEpisode(o).seed, 0u);
  // A simulation section without a seed.
  o.scenario_overrides = YAML::Load("{simulation: {duration: 1}}");
  EXPECT_EQ(RunEpisode(o).seed, 0u);
}

TEST(Episode, MetricsJsonHoldsTheRobotsLimits) {
  EpisodeOptions o = Options("empty_world.yaml", "teb");
  o.params = YAML::Load("{max_vel_x: 0.4}");
  o.out_dir = ::testing::TempDir() + "/episode_test_limits";
  RunEpisode(o);
  std::ifstream json(o.out_dir + "/metrics.json");
  ASSERT_TRUE(json.good());
  std::stringstream text;
  text << json.rdbuf();
  EXPECT_THAT(text.str(),
              HasSubstr("\"max_vel_x\": {\"value\": 0.4, \"unit\": \"m/s\", "
                        "\"from\": \"params\"}"));
  EXPECT_THAT(text.str(),
              HasSubstr("\"max_vel_theta\": {\"value\": 0.5, \"unit\": "
                        "\"rad/s\", \"from\": \"robot.max_omega\"}"));
  EXPECT_THAT(text.str(),
              HasSubstr("\"robot_limit_disagreements\": [\n    \""));
  EXPECT_THAT(text.str(), HasSubstr("robot.max_v is 1 m/s"));
}

TEST(Episode, BadInputIsAnInputError) {
  EXPECT_THAT(ErrorOf(Options("empty_world.yaml", "nosuch")),
              HasSubstr("unknown planner 'nosuch'"));
  EXPECT_THAT(ErrorOf(Options("missing.yaml", "dwa")),
              HasSubstr("missing.yaml: cannot open file"));
  EpisodeOptions o = Options("empty_world.yaml", "dwa");
  o.predictor = "nosuch";
  EXPECT_THAT(ErrorOf(o), HasSubstr("nosuch: no such predictor model file"));
  o = Options("empty_world.yaml", "dwa");
  o.perception = "lidar";
  EXPECT_THAT(ErrorOf(o), HasSubstr("expected gt or sim"));
  o = Options("empty_world.yaml", "dwa");
  o.params = YAML::Load("{dwa: {vx_sample: 3}}");
  o.params_source = "p.yaml";
  EXPECT_THAT(ErrorOf(o), HasSubstr("p.yaml: key 'dwa.vx_sample'"));
  o = Options("empty_world.yaml", "dwa", 1ull << 40);
  EXPECT_THAT(ErrorOf(o), HasSubstr("out of range"));
  if (!HaveSocialGan()) {
    o = Options("empty_world.yaml", "dwa");
    o.predictor = "sgan";
    EXPECT_THAT(ErrorOf(o), HasSubstr("libtorch"));
  }
}

TEST(EpisodeStepper, ItsCyclesAreRunEpisodes) {
  for (const std::string planner : {"dwa", "teb"}) {
    EpisodeOptions options = Options("crowd.yaml", planner, 3);
    options.keep_trajectory = true;
    const EpisodeResult expected = RunEpisode(options);
    EpisodeStepper stepper(options);
    while (!stepper.Done()) stepper.Cycle();
    const EpisodeResult r = stepper.Result();
    ASSERT_EQ(r.cycles.size(), expected.cycles.size()) << planner;
    const auto ma = NonTiming(r), mb = NonTiming(expected);
    ASSERT_EQ(ma.size(), mb.size());
    for (size_t i = 0; i < ma.size(); ++i) {
      EXPECT_EQ(ma[i].first, mb[i].first);
      if (std::isnan(ma[i].second) && std::isnan(mb[i].second)) continue;
      EXPECT_EQ(ma[i].second, mb[i].second) << planner << " " << ma[i].first;
    }
    // The log as trajectory.csv has it: every step, every person.
    ASSERT_FALSE(r.trajectory.t.empty());
    EXPECT_EQ(r.trajectory.x, expected.trajectory.x);
    EXPECT_EQ(r.trajectory.person_x.size(),
              r.trajectory.t.size() * r.trajectory.person_ids.size());
  }
}

TEST(EpisodeStepper, StepsWithTheCallersCommand) {
  EpisodeStepper stepper(Options("empty_world.yaml", "teb"));
  const PlanRequest& request = stepper.Request();
  EXPECT_EQ(request.start.x, 0.0);
  EXPECT_GE(request.global_plan.size(), 2u);
  // The request is made once per cycle.
  EXPECT_EQ(&stepper.Request(), &request);
  PlanResult command;
  command.status = PlanStatus::kOk;
  command.v = 0.3;
  for (int i = 0; i < 20; ++i) stepper.Step(command);
  const EpisodeResult r = stepper.Result();
  ASSERT_EQ(r.cycles.size(), 20u);
  EXPECT_EQ(r.cycles.back().cmd_v, 0.3);
  // Driven straight ahead along the start's heading.
  EXPECT_GT(stepper.Request().start.x, 0.3);
  EXPECT_EQ(r.Metric("cycles_ok"), 20.0);
  // Without keep_trajectory the log stays in the simulator.
  EXPECT_TRUE(r.trajectory.t.empty());
}

TEST(EpisodeStepper, BadInputIsAnInputErrorBeforeTheFirstCycle) {
  EpisodeOptions options = Options("empty_world.yaml", "teb");
  options.perception = "radar";
  EXPECT_THROW(EpisodeStepper stepper(options), InputError);
}

}  // namespace
}  // namespace mpteb
