// Recorded crowds (sim/recording.h) and their replay in the simulator:
// reading and interpolation on a hand-written recording
// (tests/sim/fixtures/small_recording.txt), the people: {replay: ...}
// scenario key and its errors, a real data set replayed by the simulator,
// and absent people being invisible to everything.

#include "sim/recording.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "sim/metrics.h"
#include "sim/people.h"
#include "sim/render.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/sim/test_util.h"

namespace mpteb {
namespace sim {
namespace {

using ::testing::HasSubstr;

const std::string kFixture =
    std::string(MPTEB_SOURCE_DIR) + "/tests/sim/fixtures/small_recording.txt";

const RecordedPerson& PersonOf(const Recording& r, int id) {
  for (const RecordedPerson& p : r.people) {
    if (p.id == id) return p;
  }
  ADD_FAILURE() << "no person " << id;
  return r.people.front();
}

std::string ParseError(const std::string& text) {
  std::istringstream in(text);
  try {
    ParseRecording(in, "bad.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Points MPTEB_DATA_DIR at a temporary data folder whose zara1 recording is
// the fixture, for the scope's lifetime.
class FixtureDataDir {
 public:
  FixtureDataDir() {
    const char* old = std::getenv("MPTEB_DATA_DIR");
    if (old != nullptr) old_ = old;
    const std::filesystem::path test = dir_.Path("eth_ucy/zara1/test");
    std::filesystem::create_directories(test);
    std::filesystem::copy_file(kFixture, test / "crowds_zara01.txt");
    setenv("MPTEB_DATA_DIR", dir_.Path("").c_str(), 1);
  }
  ~FixtureDataDir() {
    if (old_.has_value()) {
      setenv("MPTEB_DATA_DIR", old_->c_str(), 1);
    } else {
      unsetenv("MPTEB_DATA_DIR");
    }
  }
  const ScopedTempDir& dir() const { return dir_; }

 private:
  ScopedTempDir dir_;
  std::optional<std::string> old_;
};

std::string LoadError(const ScopedTempDir& dir, const std::string& text) {
  const std::string path = dir.Write("replay.yaml", text);
  try {
    LoadScenario(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordingTest, ReadsAndGroupsTheFixtureByPerson) {
  const Recording r = LoadRecording(kFixture);
  EXPECT_EQ(r.first_frame, 0);
  EXPECT_EQ(r.frame_step, 10);  // frames 30, 50 and 70 are empty: still 10
  EXPECT_NEAR(r.length, 3.6, 1e-12);
  ASSERT_EQ(r.people.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r.people[i].id, i + 1);
  const RecordedPerson& one = PersonOf(r, 1);
  ASSERT_EQ(one.times.size(), 4u);
  EXPECT_NEAR(one.times[2], 0.8, 1e-12);
  EXPECT_NEAR(one.times[3], 1.6, 1e-12);  // frame 40; frame 30 is missing
  EXPECT_EQ(one.positions[3], Eigen::Vector2d(1.6, 0.8));
  const RecordedPerson& two = PersonOf(r, 2);
  ASSERT_EQ(two.times.size(), 3u);
  EXPECT_NEAR(two.times.front(), 0.8, 1e-12);
  EXPECT_NEAR(two.times.back(), 2.4, 1e-12);
}

TEST(RecordingTest, InterpolatesLinearlyWithTheSegmentsVelocity) {
  const Recording r = LoadRecording(kFixture);
  const RecordedPerson& one = PersonOf(r, 1);
  Eigen::Vector2d p;
  Eigen::Vector2d v;
  InterpolatePath(one.times, one.positions, 0.2, &p, &v);
  EXPECT_NEAR((p - Eigen::Vector2d(0.2, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
  // Across the missing frame 30: (0.8, 0) -> (1.6, 0.8) over 0.8 s.
  InterpolatePath(one.times, one.positions, 1.2, &p, &v);
  EXPECT_NEAR((p - Eigen::Vector2d(1.2, 0.4)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v - Eigen::Vector2d(1.0, 1.0)).norm(), 0.0, 1e-12);
  // At an annotation: its position, the later segment's velocity.
  InterpolatePath(one.times, one.positions, 0.8, &p, &v);
  EXPECT_NEAR((p - Eigen::Vector2d(0.8, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v - Eigen::Vector2d(1.0, 1.0)).norm(), 0.0, 1e-12);
  // At the last one: the last segment's.
  InterpolatePath(one.times, one.positions, 1.6, &p, &v);
  EXPECT_NEAR((p - Eigen::Vector2d(1.6, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v - Eigen::Vector2d(1.0, 1.0)).norm(), 0.0, 1e-12);
}

TEST(RecordingTest, BadFilesNameTheFileAndLine) {
  EXPECT_THAT(ParseError("0\t1\t2.0\n"), HasSubstr("bad.txt:1: expected 4"));
  EXPECT_THAT(ParseError("0\t1\t2\t3\n10\t1\t2\t3\t4\n"),
              HasSubstr("bad.txt:2: expected 4 numbers"));
  EXPECT_THAT(ParseError("0\t1\t2\t3\n\nten\t1\t2\t3\n"),
              HasSubstr("bad.txt:3:"));
  EXPECT_THAT(ParseError("0\t1.5\t2\t3\n10\t1\t2\t3\n"),
              HasSubstr("bad.txt:1: frame_id and ped_id must be whole"));
  EXPECT_THAT(ParseError("0\t1\t2\t3\n10\t1\t2\t3\n25\t1\t2\t3\n"),
              HasSubstr("frame 25 is not on the frame step 10"));
  EXPECT_THAT(ParseError("0\t1\t2\t3\n10\t1\t2\t3\n10\t1\t2\t4\n"),
              HasSubstr("person 1 is annotated twice in frame 10"));
  EXPECT_THAT(ParseError("0\t1\t2\t3\n"), HasSubstr("at least two"));
  EXPECT_THAT(ParseError("0\t1\t2\tnan\n10\t1\t2\t3\n"),
              HasSubstr("bad.txt:1:"));
  EXPECT_EQ(ParseError("0.0\t1.0\t2\t3\n10.0\t1.0\t2\t3\n"), "");
}

TEST(RecordingTest,
     AReplayTrackIsPresentFromItsFirstToItsLastAnnotationInTheWindow) {
  const Recording r = LoadRecording(kFixture);
  // Person 4: annotated at 3.2 and 3.6 s; the window is the whole recording.
  const ReplayTrack four(PersonOf(r, 4), 0.0, 3.6, Eigen::Vector2d(10.0, 0.0));
  EXPECT_NEAR(four.appear(), 3.2, 1e-12);
  EXPECT_NEAR(four.leave(), 3.6, 1e-12);
  EXPECT_FALSE(four.ActiveAt(3.1));
  EXPECT_TRUE(four.ActiveAt(3.2));
  EXPECT_TRUE(four.ActiveAt(3.6));
  Eigen::Vector2d p;
  Eigen::Vector2d v;
  bool active = true;
  four.StateAt(1.0, &p, &v, &active);  // before: held where it appears
  EXPECT_FALSE(active);
  EXPECT_EQ(p, Eigen::Vector2d(9.0, 2.0));  // offset applied
  EXPECT_EQ(v, Eigen::Vector2d::Zero());
  four.StateAt(3.4, &p, &v, &active);
  EXPECT_TRUE(active);
  EXPECT_NEAR((p - Eigen::Vector2d(9.0, 2.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v - Eigen::Vector2d(0.0, 1.0)).norm(), 0.0, 1e-12);

  // The window [0.4, 1.4] cuts person 1 (0 to 1.6 s) at both ends: it is
  // present for the whole window, on the window's clock.
  const ReplayTrack one(PersonOf(r, 1), 0.4, 1.0, Eigen::Vector2d::Zero());
  EXPECT_DOUBLE_EQ(one.appear(), 0.0);
  EXPECT_NEAR(one.leave(), 1.0, 1e-12);
  EXPECT_FALSE(one.ActiveAt(1.1));
  one.StateAt(0.6, &p, &v, &active);  // recording time 1.0
  EXPECT_TRUE(active);
  EXPECT_NEAR((p - Eigen::Vector2d(1.0, 0.2)).norm(), 0.0, 1e-12);
  one.StateAt(5.0, &p, &v, &active);  // after the window: held at its end
  EXPECT_FALSE(active);
  EXPECT_NEAR((p - Eigen::Vector2d(1.4, 0.6)).norm(), 0.0, 1e-12);
  // Person 3 (0 to 0.8 s) is not in a window from 1 s.
  EXPECT_FALSE(ReplayTrack::Overlaps(PersonOf(r, 3), 1.0, 1.0));
  EXPECT_TRUE(ReplayTrack::Overlaps(PersonOf(r, 3), 0.8, 1.0));
}

TEST(RecordingTest,
     TheDataDirectoryIsTheSourceTreesUnlessMptebDataDirSaysOtherwise) {
  {
    const FixtureDataDir data;
    EXPECT_EQ(DataDirectory(), data.dir().Path(""));
    EXPECT_EQ(ReplayRecordingPath("zara1", "crowds_zara01"),
              data.dir().Path("") + "/eth_ucy/zara1/test/crowds_zara01.txt");
  }
  if (std::getenv("MPTEB_DATA_DIR") == nullptr) {
    EXPECT_EQ(DataDirectory(), std::string(MPTEB_SOURCE_DIR) + "/data");
  }
  for (const std::string& set : ReplayDatasets()) {
    for (const std::string& recording : ReplayRecordings(set)) {
      EXPECT_TRUE(
          std::filesystem::is_regular_file(ReplayRecordingPath(set, recording)))
          << ReplayRecordingPath(set, recording);
    }
  }
  EXPECT_EQ(ReplayRecordings("univ"),
            (std::vector<std::string>{"students001", "students003"}));
  EXPECT_TRUE(ReplayRecordings("zara3").empty());
}

TEST(ReplayScenarioTest, LoadsTheWindowsPeopleWithTheirDefaults) {
  const FixtureDataDir data;
  const std::string path = data.dir().Write("replay.yaml", R"(
robot: {start: [0, 3, 0], goal: [4, 3]}
people:
  replay: {dataset: zara1, start_s: 0.4, duration_s: 2, offset: [1, -1], radius: 0.25, height: 1.6}
)");
  const Scenario s = LoadScenario(path);
  ASSERT_TRUE(s.replay.has_value());
  EXPECT_EQ(s.replay->dataset, "zara1");
  EXPECT_EQ(s.replay->recording, "crowds_zara01");
  EXPECT_NEAR(s.replay->recording_length, 3.6, 1e-12);
  // Persons 1 (0-1.6 s), 2 (0.8-2.4 s) and 3 (0-0.8 s) overlap [0.4, 2.4];
  // person 4 (from 3.2 s) does not.
  ASSERT_EQ(s.people.size(), 3u);
  std::set<int> ids;
  for (const PersonSpec& p : s.people) {
    ids.insert(p.id);
    ASSERT_NE(p.replay, nullptr);
    EXPECT_DOUBLE_EQ(p.radius, 0.25);
    EXPECT_DOUBLE_EQ(p.height, 1.6);
    EXPECT_EQ(p.react_to_robot, 0);
  }
  EXPECT_EQ(ids, (std::set<int>{1, 2, 3}));
  // Person 2 appears at 0.4 s (recording 0.8 s) at (5, 5) + offset.
  EXPECT_NEAR(s.people[1].replay->appear(), 0.4, 1e-12);
  EXPECT_NEAR((s.people[1].start - Eigen::Vector2d(6.0, 4.0)).norm(), 0.0,
              1e-12);
  // The duration defaults to the window's (no walls).
  EXPECT_DOUBLE_EQ(s.simulation.duration, 2.0);
  EXPECT_TRUE(s.world.obstacles().empty());
  // The window's extent: x: person 1 from (0.4, 0) to (1.6, 0.8), person 2
  // at 5, person 3 at 2, all + 1; y: person 3 down to -1.8, person 2 up to
  // 5, all - 1.
  const Bounds& e = s.replay->extent;
  EXPECT_NEAR(e.min.x(), 1.4, 1e-9);
  EXPECT_NEAR(e.max.x(), 6.0, 1e-9);
  EXPECT_NEAR(e.min.y(), -2.8, 1e-9);
  EXPECT_NEAR(e.max.y(), 4.0, 1e-9);
  // The world is the whole recorded place: also person 1 from x = 0 and
  // person 4 (outside the window) at x = -1, all + 1.
  const Bounds b = s.world.bounds();
  EXPECT_NEAR(b.min.x(), 0.0, 1e-9);
  EXPECT_NEAR(b.max.x(), 6.0, 1e-9);
  EXPECT_NEAR(b.min.y(), -2.8, 1e-9);
  EXPECT_NEAR(b.max.y(), 4.0, 1e-9);

  // A scenario's own duration wins.
  const Scenario longer = LoadScenario(data.dir().Write("longer.yaml", R"(
simulation: {duration: 1}
robot: {start: [0, 3, 0], goal: [4, 3]}
people: {replay: {dataset: zara1, start_s: 0.4, duration_s: 2}}
)"));
  EXPECT_DOUBLE_EQ(longer.simulation.duration, 1.0);
}

TEST(ReplayScenarioTest, BadInputNamesTheFileTheKeyAndTheRange) {
  const FixtureDataDir data;
  const ScopedTempDir& dir = data.dir();
  const std::string file = dir.Path("replay.yaml");
  const std::string robot = "robot: {start: [0, 3, 0], goal: [4, 3]}\n";
  auto replay = [&](const std::string& inner) {
    return LoadError(dir, robot + "people: {replay: {" + inner + "}}\n");
  };
  std::string e = replay("dataset: zara1, start_s: 2, duration_s: 2");
  EXPECT_THAT(e, HasSubstr(file + ": key 'people.replay.duration_s'"));
  EXPECT_THAT(e, HasSubstr("(0, 1.6]"));
  EXPECT_THAT(e, HasSubstr("3.6 s long"));
  e = replay("dataset: zara1, start_s: 5, duration_s: 1");
  EXPECT_THAT(e, HasSubstr(file + ": key 'people.replay.start_s'"));
  EXPECT_THAT(e, HasSubstr("[0, 3.6)"));
  e = replay("dataset: zara1, start_s: -1, duration_s: 1");
  EXPECT_THAT(e, HasSubstr("key 'people.replay.start_s'"));
  e = replay("dataset: zara1, start_s: 0, duration_s: -2");
  EXPECT_THAT(e, HasSubstr(file + ": key 'people.replay.duration_s'"));
  EXPECT_THAT(e, HasSubstr("(0, 3.6]"));
  e = replay("dataset: zara3, start_s: 0, duration_s: 1");
  EXPECT_THAT(e, HasSubstr(file + ": key 'people.replay.dataset'"));
  EXPECT_THAT(e, HasSubstr("{eth, hotel, univ, zara1, zara2}"));
  e = replay("dataset: zara1, recording: students003");
  EXPECT_THAT(e, HasSubstr("key 'people.replay.recording'"));
  EXPECT_THAT(e, HasSubstr("{crowds_zara01}"));
  e = replay("dataset: zara1, speed: 2");
  EXPECT_THAT(e, HasSubstr(file + ": key 'people.replay.speed': unknown key"));
  e = LoadError(dir, robot + "people: {replay: {dataset: zara1}, list: []}\n");
  EXPECT_THAT(e, HasSubstr(file + ": key 'people.list': unknown key"));
  e = LoadError(dir, robot + "people:\n  - {replay: {dataset: zara1}}\n");
  EXPECT_THAT(e, HasSubstr(file + ": key 'people[0].replay'"));
  EXPECT_THAT(e, HasSubstr("not both"));
  e = LoadError(dir, robot +
                         "people: {replay: {dataset: zara1}}\n"
                         "crowd: {count: 2, area: [0, 0, 5, 5]}\n");
  EXPECT_THAT(e, HasSubstr(file + ": key 'crowd'"));
  // The data set's recording missing from the data folder.
  e = replay("dataset: eth");
  EXPECT_THAT(e,
              HasSubstr(file + ": key 'people.replay.dataset': cannot read"));
  EXPECT_THAT(e, HasSubstr("eth_ucy/eth/test/biwi_eth.txt"));
  // The robot on person 1, who is there at t = 0 ...
  e = LoadError(dir,
                "robot: {start: [0.3, 0, 0], goal: [4, 3]}\n"
                "people: {replay: {dataset: zara1}}\n");
  EXPECT_THAT(
      e, HasSubstr(file +
                   ": key 'robot.start': overlaps recorded person 1 at t = 0"));
  // ... but not on person 4, who comes at 3.2 s.
  EXPECT_EQ(LoadError(dir,
                      "robot: {start: [-1, 2, 0], goal: [4, 3]}\n"
                      "people: {replay: {dataset: zara1}}\n"),
            "");
}

// The annotations of a real recording, read here independently of
// ParseRecording: recording time -> person id -> position.
std::map<long, std::map<int, Eigen::Vector2d>> RawAnnotations(
    const std::string& path) {
  std::ifstream in(path);
  std::map<long, std::map<int, Eigen::Vector2d>> by_frame;
  double frame = 0.0, id = 0.0, x = 0.0, y = 0.0;
  while (in >> frame >> id >> x >> y) {
    by_frame[std::lround(frame)][static_cast<int>(std::lround(id))] =
        Eigen::Vector2d(x, y);
  }
  return by_frame;
}

Scenario ReplayScenario(const ScopedTempDir& dir, const std::string& replay,
                        const std::string& simulation = "") {
  return LoadScenario(dir.Write("replay.yaml",
                                "robot: {start: [-3, -3, 0], goal: [0, -3]}\n"
                                "lidar: {enabled: false}\n"
                                "camera: {enabled: false}\n"
                                "perception: {mode: ground_truth}\n" +
                                    simulation + "people: {replay: {" + replay +
                                    "}}\n"));
}

TEST(ReplaySimulationTest,
     ReplayedPeopleAreWhereTheRecordingSaysAndOnlyWhilePresent) {
  ScopedTempDir dir;
  constexpr double kStart = 120.0;
  constexpr double kDuration = 40.0;
  Scenario s = ReplayScenario(
      dir, "dataset: zara1, start_s: 120, duration_s: 40, offset: [0.5, -2]");
  const Eigen::Vector2d offset(0.5, -2.0);
  Simulator sim(std::move(s));
  while (!sim.done()) sim.Step(0.0, 0.0);
  const EpisodeLog& log = sim.log();
  ASSERT_NEAR(log.times.back(), kDuration, 1e-9);
  const double dt = sim.scenario().simulation.dt;
  std::map<int, int> slot;
  for (int i = 0; i < log.num_people(); ++i) slot[log.person_ids[i]] = i;

  const auto raw = RawAnnotations(std::string(MPTEB_SOURCE_DIR) +
                                  "/data/eth_ucy/zara1/test/crowds_zara01.txt");
  const long first_frame = raw.begin()->first;
  std::map<int, std::pair<double, double>>
      span;  // recording time of each person
  int compared = 0;
  for (const auto& [frame, people] : raw) {
    const double t = (frame - first_frame) / 10 * 0.4;
    for (const auto& [id, position] : people) {
      auto [it, inserted] = span.try_emplace(id, t, t);
      it->second.first = std::min(it->second.first, t);
      it->second.second = std::max(it->second.second, t);
      if (t < kStart - 1e-9 || t > kStart + kDuration + 1e-9) continue;
      ASSERT_EQ(slot.count(id), 1u) << "person " << id << " at " << t << " s";
      const int k = static_cast<int>(std::lround((t - kStart) / dt));
      ASSERT_NEAR(log.times[k], t - kStart, 1e-9);
      EXPECT_TRUE(log.PersonActive(k, slot[id])) << id << " at " << t;
      EXPECT_LT((log.PersonPosition(k, slot[id]) - (position + offset)).norm(),
                0.05)
          << "person " << id << " at recording time " << t << " s";
      ++compared;
    }
  }
  EXPECT_GT(compared, 300);
  // Exactly the people who overlap the window, each present from its first
  // to its last annotation (cut by the window) and absent otherwise.
  int people = 0;
  for (const auto& [id, times] : span) {
    const bool overlaps =
        times.first <= kStart + kDuration && times.second >= kStart;
    EXPECT_EQ(slot.count(id), overlaps ? 1u : 0u) << "person " << id;
    if (!overlaps) continue;
    ++people;
    const double appear = std::max(0.0, times.first - kStart);
    const double leave = std::min(kDuration, times.second - kStart);
    for (int k = 0; k < log.num_steps(); ++k) {
      const double t = log.times[k];
      if (std::abs(t - appear) < 1e-6 || std::abs(t - leave) < 1e-6) continue;
      EXPECT_EQ(log.PersonActive(k, slot[id]), t > appear && t < leave)
          << "person " << id << " at " << t << " s (present " << appear << "-"
          << leave << ")";
    }
  }
  EXPECT_EQ(log.num_people(), people);
  // Some come and some go inside this window.
  int arrivals = 0;
  for (int i = 0; i < log.num_people(); ++i) {
    arrivals += !log.PersonActive(0, i);
  }
  EXPECT_GT(arrivals, 5);
}

TEST(ReplaySimulationTest, APersonAppearsAtItsFirstAnnotation) {
  const FixtureDataDir data;
  Scenario s = ReplayScenario(data.dir(), "dataset: zara1");
  Simulator sim(std::move(s));
  while (!sim.done()) sim.Step(0.0, 0.0);
  const EpisodeLog& log = sim.log();
  ASSERT_EQ(log.num_people(), 4);
  ASSERT_EQ(log.person_ids[3], 4);
  // Person 4's first annotation is at 3.2 s (step 64 at dt 0.05).
  EXPECT_NEAR(log.times[64], 3.2, 1e-9);
  EXPECT_FALSE(log.PersonActive(63, 3));
  EXPECT_TRUE(log.PersonActive(64, 3));
  EXPECT_NEAR((log.PersonPosition(64, 3) - Eigen::Vector2d(-1.0, 2.0)).norm(),
              0.0, 1e-9);
  // Person 3's last is at 0.8 s.
  EXPECT_TRUE(log.PersonActive(16, 2));
  EXPECT_FALSE(log.PersonActive(17, 2));
  // Person 1 walks across its missing frame (1.2 s, step 24).
  EXPECT_TRUE(log.PersonActive(24, 0));
  EXPECT_NEAR((log.PersonPosition(24, 0) - Eigen::Vector2d(1.2, 0.4)).norm(),
              0.0, 1e-9);
  EXPECT_NEAR((log.PersonVelocity(24, 0) - Eigen::Vector2d(1.0, 1.0)).norm(),
              0.0, 1e-9);
}

TEST(ReplaySimulationTest, TheReplayIsDeterministicAndIndependentOfTheSeed) {
  ScopedTempDir dir;
  auto run = [&](int seed) {
    Scenario s =
        ReplayScenario(dir, "dataset: zara2, start_s: 200, duration_s: 10",
                       "simulation: {seed: " + std::to_string(seed) + "}\n");
    Simulator sim(std::move(s));
    while (!sim.done()) sim.Step(0.3, 0.1);
    return sim.log();
  };
  const EpisodeLog a = run(1);
  const EpisodeLog b = run(1);
  const EpisodeLog c = run(977);
  ASSERT_GT(a.num_people(), 5);
  ASSERT_EQ(a.person_positions.size(), c.person_positions.size());
  EXPECT_EQ(a.person_ids, c.person_ids);
  EXPECT_EQ(a.person_active, b.person_active);
  EXPECT_EQ(a.person_active, c.person_active);
  for (size_t i = 0; i < a.person_positions.size(); ++i) {
    ASSERT_EQ(a.person_positions[i], b.person_positions[i]);
    ASSERT_EQ(a.person_positions[i], c.person_positions[i]);
    ASSERT_EQ(a.person_velocities[i], c.person_velocities[i]);
  }
}

// A replayed person standing at `at` from `appear` to 100 s.
PersonSpec Recorded(int id, const Eigen::Vector2d& at, double appear) {
  RecordedPerson r;
  r.id = id;
  r.times = {appear, 100.0};
  r.positions = {at, at};
  PersonSpec p;
  p.id = id;
  p.start = at;
  p.react_to_robot = 0;
  p.replay = std::make_shared<const ReplayTrack>(r, 0.0, 100.0,
                                                 Eigen::Vector2d::Zero());
  return p;
}

bool Contains(const std::vector<int>& ids, int id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// Robot at the origin facing +x.  Person 7 overlaps it and person 8 stands
// in view of the camera and the LiDAR, both from 3 s; person 9 is 5 m to
// the side all along.
Scenario Hidden(PerceptionOptions::Mode mode) {
  Scenario s;
  s.simulation.duration = 10.0;
  s.perception.mode = mode;
  s.people = {Recorded(7, {0.0, 0.4}, 3.0), Recorded(8, {2.5, -0.5}, 3.0),
              Recorded(9, {0.0, 5.0}, 0.0)};
  ValidateScenario(s);  // an absent person may stand on the robot's start
  return s;
}

TEST(ReplaySimulationTest, AnAbsentPersonIsInvisibleToEverything) {
  for (const auto mode : {PerceptionOptions::Mode::kSimulated,
                          PerceptionOptions::Mode::kGroundTruth}) {
    const bool simulated = mode == PerceptionOptions::Mode::kSimulated;
    SCOPED_TRACE(simulated ? "simulated perception" : "ground truth");
    Simulator sim(Hidden(mode));
    auto check_absent = [&] {
      EXPECT_FALSE(Contains(sim.lidar_scan().hit_ids, 7));
      EXPECT_FALSE(Contains(sim.lidar_scan().hit_ids, 8));
      EXPECT_FALSE(Contains(sim.camera_frame().visible_ids, 8));
      for (const BoundingBox& box : sim.camera_frame().boxes) {
        EXPECT_NE(box.person_id, 7);
        EXPECT_NE(box.person_id, 8);
      }
      for (const Track& t : sim.tracks()) {
        EXPECT_GT((t.position - Eigen::Vector2d(0.0, 0.4)).norm(), 1.0) << t.id;
        EXPECT_GT((t.position - Eigen::Vector2d(2.5, -0.5)).norm(), 1.0)
            << t.id;
      }
    };
    check_absent();
    while (sim.time() < 2.9 - 1e-9) {
      sim.Step(0.0, 0.0);
      check_absent();
    }
    EXPECT_TRUE(sim.log().collisions.empty());
    EpisodeMetrics m = sim.Metrics();
    EXPECT_NEAR(m.min_distance_centre, 5.0, 1e-9);  // person 9's
    EXPECT_NEAR(m.mean_distance_centre, 5.0, 1e-9);
    EXPECT_EQ(m.personal_intrusions, 0);
    EXPECT_EQ(m.people_present, 1);
    // Once they are there, the same checks see them.
    while (sim.time() < 4.5 - 1e-9) sim.Step(0.0, 0.0);
    ASSERT_EQ(sim.log().collisions.size(), 1u);
    EXPECT_EQ(sim.log().collisions[0].person_id, 7);
    EXPECT_NEAR(sim.log().collisions[0].time, 3.0, 1e-9);
    EXPECT_TRUE(Contains(sim.lidar_scan().hit_ids, 8));
    EXPECT_TRUE(Contains(sim.camera_frame().visible_ids, 8));
    bool tracked = false;
    for (const Track& t : sim.tracks()) {
      tracked =
          tracked || (t.position - Eigen::Vector2d(2.5, -0.5)).norm() < 0.5;
    }
    EXPECT_TRUE(tracked);
    m = sim.Metrics();
    EXPECT_NEAR(m.min_distance_centre, 0.4, 1e-9);
    EXPECT_EQ(m.intimate_intrusions, 1);
    EXPECT_EQ(m.people_present, 3);
  }
}

TEST(ReplaySimulationTest, AbsentPeopleDoNotPushSimulatedOnes) {
  // A walker passes 0.3 m beside a recorded person standing in its way: it
  // swerves while the person is there and goes straight while it is not.
  auto deviation = [](double appear) {
    World world;
    PersonSpec walker;
    walker.id = 1;
    walker.start = Eigen::Vector2d(-4.0, 0.0);
    walker.waypoints = {Eigen::Vector2d(4.0, 0.0)};
    walker.desired_speed = 1.0;
    SocialForceParams params;
    params.noise_std = 0.0;
    Crowd crowd(&world, {walker, Recorded(2, {0.0, 0.3}, appear)}, params, 1,
                2);
    double largest = 0.0;
    for (int k = 0; k < 160; ++k) {
      crowd.Step(k * 0.05, 0.05, nullptr);
      largest = std::max(largest, std::abs(crowd.people()[0].position.y()));
    }
    EXPECT_EQ(crowd.people()[1].active, appear < 8.0);
    return largest;
  };
  EXPECT_GT(deviation(0.0), 0.1);
  EXPECT_LT(deviation(50.0), 1e-12);
}

TEST(ReplayLogTest, BoundsAndMetricsSkipAbsentPeople) {
  EpisodeLog log;
  log.person_ids = {1, 2};
  log.person_radii = {0.3, 0.3};
  for (int k = 0; k < 3; ++k) {
    log.times.push_back(0.1 * k);
    RobotState r;
    log.robot.push_back(r);
    // Person 1 present at steps 1 and 2 at 2 m, person 2 never, held far.
    log.person_positions.push_back(Eigen::Vector2d(2.0, 0.0));
    log.person_positions.push_back(Eigen::Vector2d(100.0, 100.0));
    log.person_velocities.resize(log.person_positions.size(),
                                 Eigen::Vector2d::Zero());
    log.person_active.push_back(k > 0);
    log.person_active.push_back(0);
  }
  const Bounds b = EpisodeBounds(World(), log);
  EXPECT_LT(b.max.x(), 3.0);
  EXPECT_LT(b.max.y(), 1.0);
  EpisodeMetrics m = ComputeMetrics(log, std::nullopt, 0.2, false);
  EXPECT_NEAR(m.min_distance_centre, 2.0, 1e-12);
  EXPECT_NEAR(m.mean_distance_centre, 2.0, 1e-12);  // steps 1 and 2 only
  EXPECT_EQ(m.social_intrusions, 1);
  EXPECT_NEAR(m.social_time, 0.2, 1e-12);
  EXPECT_EQ(m.people_present, 1);
  // Nobody ever present: no distances.
  std::fill(log.person_active.begin(), log.person_active.end(), 0);
  m = ComputeMetrics(log, std::nullopt, 0.2, false);
  EXPECT_EQ(m.people_present, 0);
  EXPECT_EQ(m.min_distance_centre, 0.0);
  EXPECT_EQ(m.social_intrusions, 0);
  // A log without flags (built by hand): everyone present.
  log.person_active.clear();
  m = ComputeMetrics(log, std::nullopt, 0.2, false);
  EXPECT_EQ(m.people_present, 2);
  EXPECT_NEAR(m.min_distance_centre, 2.0, 1e-12);
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
