#include "planners/braking_check.h"

#include <algorithm>
#include <cmath>

#include "glog/logging.h"

namespace mpteb {
namespace {

// Integration step of the braking rollout (s): at 1 m/s the robot moves
// 5 cm per step, a sixth of a person's radius.
constexpr double kStep = 0.05;
// The robot moves toward a person when faster than this along the line of
// centres (m/s), sim/metrics.h's kStillSpeed: standing or turning on the
// spot is never moving toward anyone.
constexpr double kApproachSpeed = 0.01;

const char* Bearing(const Pose2d& robot, const Eigen::Vector2d& p) {
  const double angle = std::remainder(
      std::atan2(p.y() - robot.y, p.x() - robot.x) - robot.theta, 2.0 * M_PI);
  const double a = std::abs(angle);
  if (a <= M_PI / 4.0) return "ahead";
  if (a >= 3.0 * M_PI / 4.0) return "behind";
  return angle > 0.0 ? "to the left" : "to the right";
}

}  // namespace

bool CommandCanBrake(const Pose2d& start, double start_v, double v,
                     double omega, const std::vector<PredictedPerson>& people,
                     const BrakingCheckParams& params, int* first_person) {
  CHECK_GT(params.acc_lim_x, 0.0);
  CHECK_GE(params.period, 0.0);
  CHECK_GE(params.robot_radius, 0.0);
  CHECK(std::isfinite(start_v) && std::isfinite(v) && std::isfinite(omega));
  if (first_person != nullptr) *first_person = -1;
  // The arc's curvature, kept while braking; a command without speed has
  // none (turning on the spot does not move the robot).
  const double curvature = std::abs(v) > 1e-9 ? omega / v : 0.0;
  const double dv = params.acc_lim_x * kStep;
  const double end_time =
      params.period +
      (std::max(std::abs(start_v), std::abs(v)) + dv) / params.acc_lim_x +
      kStep;
  double x = start.x;
  double y = start.y;
  double theta = start.theta;
  double u = start_v;
  for (double t = 0.0; t <= end_time; t += kStep) {
    // The speed over this step: toward the command for a period, then to 0.
    const double target = t < params.period ? v : 0.0;
    u += std::clamp(target - u, -dv, dv);
    if (t >= params.period && std::abs(u) < 1e-9) break;
    const Eigen::Vector2d heading(std::cos(theta), std::sin(theta));
    const Eigen::Vector2d robot(x, y);
    for (const PredictedPerson& person : people) {
      // The person walks on at most at their current velocity and may stop
      // at any moment, so by now they are somewhere on the segment from
      // where they are to where constant velocity takes them (people stop
      // and turn: a crossing person who stops in the robot's lane was the
      // case that constant velocity alone let through), but not past the
      // robot if their line runs through it: they would touch it first.
      const double contact = params.robot_radius + person.radius;
      const Eigen::Vector2d walked = t * person.velocity;
      const Eigen::Vector2d rel = robot - person.position;
      const double length2 = walked.squaredNorm();
      double s = 0.0;
      if (length2 > 1e-12) {
        const double foot = rel.dot(walked) / length2;
        const double lateral2 =
            std::max(0.0, rel.squaredNorm() - foot * foot * length2);
        double reach = 1.0;
        if (lateral2 < contact * contact) {
          reach = foot - std::sqrt((contact * contact - lateral2) / length2);
        }
        s = std::clamp(foot, 0.0, std::clamp(reach, 0.0, 1.0));
      }
      const Eigen::Vector2d d = person.position + s * walked - robot;
      const double distance = d.norm();
      if (distance >= contact + params.margin) {
        continue;
      }
      if (distance < 1e-9 || u * heading.dot(d) / distance > kApproachSpeed) {
        if (first_person != nullptr) *first_person = person.id;
        return false;
      }
    }
    // Midpoint heading over the step.
    const double turn = curvature * u * kStep;
    x += u * kStep * std::cos(theta + 0.5 * turn);
    y += u * kStep * std::sin(theta + 0.5 * turn);
    theta += turn;
  }
  return true;
}

BrakingLimit LimitForBraking(const Pose2d& start, double start_v, double v,
                             double omega,
                             const std::vector<PredictedPerson>& people,
                             const BrakingCheckParams& params) {
  CHECK_GE(params.steps, 1);
  BrakingLimit limit;
  int person = -1;
  if (CommandCanBrake(start, start_v, v, omega, people, params, &person)) {
    limit.v = v;
    limit.omega = omega;
    return limit;
  }
  limit.person_id = person;
  for (const PredictedPerson& p : people) {
    if (p.id != person) continue;
    limit.distance = (p.position - start.position()).norm();
    limit.bearing = Bearing(start, p.position);
    break;
  }
  for (int i = 1; i < params.steps; ++i) {
    const double scale = 1.0 - static_cast<double>(i) / params.steps;
    if (CommandCanBrake(start, start_v, scale * v, scale * omega, people,
                        params)) {
      limit.v = scale * v;
      limit.omega = scale * omega;
      return limit;
    }
  }
  limit.v = 0.0;
  limit.omega = 0.0;
  return limit;
}

}  // namespace mpteb
