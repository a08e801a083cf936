#include "sim/tracker.h"

#include <cmath>
#include <map>
#include <random>

#include "gtest/gtest.h"
#include "sim/assignment.h"
#include "sim/perception_quality.h"

namespace mpteb {
namespace sim {
namespace {

TEST(AssignmentTest, FindsTheMinimumCostAssignment) {
  // Greedy would take (0, 0) = 1 and then pay 10; optimal is 2 + 3.
  const std::vector<double> cost = {1, 2, 3, 10};
  const std::vector<int> m = SolveAssignment(cost, 2, 2, 1e9);
  EXPECT_EQ(m[0], 1);
  EXPECT_EQ(m[1], 0);
  // Rectangular, with a forbidden pair.
  const std::vector<double> wide = {5, 1e9, 4, 1e9, 1e9, 2};
  const std::vector<int> w = SolveAssignment(wide, 2, 3, 1e9);
  EXPECT_EQ(w[0], 0);
  EXPECT_EQ(w[1], 2);
  const std::vector<double> tall = {1e9, 1e9, 3};
  const std::vector<int> t = SolveAssignment(tall, 3, 1, 1e9);
  EXPECT_EQ(t[0], -1);
  EXPECT_EQ(t[1], -1);
  EXPECT_EQ(t[2], 0);
}

TEST(HistoryBufferTest, SamplesBackFromNowAtTheperiod) {
  HistoryBuffer buffer(10.0);
  for (int k = 0; k <= 50; ++k) buffer.Add(k * 0.1, Eigen::Vector2d(k * 0.1, 0.0));
  std::vector<Eigen::Vector2d> h;
  buffer.Sample(5.0, 0.4, 8, &h);
  ASSERT_EQ(h.size(), 8u);
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(h[k].x(), 5.0 - (7 - k) * 0.4, 1e-9);
  // Young: only what exists.
  buffer.Sample(1.0, 0.4, 8, &h);
  ASSERT_EQ(h.size(), 3u);  // 0.2, 0.6, 1.0
  EXPECT_NEAR(h[0].x(), 0.2, 1e-9);
}

// Two people crossing in an X at 1.2 m/s, detected at 10 Hz with noise.
TEST(TrackerTest, KeepsBothIdsThroughACrossing) {
  Tracker tracker{TrackerOptions()};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  auto truth = [](int who, double t) {
    const double s = 1.2 * t - 4.0;  // crosses the origin at t = 3.33 s
    return who == 0 ? Eigen::Vector2d(s, s * 0.6) : Eigen::Vector2d(s, -s * 0.6);
  };
  std::map<int, int> track_of;  // person -> track id, once confirmed
  std::map<int, int> before;
  int switches = 0;
  for (int k = 0; k <= 70; ++k) {
    const double t = k * 0.1;
    std::vector<Detection> detections(2);
    for (int who = 0; who < 2; ++who) {
      detections[who].position = truth(who, t) + Eigen::Vector2d(noise(rng), noise(rng));
    }
    if (k % 2) std::swap(detections[0], detections[1]);  // order is no hint
    tracker.Update(t, detections);
    if (k < 3) continue;
    ASSERT_EQ(tracker.tracks().size(), 2u) << "t = " << t;
    for (const Track& track : tracker.tracks()) {
      const int who = (track.position - truth(0, t)).norm() <
                              (track.position - truth(1, t)).norm()
                          ? 0
                          : 1;
      EXPECT_LT((track.position - truth(who, t)).norm(), 0.25) << "t = " << t;
      // Who is who is ambiguous where the two are within noise.
      if ((truth(0, t) - truth(1, t)).norm() < 0.6) continue;
      auto it = track_of.find(who);
      if (it == track_of.end()) {
        track_of[who] = track.id;
      } else if (it->second != track.id) {
        ++switches;
        it->second = track.id;
      }
    }
    if (k == 20) before = track_of;
  }
  EXPECT_EQ(switches, 0);
  ASSERT_EQ(before.size(), 2u);
  EXPECT_EQ(before, track_of);  // same ids after the crossing as before
  EXPECT_NE(track_of[0], track_of[1]);
  // Velocity estimate and the history for the predictors.
  const Track& track = tracker.tracks()[0];
  EXPECT_NEAR(track.velocity.norm(), 1.2 * std::sqrt(1.0 + 0.36), 0.2);
  ASSERT_EQ(track.history.size(), 8u);
  EXPECT_NEAR((track.history[7] - track.history[6]).norm(),
              0.4 * 1.2 * std::sqrt(1.36), 0.1);
}

TEST(TrackerTest, TracksAreBornAfterHitsAndDieAfterCoasting) {
  TrackerOptions options;
  options.confirm_hits = 3;
  options.max_coast_time = 1.0;
  Tracker tracker(options);
  std::vector<Detection> one(1);
  one[0].position = Eigen::Vector2d(1.0, 1.0);
  tracker.Update(0.0, one);
  tracker.Update(0.1, one);
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.Update(0.2, one);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const int id = tracker.tracks()[0].id;
  // A single false detection elsewhere never becomes a track.
  std::vector<Detection> other(1);
  other[0].position = Eigen::Vector2d(5.0, 5.0);
  tracker.Update(0.3, other);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, id);
  EXPECT_NEAR(tracker.tracks()[0].time_since_update, 0.1, 1e-9);
  for (int k = 4; k <= 11; ++k) tracker.Update(k * 0.1, {});
  EXPECT_EQ(tracker.tracks().size(), 1u);  // 0.9 s coasting
  tracker.Update(1.35, {});
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(QualityTest, CountsMissesFalseTracksAndSwitches) {
  QualityEvaluator evaluator(0.5);
  std::vector<TruthPerson> truth(2);
  truth[0].id = 1;
  truth[0].position = Eigen::Vector2d(0, 0);
  truth[0].observable = true;
  truth[1].id = 2;
  truth[1].position = Eigen::Vector2d(5, 0);
  truth[1].observable = true;
  std::vector<Track> tracks(2);
  tracks[0].id = 10;
  tracks[0].position = Eigen::Vector2d(0.1, 0);
  tracks[1].id = 11;
  tracks[1].position = Eigen::Vector2d(9, 9);  // false
  evaluator.AddTracks(tracks, truth);          // person 2 missed
  tracks[0].id = 12;                           // id switch for person 1
  evaluator.AddTracks(tracks, truth);
  const PerceptionQuality q = evaluator.Result();
  EXPECT_EQ(q.frames, 2);
  EXPECT_EQ(q.truths, 4);
  EXPECT_EQ(q.matches, 2);
  EXPECT_EQ(q.misses, 2);
  EXPECT_EQ(q.false_tracks, 2);
  EXPECT_EQ(q.id_switches, 1);
  EXPECT_NEAR(q.position_rmse, 0.1, 1e-12);
  EXPECT_NEAR(q.mota, 1.0 - 5.0 / 4.0, 1e-12);
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
