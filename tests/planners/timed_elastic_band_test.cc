#include "planners/timed_elastic_band.h"

#include <cmath>

#include "framework/geometry.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

TEST(TimedElasticBand, InitStraightHasMinSamplesAndFixedEnds) {
  TimedElasticBand band;
  band.InitStraight({0, 0, 0.3}, {4, 0, 0}, 0.4, 5, false);
  ASSERT_EQ(band.NumPoses(), 5);
  EXPECT_EQ(band.NumTimeDiffs(), 4);
  EXPECT_TRUE(band.pose(0)->fixed());
  EXPECT_TRUE(band.pose(4)->fixed());
  EXPECT_FALSE(band.pose(2)->fixed());
  EXPECT_DOUBLE_EQ(band.pose(0)->theta(), 0.3);  // start keeps its heading
  EXPECT_DOUBLE_EQ(band.pose(2)->x(), 2.0);
  EXPECT_DOUBLE_EQ(band.pose(2)->theta(), 0.0);  // intermediate: to the goal
  // 1 m per interval at 0.4 m/s.
  EXPECT_DOUBLE_EQ(band.time_diff(0)->dt(), 2.5);
  EXPECT_DOUBLE_EQ(band.Duration(), 10.0);
  EXPECT_DOUBLE_EQ(band.TimeAt(2), 5.0);
}

TEST(TimedElasticBand, BackwardsInitTurnsHeadingsAround) {
  TimedElasticBand band;
  band.InitStraight({0, 0, 0}, {-2, 0, 0}, 0.4, 3, true);
  EXPECT_NEAR(std::abs(band.pose(1)->theta()), 0.0, 1e-12);
  band.InitStraight({0, 0, 0}, {-2, 0, 0}, 0.4, 3, false);
  EXPECT_NEAR(std::abs(band.pose(1)->theta()), M_PI, 1e-12);
}

TEST(TimedElasticBand, AutoResizeReachesTheReferenceStep) {
  TimedElasticBand band;
  band.InitStraight({0, 0, 0}, {10, 0, 0}, 0.4, 3, false);
  band.AutoResize(0.3, 0.1, 3, 500);
  const double duration = band.Duration();
  EXPECT_NEAR(duration, 25.0, 1e-9);  // resizing keeps the total time
  for (int i = 0; i < band.NumTimeDiffs(); ++i) {
    EXPECT_LE(band.time_diff(i)->dt(), 0.4 + 1e-12) << i;
    EXPECT_GE(band.time_diff(i)->dt(), 0.2 - 1e-12) << i;
  }
  EXPECT_TRUE(band.pose(0)->fixed());
  EXPECT_TRUE(band.pose(band.NumPoses() - 1)->fixed());
  EXPECT_DOUBLE_EQ(band.pose(band.NumPoses() - 1)->x(), 10.0);
}

TEST(TimedElasticBand, AutoResizeRespectsMaxSamplesAndMerges) {
  TimedElasticBand band;
  band.InitStraight({0, 0, 0}, {10, 0, 0}, 0.4, 3, false);
  band.AutoResize(0.3, 0.1, 3, 20);
  EXPECT_LE(band.NumTimeDiffs(), 20);
  // Now ask for much longer steps: intervals merge down.
  const int before = band.NumPoses();
  band.AutoResize(3.0, 0.5, 3, 20);
  EXPECT_LT(band.NumPoses(), before);
  EXPECT_NEAR(band.Duration(), 25.0, 1e-9);
}

TEST(TimedElasticBand, UpdateAndPruneDropsPassedPoses) {
  TimedElasticBand band;
  band.InitStraight({0, 0, 0}, {10, 0, 0}, 0.4, 11, false);
  const double duration = band.Duration();
  band.UpdateAndPrune({2.1, 0.05, 0.0}, {10, 0, 0}, 3);
  // Poses at x = 1 and 2 are gone; the new start replaces the one at 2.
  EXPECT_EQ(band.NumPoses(), 9);
  EXPECT_DOUBLE_EQ(band.pose(0)->x(), 2.1);
  EXPECT_DOUBLE_EQ(band.pose(1)->x(), 3.0);
  EXPECT_NEAR(band.Duration(), duration - 2 * 2.5, 1e-9);
}

TEST(TimedElasticBand, InitFromPathInsertsUpToMinSamples) {
  TimedElasticBand band;
  band.InitFromPath({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}}, 0.5, 6, true);
  EXPECT_EQ(band.NumPoses(), 6);
  // The middle pose of the plan points along the path to the next one.
  EXPECT_TRUE(band.pose(0)->fixed());
  EXPECT_DOUBLE_EQ(band.pose(band.NumPoses() - 1)->y(), 2.0);
}

TEST(TimedElasticBand, TurnOnTheSpotFirstWhenThePathLeavesBehind) {
  TimedElasticBand band;
  band.InitStraight({0, 0, 0}, {-3, 0, M_PI}, 1.0, 4, false);
  const double duration = band.Duration();
  // pi rad in steps of at most 0.5 rad: 7 poses at the start position.
  ASSERT_EQ(band.TurnOnTheSpotFirst(0.5), 7);
  ASSERT_EQ(band.NumPoses(), 11);
  ASSERT_EQ(band.NumTimeDiffs(), 10);
  for (int i = 1; i <= 7; ++i) {
    EXPECT_DOUBLE_EQ(band.pose(i)->x(), 0.0) << i;
    EXPECT_DOUBLE_EQ(band.pose(i)->y(), 0.0) << i;
    EXPECT_FALSE(band.pose(i)->fixed()) << i;
    EXPECT_NEAR(std::abs(NormalizeAngle(band.pose(i)->theta() -
                                        band.pose(i - 1)->theta())),
                M_PI / 7, 1e-12)
        << i;
    EXPECT_NEAR(band.time_diff(i - 1)->dt(), M_PI / 7 / 0.5, 1e-12) << i;
  }
  // The last turned pose faces along the path; the start keeps its pose.
  EXPECT_NEAR(std::abs(band.pose(7)->theta()), M_PI, 1e-12);
  EXPECT_TRUE(band.pose(0)->fixed());
  EXPECT_DOUBLE_EQ(band.pose(0)->theta(), 0.0);
  EXPECT_DOUBLE_EQ(band.pose(8)->x(), -1.0);
  EXPECT_NEAR(band.Duration(), duration + M_PI / 0.5, 1e-9);
}

TEST(TimedElasticBand, TurnOnTheSpotFirstLeavesABandAheadAlone) {
  TimedElasticBand band;
  // The path leaves 80 degrees to the left: within 90, no turn first.
  band.InitStraight({0, 0, 0}, {std::cos(1.396), std::sin(1.396), 0}, 1.0, 3,
                    false);
  EXPECT_EQ(band.TurnOnTheSpotFirst(0.5), 0);
  EXPECT_EQ(band.NumPoses(), 3);
  // Degenerate: the first segment has no length (start at the goal).
  band.InitStraight({1, 1, 0}, {1, 1, M_PI}, 1.0, 3, false);
  EXPECT_EQ(band.TurnOnTheSpotFirst(0.5), 0);
  // 100 degrees to the right: a turn of two steps, clockwise.
  band.InitStraight({0, 0, 0}, {std::cos(-1.745), std::sin(-1.745), 0}, 1.0, 3,
                    false);
  ASSERT_EQ(band.TurnOnTheSpotFirst(0.5), 4);
  EXPECT_LT(band.pose(1)->theta(), 0.0);
  EXPECT_NEAR(band.pose(4)->theta(), -1.745, 1e-12);
}

}  // namespace
}  // namespace mpteb
