#include "planners/crowd_agent_planner.h"

#include <cmath>
#include <limits>
#include <memory>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "planners/planner_factory.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

TebConfig Robot() {
  TebConfig robot;
  robot.max_vel_x = 1.0;
  robot.max_vel_theta = 0.5;
  robot.acc_lim_x = 0.5;
  robot.acc_lim_theta = 0.5;
  robot.footprint = RobotFootprint::Circular(0.2);
  return robot;
}

std::unique_ptr<LocalPlanner> Make(const std::string& name) {
  static const PlannerParams* params = [] {
    auto* p = new PlannerParams;
    p->teb = Robot();
    return p;
  }();
  return CreatePlanner(name, *params);
}

struct Outcome {
  bool reached = false;
  double closest = std::numeric_limits<double>::infinity();  // to the person
  double max_v = 0.0;
  double max_omega = 0.0;
};

// Closed loop at 10 Hz on exact unicycle steps: the robot from the origin
// facing +x to (8, 0), a person standing at (4, y) or walking toward it.
Outcome Drive(LocalPlanner* planner, double person_y, double person_vx) {
  PlanRequest request;
  request.goal = {8.0, 0.0, 0.0};
  PredictedPerson person;
  person.id = 3;
  person.position = Eigen::Vector2d(4.0, person_y);
  person.velocity = Eigen::Vector2d(person_vx, 0.0);
  Outcome out;
  for (int k = 0; k < 400; ++k) {
    request.people = {person};
    const PlanResult r = planner->Plan(request);
    EXPECT_TRUE(std::isfinite(r.v) && std::isfinite(r.omega));
    out.max_v = std::max(out.max_v, std::abs(r.v));
    out.max_omega = std::max(out.max_omega, std::abs(r.omega));
    if (r.status == PlanStatus::kGoalReached) {
      out.reached = true;
      break;
    }
    EXPECT_EQ(r.status, PlanStatus::kOk) << r.reason;
    if (r.v <= 1e-3) {
      EXPECT_FALSE(r.reason.empty()) << k;
    }
    const double a = request.start.theta + 0.05 * r.omega;
    request.start.x += 0.1 * r.v * std::cos(a);
    request.start.y += 0.1 * r.v * std::sin(a);
    request.start.theta += 0.1 * r.omega;
    request.start_v = r.v;
    request.start_omega = r.omega;
    person.position += 0.1 * person.velocity;
    out.closest = std::min(out.closest,
                           (request.start.position() - person.position).norm());
  }
  return out;
}

TEST(CrowdAgentPlannerTest, BothReachTheGoalAroundAPersonWithinTheLimits) {
  for (const char* name : {"orca", "sf"}) {
    SCOPED_TRACE(name);
    std::unique_ptr<LocalPlanner> planner = Make(name);
    EXPECT_STREQ(planner->Name(), name);
    // Free way (the person far off to the side).
    Outcome free = Drive(planner.get(), 5.0, 0.0);
    EXPECT_TRUE(free.reached);
    EXPECT_LE(free.max_v, 1.0 + 1e-12);
    EXPECT_LE(free.max_omega, 0.5 + 1e-12);
    EXPECT_GT(free.max_v, 0.9);
    // A person standing on the line, slightly off it, and one walking
    // toward the robot: passed without touching (radii 0.2 + 0.3).
    for (const double y : {0.0, 0.1}) {
      planner->Reset();
      const Outcome standing = Drive(planner.get(), y, 0.0);
      EXPECT_TRUE(standing.reached);
      EXPECT_GE(standing.closest, 0.5);
    }
    planner->Reset();
    const Outcome oncoming = Drive(planner.get(), 0.05, -0.5);
    EXPECT_TRUE(oncoming.reached);
    EXPECT_GE(oncoming.closest, 0.5 - 0.05);
  }
}

TEST(CrowdAgentPlannerTest, AccelerationLimitsGoalAndBadInput) {
  for (const char* name : {"orca", "sf"}) {
    SCOPED_TRACE(name);
    std::unique_ptr<LocalPlanner> planner = Make(name);
    PlanRequest request;
    request.goal = {5.0, 0.0, 0.0};
    // From rest: at most acc_lim_x * control period (0.1 s).
    PlanResult r = planner->Plan(request);
    EXPECT_NEAR(r.v, 0.05, 1e-12);
    EXPECT_FALSE(r.trajectory.empty());
    // The goal behind: it turns on the spot and says so.
    request.goal = {-5.0, 0.0, 0.0};
    r = planner->Plan(request);
    EXPECT_EQ(r.status, PlanStatus::kOk);
    EXPECT_NEAR(r.v, 0.0, 1e-12);
    EXPECT_GT(std::abs(r.omega), 0.0);
    EXPECT_THAT(r.reason, HasSubstr("turning"));
    // At the goal.
    request.goal = {0.1, 0.0, 0.0};
    r = planner->Plan(request);
    EXPECT_EQ(r.status, PlanStatus::kGoalReached);
    EXPECT_EQ(r.v, 0.0);
    EXPECT_EQ(r.omega, 0.0);
    // Not finite.
    request.goal = {std::nan(""), 0.0, 0.0};
    r = planner->Plan(request);
    EXPECT_EQ(r.status, PlanStatus::kFailed);
    EXPECT_EQ(r.v, 0.0);
    EXPECT_EQ(r.omega, 0.0);
  }
}

TEST(CrowdAgentPlannerTest, SectionsAreReadAndCheckedWithFileAndKey) {
  const PlannerParams params = ReadPlannerParams(
      YAML::Load(
          "orca: {time_horizon: 2, people_reciprocal: false, lookahead: 2}\n"
          "sf: {tau: 0.8, slow_for_bodies: false, strength: 3}\n"),
      "p.yaml");
  EXPECT_EQ(params.orca.time_horizon, 2.0);
  EXPECT_FALSE(params.orca.people_reciprocal);
  EXPECT_EQ(params.orca.lookahead, 2.0);
  EXPECT_EQ(params.sf.tau, 0.8);
  EXPECT_FALSE(params.sf.slow_for_bodies);
  EXPECT_EQ(params.sf.Interaction().strength, 3.0);
  auto error = [](const std::string& text) {
    try {
      ReadPlannerParams(YAML::Load(text), "p.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error("orca: {time_horizn: 2}"),
              HasSubstr("p.yaml: key 'orca.time_horizn': unknown key"));
  EXPECT_THAT(error("orca: {time_horizon: -1}"),
              HasSubstr("p.yaml: key 'orca.time_horizon'"));
  EXPECT_THAT(error("sf: {fov_deg: 400}"),
              HasSubstr("p.yaml: key 'sf.fov_deg'"));
}

}  // namespace
}  // namespace mpteb
