#include "sim/robot.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"

namespace mpteb {
namespace sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

RobotOptions Unlimited() {
  RobotOptions o;
  o.max_acc = kInf;
  o.max_acc_omega = kInf;
  o.max_v = 2.0;
  o.max_omega = 2.0;
  o.dt = 0.05;
  return o;
}

TEST(RobotTest, StraightLineMatchesClosedForm) {
  Robot robot(Unlimited(), RobotState{1.0, -2.0, M_PI / 6, 0.0, 0.0});
  for (int k = 0; k < 100; ++k) robot.Step(0.8, 0.0);
  const double distance = 0.8 * 100 * 0.05;
  EXPECT_NEAR(robot.state().x, 1.0 + distance * std::cos(M_PI / 6), 1e-12);
  EXPECT_NEAR(robot.state().y, -2.0 + distance * std::sin(M_PI / 6), 1e-12);
  EXPECT_NEAR(robot.state().theta, M_PI / 6, 1e-12);
  EXPECT_DOUBLE_EQ(robot.state().v, 0.8);
}

TEST(RobotTest, ConstantCommandDrivesCircleOfRadiusVOverOmega) {
  const double v = 0.6;
  const double omega = 0.4;
  const double radius = v / omega;  // 1.5 m
  Robot robot(Unlimited());
  const Eigen::Vector2d centre(0.0, radius);  // left of the start, heading +x
  for (int k = 1; k <= 400; ++k) {
    robot.Step(v, omega);
    const double t = k * 0.05;
    EXPECT_NEAR((robot.state().position() - centre).norm(), radius, 1e-9);
    EXPECT_NEAR(robot.state().x, radius * std::sin(omega * t), 1e-9);
    EXPECT_NEAR(robot.state().y, radius * (1.0 - std::cos(omega * t)), 1e-9);
  }
  // Eq. 9: wheel speeds v -/+ L omega / 2.
  EXPECT_NEAR(robot.left_wheel_speed(), v - 0.5 * 0.16 * omega, 1e-12);
  EXPECT_NEAR(robot.right_wheel_speed(), v + 0.5 * 0.16 * omega, 1e-12);
}

TEST(RobotTest, VelocityAndAccelerationLimits) {
  RobotOptions o;  // max_v 1.0, max_omega 0.5, max_acc 0.5, max_acc_omega 0.5
  Robot robot(o);
  robot.Step(5.0, 5.0);
  EXPECT_NEAR(robot.state().v, 0.5 * 0.05, 1e-12);
  EXPECT_NEAR(robot.state().omega, 0.5 * 0.05, 1e-12);
  for (int k = 1; k < 20; ++k) robot.Step(5.0, 5.0);  // 1 s from rest
  EXPECT_NEAR(robot.state().v, 0.5, 1e-12);
  EXPECT_NEAR(robot.state().omega, 0.5, 1e-12);
  for (int k = 0; k < 40; ++k) robot.Step(5.0, 5.0);
  EXPECT_NEAR(robot.state().v, 1.0, 1e-12);   // max_v
  EXPECT_NEAR(robot.state().omega, 0.5, 1e-12);  // max_omega
  robot.Step(-1.0, 0.0);  // min_v = 0: no reversing, decelerates
  EXPECT_NEAR(robot.state().v, 1.0 - 0.025, 1e-12);
}

TEST(RobotTest, WheelSpeedLimitKeepsCurvature) {
  RobotOptions o = Unlimited();
  o.max_wheel_speed = 0.5;
  o.wheel_base = 0.2;
  Robot robot(o);
  robot.Step(0.5, 1.0);  // right wheel would be 0.6
  const double scale = 0.5 / 0.6;
  EXPECT_NEAR(robot.state().v, 0.5 * scale, 1e-12);
  EXPECT_NEAR(robot.state().omega, 1.0 * scale, 1e-12);
  EXPECT_NEAR(robot.right_wheel_speed(), 0.5, 1e-12);
}

TEST(RobotTest, ArcIsContinuousAtZeroOmega) {
  const RobotState s{0.0, 0.0, 0.3, 0.0, 0.0};
  const RobotState a = IntegrateArc(s, 1.0, 1e-10, 0.1);
  const RobotState b = IntegrateArc(s, 1.0, 2e-9, 0.1);
  EXPECT_NEAR(a.x, b.x, 1e-10);
  EXPECT_NEAR(a.y, b.y, 1e-10);
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
