#ifndef MPTEB_SIM_ROBOT_H_
#define MPTEB_SIM_ROBOT_H_

// Differential-drive robot (the paper's eq. 9): wheel speeds
// v_r,l = v +/- L * omega / 2, integrated exactly along arcs at a fixed step.

#include <limits>

#include "Eigen/Core"

namespace mpteb {
namespace sim {

struct RobotState {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double v = 0.0;      // m/s, forward
  double omega = 0.0;  // rad/s, counter-clockwise
  Eigen::Vector2d position() const { return Eigen::Vector2d(x, y); }
  // World-frame velocity.
  Eigen::Vector2d velocity() const;
};

struct RobotOptions {
  double radius = 0.2;       // footprint circle, m
  double wheel_base = 0.16;  // L, m (TurtleBot3 Burger)
  double max_v = 1.0;        // m/s (the paper's set-up)
  double min_v = 0.0;        // m/s; negative allows driving backwards
  double max_omega = 0.5;    // rad/s (the paper's set-up)
  double max_acc = 0.5;      // m/s^2; infinity: no limit
  double max_acc_omega = 0.5;  // rad/s^2; infinity: no limit
  // Per wheel, m/s; when a wheel would exceed it, v and omega are scaled
  // down together so that the curvature is kept.
  double max_wheel_speed = std::numeric_limits<double>::infinity();
  double dt = 0.05;  // integration step, s
};

class Robot {
 public:
  explicit Robot(const RobotOptions& options, const RobotState& start = {});

  // One integration step of options().dt with the command held: the
  // command is clamped to the velocity limits, the velocities move toward it
  // within the acceleration limits, the wheel-speed limit is applied, then
  // the pose follows the exact arc of the resulting (v, omega).
  void Step(double cmd_v, double cmd_omega);

  const RobotState& state() const { return state_; }
  void set_state(const RobotState& state) { state_ = state; }
  const RobotOptions& options() const { return options_; }
  // Wheel speeds of eq. 9 for the current state, m/s.
  double left_wheel_speed() const;
  double right_wheel_speed() const;

 private:
  RobotOptions options_;
  RobotState state_;
};

// Exact pose after moving `dt` with constant (v, omega) from `state`.
RobotState IntegrateArc(const RobotState& state, double v, double omega,
                        double dt);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_ROBOT_H_
