#include "sim/robot.h"

#include <algorithm>
#include <cmath>

#include "framework/geometry.h"
#include "glog/logging.h"

namespace mpteb {
namespace sim {
namespace {

double MoveToward(double current, double target, double max_step) {
  if (target > current + max_step) return current + max_step;
  if (target < current - max_step) return current - max_step;
  return target;
}

}  // namespace

Eigen::Vector2d RobotState::velocity() const {
  return Eigen::Vector2d(v * std::cos(theta), v * std::sin(theta));
}

Robot::Robot(const RobotOptions& options, const RobotState& start)
    : options_(options), state_(start) {
  CHECK_GT(options_.dt, 0.0);
  CHECK_GT(options_.radius, 0.0);
  CHECK_GT(options_.wheel_base, 0.0);
  CHECK_LE(options_.min_v, options_.max_v);
  CHECK_GE(options_.max_omega, 0.0);
  CHECK_GT(options_.max_acc, 0.0);
  CHECK_GT(options_.max_acc_omega, 0.0);
  CHECK_GT(options_.max_wheel_speed, 0.0);
}

void Robot::Step(double cmd_v, double cmd_omega) {
  CHECK(std::isfinite(cmd_v) && std::isfinite(cmd_omega))
      << "non-finite command " << cmd_v << ", " << cmd_omega;
  const double dt = options_.dt;
  const double target_v = std::clamp(cmd_v, options_.min_v, options_.max_v);
  const double target_omega =
      std::clamp(cmd_omega, -options_.max_omega, options_.max_omega);
  double v = MoveToward(state_.v, target_v, options_.max_acc * dt);
  double omega =
      MoveToward(state_.omega, target_omega, options_.max_acc_omega * dt);
  // Eq. 9: wheel speeds v +/- L * omega / 2.
  const double half = 0.5 * options_.wheel_base * std::abs(omega);
  const double fastest = std::abs(v) + half;
  if (fastest > options_.max_wheel_speed) {
    const double scale = options_.max_wheel_speed / fastest;
    v *= scale;
    omega *= scale;
  }
  state_ = IntegrateArc(state_, v, omega, dt);
}

double Robot::left_wheel_speed() const {
  return state_.v - 0.5 * options_.wheel_base * state_.omega;
}

double Robot::right_wheel_speed() const {
  return state_.v + 0.5 * options_.wheel_base * state_.omega;
}

RobotState IntegrateArc(const RobotState& state, double v, double omega,
                        double dt) {
  RobotState next = state;
  next.v = v;
  next.omega = omega;
  const double theta1 = state.theta + omega * dt;
  // The exact arc, written with sin(a) - sin(b) = 2 cos((a+b)/2) sin((a-b)/2)
  // so that it stays accurate as omega -> 0 (r = v / omega would cancel).
  const double half = 0.5 * omega * dt;
  const double sinc = std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0
                                            : std::sin(half) / half;
  const double mid = state.theta + half;
  next.x += v * dt * sinc * std::cos(mid);
  next.y += v * dt * sinc * std::sin(mid);
  next.theta = NormalizeAngle(theta1);
  return next;
}

}  // namespace sim
}  // namespace mpteb
