#include "planners/dwa_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "framework/geometry.h"
#include "glog/logging.h"
#include "planners/band_checks.h"

namespace mpteb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Rollouts never get more points than this, whatever the granularity.
constexpr int kMaxRolloutPoints = 2000;
// Longest time between rollout points, whatever the robot does: people
// move while the robot stands or turns (at 1.5 m/s they cross 0.15 m of a
// 1 m wide robot-person contact zone per step).
constexpr double kMaxRolloutTimeStep = 0.1;  // s

// `n` values evenly from lo to hi (hi alone when n == 1).
std::vector<double> Linspace(double lo, double hi, int n) {
  if (n <= 1 || hi - lo < 1e-12) return {hi};
  std::vector<double> values(n);
  for (int i = 0; i < n; ++i) values[i] = lo + (hi - lo) * i / (n - 1);
  return values;
}

// The dynamic window of a velocity: reachable within one period, inside the
// limits.  Clamping both ends keeps the window inside the limits even when
// the current velocity is outside them (the window then holds the limit).
void Window(double current, double acc, double period, double lo_limit,
            double hi_limit, double* lo, double* hi) {
  *lo = std::clamp(current - acc * period, lo_limit, hi_limit);
  *hi = std::clamp(current + acc * period, lo_limit, hi_limit);
}

// The value of [lo, hi] closest to `target`.
double Closest(double lo, double hi, double target) {
  return std::clamp(target, lo, hi);
}

}  // namespace

double DwaPlanner::MinVelocity() const {
  return config_.allow_backwards ? -robot_.max_vel_x_backwards : 0.0;
}

void DwaPlanner::DynamicWindow(const PlanRequest& request, double* v_lo,
                               double* v_hi, double* w_lo,
                               double* w_hi) const {
  Window(request.start_v, robot_.acc_lim_x, config_.sim_period, MinVelocity(),
         robot_.max_vel_x, v_lo, v_hi);
  Window(request.start_omega, robot_.acc_lim_theta, config_.sim_period,
         -robot_.max_vel_theta, robot_.max_vel_theta, w_lo, w_hi);
}

struct DwaPlanner::Rollout {
  double v = 0.0;
  double omega = 0.0;
  std::vector<TrajectoryPoint> points;
  double min_clearance = kInf;
  // Smallest clearance along the rollout's arc continued past sim_time up
  // to lookahead_distance of arc length (signed for circles).
  double lookahead_clearance = kInf;
};

DwaPlanner::DwaPlanner(const TebConfig& robot, const DwaConfig& config)
    : robot_(robot), config_(config) {
  CHECK_GT(config_.sim_time, 0.0);
  CHECK_GT(config_.sim_granularity, 0.0);
  CHECK_GT(config_.angular_sim_granularity, 0.0);
  CHECK_GE(config_.vx_samples, 1);
  CHECK_GE(config_.vth_samples, 1);
}

void DwaPlanner::Reset() {
  path_.clear();
  have_path_ = false;
}

double DwaPlanner::DistanceToPath(const Eigen::Vector2d& p) const {
  if (path_.empty()) return 0.0;
  if (path_.size() == 1) return (p - path_[0]).norm();
  double best = kInf;
  for (size_t i = 0; i + 1 < path_.size(); ++i) {
    best = std::min(
        best, PointSegmentDistance(p.x(), p.y(), path_[i].x(), path_[i].y(),
                                   path_[i + 1].x(), path_[i + 1].y()));
  }
  return best;
}

bool DwaPlanner::Simulate(const PlanRequest& request,
                          const Obstacles& obstacles, double v, double omega,
                          Rollout* rollout) const {
  rollout->v = v;
  rollout->omega = omega;
  rollout->points.clear();
  rollout->min_clearance = kInf;
  const double t_end = config_.sim_time;
  const int steps = std::clamp(
      static_cast<int>(std::ceil(std::max(
          std::abs(v) * t_end / config_.sim_granularity,
          std::max(std::abs(omega) * t_end / config_.angular_sim_granularity,
                   t_end / kMaxRolloutTimeStep)))),
      1, kMaxRolloutPoints);
  const double dt = t_end / steps;
  // A robot already closer than the margin (a person stepped into it) may
  // still move away: only getting closer than it is now is a collision.
  double start_clearance = kInf;
  for (const Obstacle& o : obstacles) {
    start_clearance =
        std::min(start_clearance,
                 robot_.footprint.Distance(request.start.x, request.start.y,
                                           request.start.theta, o));
  }
  const double threshold = std::min(config_.collision_margin, start_clearance);
  double x = request.start.x, y = request.start.y, theta = request.start.theta;
  rollout->points.reserve(steps + 1);
  rollout->points.push_back({0.0, x, y, theta, v, omega});
  for (int k = 1; k <= steps; ++k) {
    // Exact arc; the chord form stays exact as omega -> 0.
    const double dtheta = omega * dt;
    const double chord = std::abs(dtheta) > 1e-9
                             ? 2.0 * v / omega * std::sin(0.5 * dtheta)
                             : v * dt;
    x += chord * std::cos(theta + 0.5 * dtheta);
    y += chord * std::sin(theta + 0.5 * dtheta);
    theta = NormalizeAngle(theta + dtheta);
    const double t = k * dt;
    rollout->points.push_back({t, x, y, theta, v, omega});
    for (const Obstacle& o : obstacles) {
      const double c = robot_.footprint.Distance(x, y, theta, o, t);
      rollout->min_clearance = std::min(rollout->min_clearance, c);
      if (c < threshold) return false;
    }
  }
  // Continue the arc (same curvature) past the horizon: how close it would
  // come to the obstacles.  Signed for circles (people), so that bending
  // the arc away from someone straight ahead pays off continuously, long
  // before the bend is enough to clear them.  A rollout that barely moves
  // is continued straight ahead along its heading: scored as if it crept
  // on, standing still would otherwise escape the term and win whenever
  // every arc meets a wall within the look-ahead (measured: DWA stopped for
  // good at the turn of turn_right.yaml, heading at the corridor's wall).
  rollout->lookahead_clearance = rollout->min_clearance;
  const bool standing = std::abs(v) < 1e-3;
  const double speed = standing ? 1e-3 : std::abs(v);
  const double lookahead = config_.lookahead_distance;
  const double travelled = standing ? 0.0 : speed * t_end;
  if (travelled >= lookahead) return true;
  const double ds = config_.sim_granularity;
  const double direction = v >= 0.0 || standing ? 1.0 : -1.0;
  const double curvature = standing ? 0.0 : omega / v;
  for (double s = travelled; s < lookahead;) {
    const double previous = s;
    s = std::min(s + ds, lookahead);
    const double step = (s - previous) * direction;
    const double dtheta = curvature * step;
    x += step * std::cos(theta + 0.5 * dtheta);
    y += step * std::sin(theta + 0.5 * dtheta);
    theta = NormalizeAngle(theta + dtheta);
    const double t = standing ? t_end : s / speed;
    for (const Obstacle& o : obstacles) {
      rollout->lookahead_clearance =
          std::min(rollout->lookahead_clearance,
                   robot_.footprint.Distance(x, y, theta, o, t));
    }
  }
  return true;
}

double DwaPlanner::Score(const PlanRequest& /*request*/,
                         const Rollout& rollout) const {
  const TrajectoryPoint& end = rollout.points.back();
  const Eigen::Vector2d end_p(end.x, end.y);
  const Eigen::Vector2d goal = local_goal_;
  // The forward point aligns the heading with the path (ROS' alignment
  // cost); ROS turns it off near the goal, where it would keep the robot
  // from stopping on it.  The goal term uses the end point: with the
  // forward point, standing still short of the goal scored as well as
  // arriving.
  const double d = config_.forward_point_distance;
  const Eigen::Vector2d front =
      (end_p - goal).norm() > d
          ? Eigen::Vector2d(end_p + d * Eigen::Vector2d(std::cos(end.theta),
                                                        std::sin(end.theta)))
          : end_p;
  double obstacle_cost = 0.0;
  if (rollout.min_clearance < config_.obstacle_cost_range) {
    obstacle_cost = 1.0 / std::max(rollout.min_clearance, 1e-3) -
                    1.0 / config_.obstacle_cost_range;
  }
  return config_.path_distance_bias * DistanceToPath(front) +
         config_.goal_distance_bias * (end_p - goal).norm() +
         config_.occdist_scale * obstacle_cost +
         config_.lookahead_bias *
             std::max(0.0, config_.obstacle_cost_range -
                               rollout.lookahead_clearance) +
         config_.forward_velocity_bias * (1.0 - rollout.v / robot_.max_vel_x);
}

PlanResult DwaPlanner::RotateInPlace(const PlanRequest& request,
                                     const Obstacles& obstacles,
                                     double target_theta) const {
  PlanResult result;
  double v_lo, v_hi, w_lo, w_hi;
  DynamicWindow(request, &v_lo, &v_hi, &w_lo, &w_hi);
  const double error = NormalizeAngle(target_theta - request.start.theta);
  // The fastest turn that can still stop at the target angle.
  const double omega_target = std::copysign(
      std::min(robot_.max_vel_theta,
               std::sqrt(2.0 * robot_.acc_lim_theta * std::abs(error))),
      error);
  Rollout rollout;
  const double v = Closest(v_lo, v_hi, 0.0);
  const double omega = Closest(w_lo, w_hi, omega_target);
  if (!Simulate(request, obstacles, v, omega, &rollout)) {
    result.status = PlanStatus::kInfeasible;
    result.reason = "rotation in place collides";
    return result;
  }
  result.status = PlanStatus::kOk;
  result.v = v;
  result.omega = omega;
  result.trajectory = std::move(rollout.points);
  return result;
}

PlanResult DwaPlanner::Plan(const PlanRequest& request) {
  const auto started = std::chrono::steady_clock::now();
  auto finish = [&started](PlanResult result) {
    if (result.status != PlanStatus::kOk) {
      result.v = 0.0;
      result.omega = 0.0;
    }
    CHECK(std::isfinite(result.v) && std::isfinite(result.omega));
    result.solve_ms = std::chrono::duration<double, std::milli>(
                          std::chrono::steady_clock::now() - started)
                          .count();
    return result;
  };

  PlanResult result;
  const std::string invalid = ValidateRequest(request);
  if (!invalid.empty()) {
    result.status = PlanStatus::kFailed;
    result.reason = invalid;
    return finish(result);
  }

  // The reference path: the global plan, or the line from where this goal
  // was first asked for.
  if (request.global_plan.size() >= 2) {
    path_.clear();
    for (const Pose2d& p : request.global_plan) path_.push_back(p.position());
    have_path_ = false;
  } else if (!have_path_ ||
             (request.goal.position() - path_goal_.position()).norm() > 1e-6) {
    path_ = {request.start.position(), request.goal.position()};
    path_goal_ = request.goal;
    have_path_ = true;
  }

  Obstacles all = request.obstacles;
  AppendPeopleAsObstacles(request.people, &all);
  // Only obstacles the rollouts can come near (or be scored against).
  const double v_reach =
      std::max(robot_.max_vel_x, std::abs(request.start_v)) * config_.sim_time +
      robot_.footprint.CircumscribedRadius() +
      std::max(config_.obstacle_cost_range, config_.collision_margin);
  Obstacles obstacles;
  for (const Obstacle& o : all) {
    const double reach = v_reach + o.velocity.norm() * config_.sim_time;
    if (o.Distance(request.start.position()) <= reach) obstacles.push_back(o);
  }

  const Eigen::Vector2d to_goal =
      request.goal.position() - request.start.position();
  if (to_goal.norm() <= robot_.xy_goal_tolerance) {
    const double yaw_error =
        NormalizeAngle(request.goal.theta - request.start.theta);
    if (std::abs(yaw_error) <= robot_.yaw_goal_tolerance) {
      result.status = PlanStatus::kGoalReached;
      return finish(result);
    }
    result = RotateInPlace(request, obstacles, request.goal.theta);
    result.reason = result.status == PlanStatus::kOk
                        ? "rotating in place to the goal's yaw"
                        : result.reason;
    return finish(result);
  }
  // The local goal: along the global plan from the point closest to the
  // robot.
  local_goal_ = request.goal.position();
  if (request.global_plan.size() >= 2) {
    size_t closest = 0;
    for (size_t i = 1; i < path_.size(); ++i) {
      if ((path_[i] - request.start.position()).norm() <
          (path_[closest] - request.start.position()).norm()) {
        closest = i;
      }
    }
    double left = config_.local_goal_distance;
    local_goal_ = path_.back();
    Eigen::Vector2d from = request.start.position();
    for (size_t i = closest; i < path_.size(); ++i) {
      const double step = (path_[i] - from).norm();
      if (step >= left) {
        local_goal_ = from + left / step * (path_[i] - from);
        break;
      }
      left -= step;
      from = path_[i];
    }
  }
  const Eigen::Vector2d to_local = local_goal_ - request.start.position();
  const double bearing = std::atan2(to_local.y(), to_local.x());
  if (std::abs(NormalizeAngle(bearing - request.start.theta)) >
      config_.rotate_in_place_angle) {
    PlanResult rotation = RotateInPlace(request, obstacles, bearing);
    if (rotation.status == PlanStatus::kOk) {
      rotation.reason = "rotating in place toward the goal";
      return finish(rotation);
    }
    // A blocked rotation falls through to the ordinary sampling.
  }

  const double v_min = MinVelocity();
  double v_lo, v_hi, w_lo, w_hi;
  DynamicWindow(request, &v_lo, &v_hi, &w_lo, &w_hi);
  const std::vector<double> vs = Linspace(v_lo, v_hi, config_.vx_samples);
  std::vector<double> omegas = Linspace(w_lo, w_hi, config_.vth_samples);
  // Driving straight must be a candidate whenever it is reachable.
  if (w_lo <= 0.0 && w_hi >= 0.0 &&
      std::none_of(omegas.begin(), omegas.end(),
                   [](double w) { return w == 0.0; })) {
    omegas.push_back(0.0);
  }

  Rollout rollout, best;
  double best_score = kInf;
  int collisions = 0;
  for (double v : vs) {
    for (double omega : omegas) {
      if (!Simulate(request, obstacles, v, omega, &rollout)) {
        ++collisions;
        continue;
      }
      const double score = Score(request, rollout);
      if (score < best_score) {
        best_score = score;
        std::swap(best, rollout);
      }
    }
  }
  if (!std::isfinite(best_score)) {
    result.status = PlanStatus::kInfeasible;
    result.reason =
        "every one of the " + std::to_string(collisions) + " rollouts collides";
    return finish(result);
  }
  result.status = PlanStatus::kOk;
  result.v = std::clamp(best.v, v_min, robot_.max_vel_x);
  result.omega =
      std::clamp(best.omega, -robot_.max_vel_theta, robot_.max_vel_theta);
  result.total_cost = best_score;
  result.trajectory = std::move(best.points);
  return finish(result);
}

}  // namespace mpteb
