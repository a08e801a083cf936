#include "planners/evasion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glog/logging.h"

namespace mpteb {
namespace {

// Rollout step (s): the control period of a 10 Hz robot.
constexpr double kStep = 0.1;
// A rollout closer than this to a static obstacle is refused (m): evasion
// happens where the band found no room, so teb's min_obstacle_dist would
// leave nothing to choose from.
constexpr double kObstacleClearance = 0.05;
// Slower than this the robot moves toward nobody (m/s).
constexpr double kStillSpeed = 0.01;

}  // namespace

double RolloutClearance(const PlanRequest& request, const TebConfig& robot,
                        double v, double omega, double horizon,
                        int* nearest_person,
                        std::vector<TrajectoryPoint>* rollout, double margin,
                        bool* approaches) {
  CHECK_GT(robot.acc_lim_x, 0.0);
  CHECK_GT(robot.acc_lim_theta, 0.0);
  CHECK_GE(horizon, 0.0);
  if (nearest_person != nullptr) *nearest_person = -1;
  if (rollout != nullptr) rollout->clear();
  if (approaches != nullptr) *approaches = false;
  double x = request.start.x;
  double y = request.start.y;
  double theta = request.start.theta;
  double u = request.start_v;
  double w = request.start_omega;
  double clearance = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t <= horizon + 1e-9; t += kStep) {
    if (rollout != nullptr) rollout->push_back({t, x, y, theta, u, w});
    for (const Obstacle& o : request.obstacles) {
      if (o.IsDynamic()) continue;
      if (robot.footprint.Distance(x, y, theta, o) < kObstacleClearance) {
        return -1.0;
      }
    }
    for (const PredictedPerson& p : request.people) {
      const Eigen::Vector2d q = p.position + t * p.velocity;
      const double d = robot.footprint.Distance(
          x, y, theta, Obstacle::Circle(q.x(), q.y(), p.radius));
      if (d < clearance) {
        clearance = d;
        if (nearest_person != nullptr) *nearest_person = p.id;
      }
      if (approaches != nullptr && d < margin) {
        // Speeds toward each other along the line of centres, as
        // sim/metrics.h's fault rule reads them.
        const Eigen::Vector2d line = q - Eigen::Vector2d(x, y);
        const double length = line.norm();
        const Eigen::Vector2d n =
            length > 1e-9 ? Eigen::Vector2d(line / length)
                          : Eigen::Vector2d(std::cos(theta), std::sin(theta));
        const double robot_speed =
            u * (std::cos(theta) * n.x() + std::sin(theta) * n.y());
        const double person_speed = -p.velocity.dot(n);
        if (robot_speed > kStillSpeed && robot_speed >= person_speed) {
          *approaches = true;
        }
      }
    }
    u += std::clamp(v - u, -robot.acc_lim_x * kStep, robot.acc_lim_x * kStep);
    w += std::clamp(omega - w, -robot.acc_lim_theta * kStep,
                    robot.acc_lim_theta * kStep);
    x += u * kStep * std::cos(theta + 0.5 * w * kStep);
    y += u * kStep * std::sin(theta + 0.5 * w * kStep);
    theta += w * kStep;
  }
  return clearance;
}

Evasion Evade(const PlanRequest& request, const TebConfig& robot,
              const EvasionParams& params) {
  CHECK_GE(params.speed_steps, 1);
  CHECK_GE(params.turn_steps, 1);
  Evasion e;
  int person = -1;
  e.standing_clearance =
      RolloutClearance(request, robot, 0.0, 0.0, params.horizon, &person);
  e.person_id = person;
  if (request.people.empty() || e.standing_clearance >= params.margin) {
    return e;
  }
  double best = e.standing_clearance + params.min_gain;
  const double v_min = -robot.max_vel_x_backwards;
  const double v_max = robot.max_vel_x;
  for (int i = 0; i <= params.speed_steps; ++i) {
    const double v = v_min + (v_max - v_min) * i / params.speed_steps;
    for (int j = 0; j <= params.turn_steps; ++j) {
      const double omega =
          robot.max_vel_theta * (2.0 * j / params.turn_steps - 1.0);
      bool approaches = false;
      const double c =
          RolloutClearance(request, robot, v, omega, params.horizon, nullptr,
                           nullptr, params.margin, &approaches);
      if (!approaches && c > best) {
        best = c;
        e.evade = true;
        e.v = v;
        e.omega = omega;
      }
    }
  }
  if (e.evade) {
    e.clearance = RolloutClearance(request, robot, e.v, e.omega, params.horizon,
                                   nullptr, &e.rollout);
  }
  return e;
}

}  // namespace mpteb
