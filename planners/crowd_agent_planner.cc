#include "planners/crowd_agent_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "agents/social_force.h"
#include "framework/geometry.h"

namespace mpteb {
namespace {

double WrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

bool Finite(const Pose2d& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// The planned trajectory shown for a crowd baseline: the command held for
// this long, on exact arcs.
constexpr double kRolloutTime = 2.0;  // s
constexpr double kRolloutStep = 0.1;  // s

// Below this speed the model holds the robot (m/s).
constexpr double kHeld = 0.02;

}  // namespace

CrowdAgentPlanner::CrowdAgentPlanner(const TebConfig& robot,
                                     const AgentTrackingConfig& tracking)
    : robot_(robot),
      tracking_(tracking),
      radius_(robot.footprint.CircumscribedRadius()) {}

Eigen::Vector2d CrowdAgentPlanner::LookaheadPoint(
    const PlanRequest& request) const {
  const Eigen::Vector2d here = request.start.position();
  const std::vector<Pose2d>& plan = request.global_plan;
  if (plan.empty()) return request.goal.position();
  // From the plan point nearest the robot, walk the plan `lookahead` on.
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < plan.size(); ++i) {
    const double d = (plan[i].position() - here).squaredNorm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  double left = tracking_.lookahead;
  Eigen::Vector2d point = plan[nearest].position();
  for (size_t i = nearest + 1; i < plan.size(); ++i) {
    const Eigen::Vector2d next = plan[i].position();
    const double step = (next - point).norm();
    if (step >= left) return point + (next - point) * (left / step);
    left -= step;
    point = next;
  }
  return request.goal.position();
}

PlanResult CrowdAgentPlanner::Plan(const PlanRequest& request) {
  PlanResult result;
  if (!Finite(request.start) || !Finite(request.goal) ||
      !std::isfinite(request.start_v) || !std::isfinite(request.start_omega)) {
    result.status = PlanStatus::kFailed;
    result.reason = "start, goal or velocity not finite";
    return result;
  }
  const Eigen::Vector2d here = request.start.position();
  const double to_goal = (request.goal.position() - here).norm();
  if (to_goal <= robot_.xy_goal_tolerance) {
    result.status = PlanStatus::kGoalReached;
    return result;
  }
  const double theta = request.start.theta;
  const Eigen::Vector2d heading(std::cos(theta), std::sin(theta));
  const Eigen::Vector2d velocity = request.start_v * heading;
  // Toward the look-ahead point at the top speed, braking to stop at the
  // goal.
  const Eigen::Vector2d to = LookaheadPoint(request) - here;
  const double to_norm = to.norm();
  const double speed =
      std::min(robot_.max_vel_x, std::sqrt(2.0 * robot_.acc_lim_x * to_goal));
  const Eigen::Vector2d preferred =
      to_norm > 1e-9 ? Eigen::Vector2d(to * (speed / to_norm))
                     : Eigen::Vector2d::Zero();
  std::string reason;
  Eigen::Vector2d u =
      ModelVelocity(request, here, velocity, preferred, &reason);
  if (!u.allFinite()) {
    u.setZero();
    reason = "the model's velocity is not finite";
  }

  // Tracking: turn toward u, drive its speed along the heading.
  const double u_speed = u.norm();
  double v = 0.0;
  double omega = 0.0;
  if (u_speed > 1e-9) {
    const double error = WrapAngle(std::atan2(u.y(), u.x()) - theta);
    omega = std::clamp(tracking_.heading_gain * error, -robot_.max_vel_theta,
                       robot_.max_vel_theta);
    v = std::clamp(u_speed * std::max(0.0, std::cos(error)), 0.0,
                   robot_.max_vel_x);
  }
  const double period = tracking_.control_period;
  v = std::clamp(v, request.start_v - robot_.acc_lim_x * period,
                 request.start_v + robot_.acc_lim_x * period);
  omega = std::clamp(omega, request.start_omega - robot_.acc_lim_theta * period,
                     request.start_omega + robot_.acc_lim_theta * period);
  v = std::clamp(v, -robot_.max_vel_x_backwards, robot_.max_vel_x);
  omega = std::clamp(omega, -robot_.max_vel_theta, robot_.max_vel_theta);
  result.status = PlanStatus::kOk;
  result.v = v;
  result.omega = omega;
  if (v <= 1e-3) {
    if (u_speed < kHeld) {
      result.reason =
          reason.empty() ? std::string(Name()) + ": no velocity toward the goal"
                         : reason;
    } else if (request.start_v > 1e-3) {
      result.reason = std::string(Name()) + ": braking to turn";
    } else {
      result.reason = std::string(Name()) + ": turning on the spot";
    }
  }
  // The command held, for display.
  TrajectoryPoint p{0.0, here.x(), here.y(), theta, v, omega};
  for (double t = 0.0; t <= kRolloutTime + 1e-9; t += kRolloutStep) {
    p.t = t;
    result.trajectory.push_back(p);
    const double a = p.theta + 0.5 * omega * kRolloutStep;
    p.x += v * kRolloutStep * std::cos(a);
    p.y += v * kRolloutStep * std::sin(a);
    p.theta = WrapAngle(p.theta + omega * kRolloutStep);
  }
  return result;
}

OrcaPlanner::OrcaPlanner(const TebConfig& robot,
                         const OrcaPlannerConfig& config)
    : CrowdAgentPlanner(robot, config), config_(config) {}

Eigen::Vector2d OrcaPlanner::ModelVelocity(const PlanRequest& request,
                                           const Eigen::Vector2d& position,
                                           const Eigen::Vector2d& velocity,
                                           const Eigen::Vector2d& preferred,
                                           std::string* reason) {
  agents::OrcaAgent self;
  self.position = position;
  self.velocity = velocity;
  self.radius = radius() + config_.radius_margin;
  neighbours_.clear();
  Obstacles walls;
  for (const Obstacle& o : request.obstacles) {
    if (!o.IsDynamic()) {
      walls.push_back(o);
      continue;
    }
    // A moving obstacle is an agent that does not avoid the robot.
    agents::OrcaAgent a;
    a.position = o.Centroid();
    a.velocity = o.velocity;
    a.radius = o.type == Obstacle::Type::kCircle ? o.radius : 0.0;
    a.reciprocal = false;
    neighbours_.push_back(a);
  }
  for (const PredictedPerson& person : request.people) {
    agents::OrcaAgent a;
    a.position = person.position;
    a.velocity = person.velocity;
    a.radius = person.radius;
    a.reciprocal = config_.people_reciprocal;
    neighbours_.push_back(a);
  }
  const agents::OrcaObstacles obstacles(walls);
  const Eigen::Vector2d u = agents::OrcaVelocity(
      self, agents::KeepRight(preferred), robot().max_vel_x, neighbours_,
      obstacles, config_.Orca(), config_.control_period, &scratch_);
  if (u.norm() < kHeld && preferred.norm() >= kHeld) {
    *reason = "orca: no collision-free velocity toward the goal";
  }
  return u;
}

SocialForcePlanner::SocialForcePlanner(const TebConfig& robot,
                                       const SocialForcePlannerConfig& config)
    : CrowdAgentPlanner(robot, config), config_(config) {}

Eigen::Vector2d SocialForcePlanner::ModelVelocity(
    const PlanRequest& request, const Eigen::Vector2d& position,
    const Eigen::Vector2d& velocity, const Eigen::Vector2d& preferred,
    std::string* reason) {
  const double r = radius();
  const double speed = velocity.norm();
  const Eigen::Vector2d heading =
      speed > 0.1 ? Eigen::Vector2d(velocity / speed)
                  : Eigen::Vector2d(std::cos(request.start.theta),
                                    std::sin(request.start.theta));
  const double cos_half_fov = std::cos(0.5 * config_.fov_deg * M_PI / 180.0);
  // The simulator's people's forces (sim/people.cc): Moussaid's interaction
  // with every person, Helbing & Molnar's repulsion from the nearest wall.
  Eigen::Vector2d forces = Eigen::Vector2d::Zero();
  for (const PredictedPerson& person : request.people) {
    const Eigen::Vector2d diff = person.position - position;
    const double centre = diff.norm();
    if (centre < 1e-9) continue;
    const Eigen::Vector2d e = diff / centre;
    const double d = std::max(
        -0.5, centre - (r + person.radius) + 2.0 * config_.reference_radius);
    Eigen::Vector2d f = agents::MoussaidForce(config_.Interaction(), e, d,
                                              velocity - person.velocity);
    if (heading.dot(e) < cos_half_fov) f *= config_.behind_weight;
    forces += f;
  }
  double nearest = std::numeric_limits<double>::infinity();
  Eigen::Vector2d closest = Eigen::Vector2d::Zero();
  for (const Obstacle& o : request.obstacles) {
    if (o.IsDynamic()) continue;
    const Eigen::Vector2d c = o.ClosestPoint(position);
    const double d = (c - position).norm();
    if (d < nearest) {
      nearest = d;
      closest = c;
    }
  }
  if (nearest < config_.wall_cutoff && nearest > 1e-9) {
    const Eigen::Vector2d away = (position - closest) / nearest;
    const double d = nearest - r + config_.reference_radius;
    forces += config_.wall_strength / config_.wall_range *
              std::exp(-d / config_.wall_range) * away;
  }
  // The velocity a social-force walker relaxes to (sim/people.cc), slowed
  // for the people ahead.
  Eigen::Vector2d w = preferred + config_.tau * forces;
  if (config_.slow_for_bodies) {
    w = agents::SlowForBodies(
        position, r, w, config_.collision_time, [&](const auto& consider) {
          for (const PredictedPerson& p : request.people) {
            consider(p.position, p.velocity, p.radius);
          }
        });
  }
  if (w.norm() < kHeld && preferred.norm() >= kHeld) {
    *reason = "sf: held by the people and walls around";
  }
  return w;
}

}  // namespace mpteb
