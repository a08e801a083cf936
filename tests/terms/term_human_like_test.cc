#include "terms/term_human_like.h"

#include "gtest/gtest.h"
#include "tests/terms/term_test_util.h"

namespace mpteb {
namespace {

using testing::AddTerm;
using testing::Scene;
using testing::TestBand;
using testing::Walker;

// The robot's own prediction: 0.8 m/s along y = 0.5.
SocialScene WithRobotPrediction() {
  SocialScene scene = Scene({});
  scene.robot_prediction = Walker(-1, {0.0, 0.5}, {0.8, 0.0});
  return scene;
}

TEST(HumanLikeTerm, PullsPosesTowardThePredictedPath) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.5);
  AddTerm("human_like", "{tolerance: 0.3}", WithRobotPrediction(), &band);
  EXPECT_EQ(band.Count("human_like"), 4);
  // Each pose 0.5 m from the path: 0.2 m beyond the tolerance.
  EXPECT_NEAR(band.SquaredError("human_like"), 4 * 0.2 * 0.2, 1e-12);
  // Within the tolerance: edges, at zero error.
  AddTerm("human_like", "{tolerance: 0.6}", WithRobotPrediction(), &band);
  EXPECT_EQ(band.Count("human_like"), 4);
  EXPECT_EQ(band.SquaredError("human_like"), 0.0);
}

TEST(HumanLikeTerm, NoneWithoutAPredictionOrForAShortOne) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.5);
  AddTerm("human_like", "{}", Scene({}), &band);
  EXPECT_EQ(band.Count("human_like"), 0);
  // A robot predicted to creep (0.15 m/s: 0.72 m in 4.8 s, under min_path).
  SocialScene creeping = Scene({});
  creeping.robot_prediction = Walker(-1, {0.0, 0.5}, {0.15, 0.0});
  AddTerm("human_like", "{}", creeping, &band);
  EXPECT_EQ(band.Count("human_like"), 0);
  AddTerm("human_like", "{min_path: 0.5}", creeping, &band);
  EXPECT_EQ(band.Count("human_like"), 1);  // x = 0.4; the others are beyond
}

TEST(HumanLikeTerm, NoneBeyondThePathsEnd) {
  // The path ends at x = 0.8 * 4.8 = 3.84: poses beyond it get none.
  TestBand band({0, 0}, {8, 0}, 9, 0.0, 0.5);
  AddTerm("human_like", "{}", WithRobotPrediction(), &band);
  EXPECT_EQ(band.Count("human_like"), 3);  // x = 1, 2, 3
}

}  // namespace
}  // namespace mpteb
