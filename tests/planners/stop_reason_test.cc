#include "planners/stop_reason.h"

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "gtest/gtest.h"

namespace mpteb {
namespace {

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// The robot at the origin facing +x, the goal 5 m ahead.
PlanRequest Request() {
  PlanRequest r;
  r.goal.x = 5.0;
  return r;
}

PlanResult Command(double v, double omega) {
  PlanResult result;
  result.status = PlanStatus::kOk;
  result.v = v;
  result.omega = omega;
  for (int i = 0; i <= 10; ++i) {
    TrajectoryPoint p;
    p.t = 0.3 * i;
    p.x = v * p.t;
    result.trajectory.push_back(p);
  }
  return result;
}

PredictedPerson Person(int id, double x, double y, double vx, double vy) {
  PredictedPerson p;
  p.id = id;
  p.position = {x, y};
  p.velocity = {vx, vy};
  return p;
}

TEST(ExplainStop, ForwardMotionAndOtherStatusesNeedNoReason) {
  EXPECT_EQ(ExplainStop(Request(), Command(0.3, 0.0)), "");
  PlanResult infeasible = Command(0.0, 0.0);
  infeasible.status = PlanStatus::kInfeasible;
  EXPECT_EQ(ExplainStop(Request(), infeasible), "");
  PlanResult goal = Command(0.0, 0.0);
  goal.status = PlanStatus::kGoalReached;
  EXPECT_EQ(ExplainStop(Request(), goal), "");
}

TEST(ExplainStop, ReversingNamesTheOncomingPerson) {
  PlanRequest request = Request();
  request.people.push_back(Person(7, 4.0, 0.0, -1.0, 0.0));  // far
  request.people.push_back(Person(4, 0.62, 0.05, -0.8, 0.0));
  EXPECT_EQ(ExplainStop(request, Command(-0.1, 0.0)),
            "reversing: person 4 on the band 0.62 m ahead, closing at 0.8 m/s");
}

TEST(ExplainStop, StoppedForAPersonWhoWillCrossTheBand) {
  PlanRequest request = Request();
  // 2.0 m to the left now (beyond kCauseDistance), on the robot's spot in
  // 1.5 s.
  request.people.push_back(Person(2, 0.0, 2.0, 0.0, -4.0 / 3.0));
  const std::string reason = ExplainStop(request, Command(0.0, 0.0));
  EXPECT_EQ(reason,
            "stopped: person 2 on the band 2.00 m to the left, "
            "closing at 1.3 m/s");
}

TEST(ExplainStop, PeopleFarAwayAreNotTheCause) {
  PlanRequest request = Request();
  request.people.push_back(Person(1, -3.0, 3.0, 0.0, 0.0));
  EXPECT_EQ(ExplainStop(request, Command(0.0, 0.0)),
            "stopped: the band holds still");
}

TEST(ExplainStop, ObstacleAheadButNotBehind) {
  PlanRequest request = Request();
  request.obstacles.push_back(Obstacle::Segment(-0.4, -1.0, -0.4, 1.0));
  EXPECT_EQ(ExplainStop(request, Command(0.0, 0.0)),
            "stopped: the band holds still");
  request.obstacles.push_back(Obstacle::Segment(0.3, -1.0, 0.3, 1.0));
  EXPECT_EQ(ExplainStop(request, Command(0.0, 0.0)),
            "stopped: obstacle 0.30 m ahead");
}

TEST(ExplainStop, TurningOnTheSpotSaysWhereTheBandGoes) {
  PlanRequest request = Request();
  PlanResult result = Command(0.0, 0.5);
  result.trajectory[3].x = 0.0;
  result.trajectory[3].y = 0.5;  // straight to the left
  EXPECT_EQ(ExplainStop(request, result),
            "turning on the spot: the band leaves 90 deg to the left");
}

TEST(ExplainStop, ReversingWithNothingAroundSaysWhereTheGoalIs) {
  PlanRequest request = Request();
  request.goal.x = -2.0;
  EXPECT_EQ(ExplainStop(request, Command(-0.2, 0.0)),
            "reversing: the band starts backwards (goal 180 deg behind)");
}

TEST(ExplainStop, NonFinitePeopleAndEmptyBandsStillGiveAReason) {
  PlanRequest request = Request();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  request.people.push_back(Person(3, nan, 0.0, 0.0, 0.0));
  PlanResult result = Command(0.0, 0.0);
  result.trajectory.clear();
  EXPECT_EQ(ExplainStop(request, result), "stopped: the band holds still");
}

// A planner that always stands still, with or without its own reason.
class StillPlanner : public LocalPlanner {
 public:
  explicit StillPlanner(std::string reason) : reason_(std::move(reason)) {}
  const char* Name() const override { return "still"; }
  void Reset() override { ++resets; }
  PlanResult Plan(const PlanRequest&) override {
    PlanResult r = Command(0.0, 0.0);
    r.reason = reason_;
    return r;
  }
  int resets = 0;

 private:
  std::string reason_;
};

TEST(WithStopReasons, FillsOnlyEmptyReasonsAndForwardsTheRest) {
  auto bare = std::make_unique<StillPlanner>("");
  StillPlanner* inner = bare.get();
  std::unique_ptr<LocalPlanner> planner = WithStopReasons(std::move(bare));
  EXPECT_STREQ(planner->Name(), "still");
  planner->Reset();
  EXPECT_EQ(inner->resets, 1);
  EXPECT_TRUE(StartsWith(planner->Plan(Request()).reason, "stopped: "));

  std::unique_ptr<LocalPlanner> own =
      WithStopReasons(std::make_unique<StillPlanner>("giving way to person 3"));
  EXPECT_EQ(own->Plan(Request()).reason, "giving way to person 3");
}

}  // namespace
}  // namespace mpteb
