#include "edges/edge_priority_side.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "Eigen/Core"
#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

PrioritySideParams LeftHandTraffic() {
  PrioritySideParams params;
  params.side = -1;
  return params;
}

// The person's lateral offset in the robot frame, the paper's e_pri (or
// across params.frame_heading when it is finite).
double Lateral(const double* pose, const double* human,
               const PrioritySideParams& params = PrioritySideParams()) {
  const double heading =
      std::isfinite(params.frame_heading) ? params.frame_heading : pose[2];
  return std::cos(heading) * (human[1] - pose[1]) -
         std::sin(heading) * (human[0] - pose[0]);
}

// Autodiff against numeric differences at 200 random points, away from the
// hinge's kinks.
::testing::AssertionResult JacobiansMatch(const PrioritySideParams& params,
                                          unsigned seed) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>();
  VertexHuman* human = graph.AddVertex<VertexHuman>();
  EdgePrioritySide edge(pose, human, params);
  const double cap = 2.0 * params.margin;
  const double b = 0.25 * cap;
  return testing::JacobiansMatchNumericAtRandomPoints(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SampleAll(v, rng);
      },
      [&](const EdgeBase& e) {
        return testing::StencilStaysInOneRegion(e, [&](const EdgeBase& x) {
          const double u = params.margin -
                           params.side * Lateral(x.vertex(0)->data(),
                                                 x.vertex(1)->data(), params);
          return std::vector<int>{testing::Side(u, 0.0),
                                  testing::Side(u, cap - b),
                                  testing::Side(u, cap + b)};
        });
      },
      200, seed);
}

TEST(EdgePrioritySide, ZeroWithThePersonOnThePassingSide) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  // Right-hand traffic: the person 1.0 m to the robot's left (> margin 0.8).
  VertexHuman* human = graph.AddVertex<VertexHuman>(2.0, 1.0, 3, 0.8);
  EdgePrioritySide edge(pose, human, PrioritySideParams());
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  // Far to the left: still zero.
  human->set_estimate({2.0, 5.0});
  EXPECT_TRUE(testing::ErrorIsZero(edge));
}

TEST(EdgePrioritySide, HandComputed) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  VertexHuman* human = graph.AddVertex<VertexHuman>(1.0, 0.2, 0, 1.0);
  EdgePrioritySide edge(pose, human, PrioritySideParams());
  // Robot at the origin facing +x, person at (1.0, 0.2): lateral
  // = cos 0 * 0.2 - sin 0 * 1.0 = 0.2 (left, too close to the middle):
  // e = 0.8 - 0.2 = 0.6.
  EXPECT_TRUE(testing::ErrorNear(edge, {0.6}, 1e-12));
  // Robot at (1, 1) facing +y, person at (0.8, 2.0): lateral
  // = cos(pi/2) * 1.0 - sin(pi/2) * (0.8 - 1) = 0.2, e = 0.6 again.
  pose->Set(1.0, 1.0, M_PI / 2.0);
  human->set_estimate({0.8, 2.0});
  EXPECT_TRUE(testing::ErrorNear(edge, {0.6}, 1e-12));
  // Person right ahead (lateral 0): e = margin.
  pose->Set(0.0, 0.0, 0.0);
  human->set_estimate({1.5, 0.0});
  EXPECT_TRUE(testing::ErrorNear(edge, {0.8}, 1e-12));
  // On the wrong side by 0.3 (lateral -0.3): e = 1.1 < cap - b = 1.2,
  // still the plain hinge.
  human->set_estimate({1.5, -0.3});
  EXPECT_TRUE(testing::ErrorNear(edge, {1.1}, 1e-12));
  // lateral -1.0: u = 1.8, in the rounded corner [1.2, 2.0] of the cap
  // (cap 1.6, b 0.4): e = 1.8 - (1.8 - 1.2)^2 / (4 * 0.4) = 1.575.
  human->set_estimate({1.5, -1.0});
  EXPECT_TRUE(testing::ErrorNear(edge, {1.575}, 1e-12));
  // lateral -3: u = 3.8 >= 2.0, e = cap = 1.6.
  human->set_estimate({1.5, -3.0});
  EXPECT_TRUE(testing::ErrorNear(edge, {1.6}, 0.0));
}

TEST(EdgePrioritySide, SideParameterFlipsTheSide) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  VertexHuman* human = graph.AddVertex<VertexHuman>(1.5, 1.0, 0, 1.0);
  EdgePrioritySide right(pose, human, PrioritySideParams());
  EdgePrioritySide left(pose, human, LeftHandTraffic());
  // Person 1.0 m on the left: right-hand traffic is happy, left-hand
  // traffic wants them on the right (u = 0.8 + 1.0 = 1.8 -> 1.575).
  EXPECT_TRUE(testing::ErrorIsZero(right));
  EXPECT_TRUE(testing::ErrorNear(left, {1.575}, 1e-12));
  // Mirrored geometry: mirrored answers.
  human->set_estimate({1.5, -1.0});
  EXPECT_TRUE(testing::ErrorIsZero(left));
  EXPECT_TRUE(testing::ErrorNear(right, {1.575}, 1e-12));
  // Person 0.2 m on the right: right-hand traffic 0.8 + 0.2, left-hand
  // 0.8 - 0.2.
  human->set_estimate({1.5, -0.2});
  EXPECT_TRUE(testing::ErrorNear(right, {1.0}, 1e-12));
  EXPECT_TRUE(testing::ErrorNear(left, {0.6}, 1e-12));
}

TEST(EdgePrioritySide, BoundedMonotoneAndContinuous) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  VertexHuman* human = graph.AddVertex<VertexHuman>(1.0, 0.0, 0, 1.0);
  EdgePrioritySide edge(pose, human, PrioritySideParams());
  // Sweep the person from 5 m right to 5 m left: the error never exceeds
  // the cap, never grows as the person moves left, and has no jumps (the
  // largest slope is 1, so a step of 1e-3 moves it by at most 1e-3).
  double previous = std::numeric_limits<double>::infinity();
  for (double lateral = -5.0; lateral <= 5.0; lateral += 1e-3) {
    human->set_estimate({1.0, lateral});
    const double e = edge.ComputeError()[0];
    EXPECT_LE(e, 1.6) << lateral;
    EXPECT_GE(e, 0.0) << lateral;
    EXPECT_LE(e, previous + 1e-15) << lateral;
    if (std::isfinite(previous)) {
      EXPECT_LE(previous - e, 1e-3 + 1e-12) << lateral;
    }
    previous = e;
  }
}

TEST(EdgePrioritySide, JacobianMatchesNumeric) {
  unsigned seed = 520;
  for (const PrioritySideParams& params :
       {PrioritySideParams(), LeftHandTraffic()}) {
    EXPECT_TRUE(JacobiansMatch(params, ++seed)) << "side " << params.side;
  }
}

TEST(EdgePrioritySide, FiniteAtDegenerateInputs) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(1.0, 1.0, M_PI);
  VertexHuman* human = graph.AddVertex<VertexHuman>(1.0, 1.0, 0, 1.0);
  EdgePrioritySide edge(pose, human, PrioritySideParams());
  // The robot on the person: lateral 0, e = margin.
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorNear(edge, {0.8}, 1e-12));
  // Heading at +pi and -pi: the same error.  Person at (0, 0.9) seen facing
  // -x: lateral = cos(pi) (0.9 - 1) - sin(pi) (0 - 1) = 0.1, e = 0.7.
  human->set_estimate({0.0, 0.9});
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorNear(edge, {0.7}, 1e-12));
  pose->set_estimate({1.0, 1.0, -M_PI});
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorNear(edge, {0.7}, 1e-12));
  // Saturated: finite, zero Jacobian.
  human->set_estimate({0.0, 10.0});
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorNear(edge, {1.6}, 0.0));
}

// frame_heading: the lateral offset across a fixed heading, whatever the
// pose's theta.
PrioritySideParams FixedFrame(double heading) {
  PrioritySideParams params;
  params.frame_heading = heading;
  return params;
}

TEST(EdgePrioritySide, FixedFrameIgnoresTheHeading) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  VertexHuman* human = graph.AddVertex<VertexHuman>(1.0, 0.2, 0, 1.0);
  EdgePrioritySide edge(pose, human, FixedFrame(0.0));
  // Across +x, person at (1.0, 0.2): lateral 0.2, e = 0.6 for every theta
  // (with theta 0.7 the robot frame would give cos 0.7 * 0.2 - sin 0.7 * 1
  // = -0.49, on the wrong side).
  for (double theta : {0.0, 0.7, -1.2, M_PI}) {
    pose->Set(0.0, 0.0, theta);
    EXPECT_TRUE(testing::ErrorNear(edge, {0.6}, 1e-12)) << theta;
  }
  // Across +y (frame pi/2), robot at (1, 1), person at (0.8, 2.0): lateral
  // = cos(pi/2) * 1.0 - sin(pi/2) * (0.8 - 1) = 0.2, e = 0.6.
  EdgePrioritySide up(pose, human, FixedFrame(M_PI / 2.0));
  pose->Set(1.0, 1.0, -0.4);
  human->set_estimate({0.8, 2.0});
  EXPECT_TRUE(testing::ErrorNear(up, {0.6}, 1e-12));
  // Person 1.0 m to the left across the fixed heading: zero, although the
  // robot turned so that, in its own frame, they would be on its right.
  pose->Set(0.0, 0.0, 1.2);
  human->set_estimate({2.0, 1.0});
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  EdgePrioritySide robot_frame(pose, human, PrioritySideParams());
  EXPECT_GT(robot_frame.ComputeError()[0], 0.8);
}

TEST(EdgePrioritySide, FixedFrameJacobianMatchesNumeric) {
  unsigned seed = 620;
  // Not 0 or pi: there sin(heading) is ~1e-16, which the relative check
  // compares against numeric noise.
  for (double heading : {0.3, 2.5, -3.0}) {
    EXPECT_TRUE(JacobiansMatch(FixedFrame(heading), ++seed))
        << "heading " << heading;
  }
}

TEST(EdgePrioritySide, FixedFrameFiniteAtDegenerateInputs) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(1.0, 1.0, M_PI);
  VertexHuman* human = graph.AddVertex<VertexHuman>(1.0, 1.0, 0, 1.0);
  EdgePrioritySide edge(pose, human, FixedFrame(M_PI));
  // The robot on the person: lateral 0, e = margin.
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorNear(edge, {0.8}, 1e-12));
  // Saturated: finite.
  human->set_estimate({0.0, 10.0});
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorNear(edge, {1.6}, 0.0));
}

TEST(EdgePrioritySide, BadParametersAreProgrammerErrors) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>();
  VertexHuman* human = graph.AddVertex<VertexHuman>();
  PrioritySideParams no_side;
  no_side.side = 0;
  EXPECT_DEATH(EdgePrioritySide(pose, human, no_side), "side");
  PrioritySideParams no_margin;
  no_margin.margin = 0.0;
  EXPECT_DEATH(EdgePrioritySide(pose, human, no_margin), "margin");
  EXPECT_DEATH(
      EdgePrioritySide(pose, human,
                       FixedFrame(std::numeric_limits<double>::infinity())),
      "frame_heading");
}

// PriorityApplies: robot at the origin facing +x driving at 0.5 m/s.
Eigen::Vector3d Robot() { return {0.0, 0.0, 0.0}; }
Eigen::Vector2d RobotVelocity() { return {0.5, 0.0}; }

TEST(PriorityApplies, OncomingPersonAhead) {
  const PrioritySideParams params;
  // 2 m ahead, 0.3 m to the left, walking straight at the robot.
  EXPECT_TRUE(PriorityApplies(Robot(), RobotVelocity(), {2.0, 0.3}, {-1.0, 0.0},
                              params));
  // 45 degrees off the reversed heading (within 60): oncoming.
  EXPECT_TRUE(PriorityApplies(Robot(), RobotVelocity(), {2.0, -0.5},
                              {-0.7, 0.7}, params));
  // At exactly the range.
  EXPECT_TRUE(PriorityApplies(Robot(), RobotVelocity(), {4.0, 0.0}, {-1.0, 0.0},
                              params));
  // A standing robot (zero velocity) is gated on its heading.
  EXPECT_TRUE(PriorityApplies(Robot(), Eigen::Vector2d::Zero(), {2.0, 0.3},
                              {-1.0, 0.0}, params));
}

TEST(PriorityApplies, NotForPeopleBehind) {
  const PrioritySideParams params;
  // Behind the robot, walking in -x (away from it, oncoming in direction).
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {-2.0, 0.3},
                               {-1.0, 0.0}, params));
  // Abreast (longitudinal 0).
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {0.0, 1.0},
                               {-1.0, 0.0}, params));
}

TEST(PriorityApplies, NotForPeopleWalkingTheSameWayOrAcross) {
  const PrioritySideParams params;
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {2.0, 0.3}, {1.0, 0.0},
                               params));
  // Crossing at 90 degrees.
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {2.0, 0.3}, {0.0, 1.0},
                               params));
  // 70 degrees off the reversed heading (outside 60).
  const double a = M_PI - 70.0 * M_PI / 180.0;
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {2.0, 0.3},
                               {std::cos(a), std::sin(a)}, params));
  // Standing (speed below min_person_speed).
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {2.0, 0.3},
                               {-0.05, 0.0}, params));
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {2.0, 0.3},
                               Eigen::Vector2d::Zero(), params));
}

TEST(PriorityApplies, NotOutOfRange) {
  PrioritySideParams params;
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {4.5, 0.0},
                               {-1.0, 0.0}, params));
  params.range = 5.0;
  EXPECT_TRUE(PriorityApplies(Robot(), RobotVelocity(), {4.5, 0.0}, {-1.0, 0.0},
                              params));
}

TEST(PriorityApplies, FollowsTheHeadingAcrossTheWrap) {
  const PrioritySideParams params;
  // Robot at (1, 1) facing -x, at +pi and -pi; the person 2 m ahead of it
  // walking in +x towards it.
  for (double theta : {M_PI, -M_PI}) {
    const Eigen::Vector3d robot(1.0, 1.0, theta);
    EXPECT_TRUE(
        PriorityApplies(robot, {-0.5, 0.0}, {-1.0, 1.2}, {1.0, 0.0}, params))
        << theta;
    EXPECT_FALSE(
        PriorityApplies(robot, {-0.5, 0.0}, {3.0, 1.2}, {1.0, 0.0}, params))
        << theta;
  }
}

TEST(PriorityApplies, NotWhileReversingOrForNonFiniteInputs) {
  const PrioritySideParams params;
  EXPECT_FALSE(
      PriorityApplies(Robot(), {-0.5, 0.0}, {2.0, 0.3}, {-1.0, 0.0}, params));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {nan, 0.3},
                               {-1.0, 0.0}, params));
  EXPECT_FALSE(PriorityApplies(Robot(), RobotVelocity(), {2.0, 0.3}, {nan, 0.0},
                               params));
  // while_reversing: a backing robot still meets the people ahead of it
  // (and its velocity is not read).
  PrioritySideParams reversing;
  reversing.while_reversing = true;
  EXPECT_TRUE(PriorityApplies(Robot(), {-0.5, 0.0}, {2.0, 0.3}, {-1.0, 0.0},
                              reversing));
  EXPECT_TRUE(
      PriorityApplies(Robot(), {nan, 0.0}, {2.0, 0.3}, {-1.0, 0.0}, reversing));
  EXPECT_FALSE(PriorityApplies(Robot(), {-0.5, 0.0}, {-2.0, 0.3}, {1.0, 0.0},
                               reversing));
  PrioritySideParams bad;
  bad.side = 0;
  EXPECT_DEATH(
      PriorityApplies(Robot(), RobotVelocity(), {2.0, 0.3}, {-1.0, 0.0}, bad),
      "side");
}

}  // namespace
}  // namespace mpteb
