#include "planners/band_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "edges/band_kinematics.h"
#include "framework/geometry.h"

namespace mpteb {
namespace {

bool Finite(const Pose2d& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

double Clamp(double value, double lo, double hi) {
  return std::min(std::max(value, lo), hi);
}

}  // namespace

std::string ValidateRequest(const PlanRequest& request) {
  if (!Finite(request.start)) return "start pose is not finite";
  if (!Finite(request.goal)) return "goal pose is not finite";
  if (!std::isfinite(request.start_v) || !std::isfinite(request.start_omega)) {
    return "start velocity is not finite";
  }
  for (const Pose2d& p : request.global_plan) {
    if (!Finite(p)) return "global plan has a non-finite pose";
  }
  for (const Eigen::Vector2d& p : request.via_points) {
    if (!p.allFinite()) return "via point is not finite";
  }
  for (size_t i = 0; i < request.obstacles.size(); ++i) {
    const Obstacle& o = request.obstacles[i];
    const std::string name = "obstacle " + std::to_string(i);
    size_t needed = 1;
    if (o.type == Obstacle::Type::kSegment) needed = 2;
    if (o.type == Obstacle::Type::kPolygon) needed = 3;
    if (o.points.size() < needed) return name + " has too few points";
    for (const Eigen::Vector2d& p : o.points) {
      if (!p.allFinite()) return name + " is not finite";
    }
    if (!o.velocity.allFinite()) return name + " velocity is not finite";
    if (o.type == Obstacle::Type::kCircle &&
        !(std::isfinite(o.radius) && o.radius > 0.0)) {
      return name + " radius must be positive";
    }
  }
  std::vector<const PredictedPerson*> people;
  for (const PredictedPerson& p : request.people) people.push_back(&p);
  if (request.robot_prediction) people.push_back(&*request.robot_prediction);
  for (size_t i = 0; i < people.size(); ++i) {
    const PredictedPerson& p = *people[i];
    const std::string name = i < request.people.size()
                                 ? "person " + std::to_string(p.id)
                                 : std::string("robot prediction");
    if (!p.position.allFinite() || !p.velocity.allFinite()) {
      return name + " is not finite";
    }
    if (!(std::isfinite(p.radius) && p.radius > 0.0)) {
      return name + " radius must be positive";
    }
    if (p.samples.size() != p.weights.size()) {
      return name + " has " + std::to_string(p.samples.size()) +
             " samples but " + std::to_string(p.weights.size()) + " weights";
    }
    if (!p.samples.empty() && p.times.empty()) {
      return name + " has samples but no times";
    }
    double previous = 0.0;
    for (double t : p.times) {
      if (!(std::isfinite(t) && t > previous)) {
        return name + " prediction times must be positive and increasing";
      }
      previous = t;
    }
    for (size_t k = 0; k < p.samples.size(); ++k) {
      if (p.samples[k].size() != p.times.size()) {
        return name + " sample " + std::to_string(k) + " has " +
               std::to_string(p.samples[k].size()) + " positions for " +
               std::to_string(p.times.size()) + " times";
      }
      for (const Eigen::Vector2d& q : p.samples[k]) {
        if (!q.allFinite()) return name + " prediction is not finite";
      }
      if (!(std::isfinite(p.weights[k]) && p.weights[k] >= 0.0)) {
        return name + " sample weights must be finite and >= 0";
      }
    }
  }
  return "";
}

double MinClearance(const TimedElasticBand& band,
                    const RobotFootprint& footprint,
                    const Obstacles& obstacles, double resolution,
                    int max_poses) {
  double best = std::numeric_limits<double>::infinity();
  if (obstacles.empty() || band.IsEmpty()) return best;
  double max_obstacle_speed = 0.0;
  for (const Obstacle& o : obstacles) {
    max_obstacle_speed = std::max(max_obstacle_speed, o.velocity.norm());
  }
  const double reach = footprint.CircumscribedRadius();
  auto distance_at = [&](double x, double y, double theta, double time) {
    double d = std::numeric_limits<double>::infinity();
    for (const Obstacle& o : obstacles) {
      d = std::min(d, footprint.Distance(x, y, theta, o,
                                         o.IsDynamic() ? time : 0.0));
    }
    return d;
  };
  double time = 0.0;
  const int n = max_poses > 0 ? std::min(max_poses, band.NumPoses())
                              : band.NumPoses();
  for (int i = 0; i < n; ++i) {
    const VertexPose* a = band.pose(i);
    if (i + 1 == n) {
      best = std::min(best, distance_at(a->x(), a->y(), a->theta(), time));
      break;
    }
    const VertexPose* b = band.pose(i + 1);
    const double dt = band.time_diff(i)->dt();
    const double turn = NormalizeAngle(b->theta() - a->theta());
    // How far any point of the footprint, or any obstacle, can move per unit
    // of the segment parameter s: a step of d / motion cannot skip over a
    // collision (sphere tracing), so the check is exact for touching, not
    // just at samples.  Steps are also capped at `resolution` metres.
    const double motion = (b->position() - a->position()).norm() +
                          std::abs(turn) * reach + max_obstacle_speed * dt;
    double s = 0.0;
    for (int steps = 0; steps < 100000; ++steps) {
      const double d =
          distance_at(a->x() + s * (b->x() - a->x()),
                      a->y() + s * (b->y() - a->y()), a->theta() + s * turn,
                      time + s * dt);
      best = std::min(best, d);
      if (d <= 1e-9) return 0.0;
      if (motion <= 0.0) break;
      s += std::max(std::min(d, resolution) / motion, 1e-6);
      if (s >= 1.0) break;
    }
    time += dt;
  }
  return best;
}

double BandCheckClearance(const TimedElasticBand& band, const TebConfig& config,
                          const Obstacles& obstacles) {
  Obstacles fixed;
  Obstacles moving;
  for (const Obstacle& o : obstacles) {
    (o.IsDynamic() ? moving : fixed).push_back(o);
  }
  return std::min(MinClearance(band, config.footprint, fixed),
                  MinClearance(band, config.footprint, moving, 0.05,
                               std::max(config.feasibility_check_no_poses,
                                        2)));
}

std::vector<TrajectoryPoint> BandTrajectory(const TimedElasticBand& band) {
  std::vector<TrajectoryPoint> trajectory;
  double t = 0.0;
  const int n = band.NumPoses();
  for (int i = 0; i < n; ++i) {
    const VertexPose* p = band.pose(i);
    TrajectoryPoint point{t, p->x(), p->y(), p->theta(), 0.0, 0.0};
    if (i + 1 < n) {
      const VertexPose* q = band.pose(i + 1);
      const double dt = band.time_diff(i)->dt();
      const Eigen::Vector2d d = q->position() - p->position();
      const double forward =
          d.x() * std::cos(p->theta()) + d.y() * std::sin(p->theta());
      point.v = d.norm() / dt * (forward >= 0.0 ? 1.0 : -1.0);
      point.omega = NormalizeAngle(q->theta() - p->theta()) / dt;
      t += dt;
    }
    trajectory.push_back(point);
  }
  return trajectory;
}

namespace {

// |q - p|, negative when the displacement points against p's heading
// (zero counts as forward).
double SignedSegmentLength(const VertexPose& p, const VertexPose& q) {
  const Eigen::Vector2d d = q.position() - p.position();
  const double forward =
      d.x() * std::cos(p.theta()) + d.y() * std::sin(p.theta());
  return forward >= 0.0 ? d.norm() : -d.norm();
}

}  // namespace

int RetimeBand(const TebConfig& config, double start_v, double start_omega,
               TimedElasticBand* band) {
  const int m = band->NumTimeDiffs();
  if (m == 0) return 0;
  // Segment lengths (signed by direction of travel) and turns.
  std::vector<double> length(m), turn(m), dt(m);
  for (int i = 0; i < m; ++i) {
    const VertexPose* p = band->pose(i);
    const VertexPose* q = band->pose(i + 1);
    length[i] = SignedSegmentLength(*p, *q);
    turn[i] = NormalizeAngle(q->theta() - p->theta());
    dt[i] = band->time_diff(i)->dt();
  }
  std::vector<double> original = dt;
  // A hair inside the limits, so that rounding never reports a violation.
  const double shrink = 1.0 - 1e-9;
  for (int i = 0; i < m; ++i) {
    const double v_max =
        (length[i] >= 0.0 ? config.max_vel_x : config.max_vel_x_backwards) *
        shrink;
    dt[i] = std::max({dt[i], std::abs(length[i]) / v_max,
                      std::abs(turn[i]) / (config.max_vel_theta * shrink)});
  }
  // Acceleration between segment velocities a and b over the mean of their
  // intervals, as the acceleration edges define it.  Slowing the faster
  // segment (larger dT) always lowers |b - a| while the two keep their signs;
  // where the signs differ (a reversal) stretching both does.
  const double acc_x = config.acc_lim_x * shrink;
  const double acc_theta = config.acc_lim_theta * shrink;
  auto fix_pair = [&](double a_len, double* a_dt, double b_len, double* b_dt,
                      double limit) {
    for (int k = 0; k < 60; ++k) {
      const double va = a_dt == nullptr ? a_len : a_len / *a_dt;
      const double vb = b_len / *b_dt;
      const double mean_dt =
          a_dt == nullptr ? *b_dt : 0.5 * (*a_dt + *b_dt);
      if (std::abs(vb - va) <= limit * mean_dt) return;
      if (a_dt == nullptr || std::abs(vb) >= std::abs(va) || va * vb < 0.0) {
        *b_dt *= 1.05;
      }
      if (a_dt != nullptr && (std::abs(va) > std::abs(vb) || va * vb < 0.0)) {
        *a_dt *= 1.05;
      }
    }
  };
  for (int pass = 0; pass < 20; ++pass) {
    const std::vector<double> before = dt;
    fix_pair(start_v, nullptr, length[0], &dt[0], acc_x);
    fix_pair(start_omega, nullptr, turn[0], &dt[0], acc_theta);
    for (int i = 0; i + 1 < m; ++i) {
      fix_pair(length[i], &dt[i], length[i + 1], &dt[i + 1], acc_x);
      fix_pair(turn[i], &dt[i], turn[i + 1], &dt[i + 1], acc_theta);
    }
    if (!config.free_goal_vel) {
      // Come to rest at the goal: the last segment against zero velocity.
      fix_pair(0.0, nullptr, length[m - 1], &dt[m - 1], acc_x);
      fix_pair(0.0, nullptr, turn[m - 1], &dt[m - 1], acc_theta);
    }
    if (dt == before) break;
  }
  int changed = 0;
  for (int i = 0; i < m; ++i) {
    if (dt[i] != original[i]) {
      band->time_diff(i)->set_dt(dt[i]);
      ++changed;
    }
  }
  return changed;
}

double BackwardLength(const TimedElasticBand& band) {
  double length = 0.0;
  for (int i = 0; i + 1 < band.NumPoses(); ++i) {
    const double signed_length =
        SignedSegmentLength(*band.pose(i), *band.pose(i + 1));
    if (signed_length < 0.0) length -= signed_length;
  }
  return length;
}

bool DetourRecoveryDue(const TebConfig& config, const TimedElasticBand& band) {
  return config.detour_recovery &&
         BackwardLength(band) > config.detour_recovery_length;
}

void FirstSegmentCommand(const TimedElasticBand& band, const TebConfig& config,
                         double* v, double* omega) {
  *v = 0.0;
  *omega = 0.0;
  if (band.NumPoses() < 2) return;
  const double dt = band.time_diff(0)->dt();
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  // The same velocities the velocity edge penalised (teb's smooth sign).
  const double* p = band.pose(0)->data();
  const double* q = band.pose(1)->data();
  const double value = BandLinearVelocity(p, q, dt, config.exact_arc_length);
  const double turn = BandAngularVelocity(p, q, dt);
  *v = std::isfinite(value)
           ? Clamp(value, -config.max_vel_x_backwards, config.max_vel_x)
           : 0.0;
  *omega = std::isfinite(turn)
               ? Clamp(turn, -config.max_vel_theta, config.max_vel_theta)
               : 0.0;
}

void OscillationDetector::Add(double v_normalised, double omega_normalised) {
  v_.push_back(v_normalised);
  omega_.push_back(omega_normalised);
  if (static_cast<int>(v_.size()) > capacity_) {
    v_.erase(v_.begin());
    omega_.erase(omega_.begin());
  }
}

bool OscillationDetector::Detect(double v_eps, double omega_eps) const {
  if (static_cast<int>(v_.size()) < capacity_ / 2) return false;
  double v_mean = 0.0, omega_mean = 0.0;
  int sign_changes = 0;
  for (size_t i = 0; i < v_.size(); ++i) {
    v_mean += v_[i];
    omega_mean += omega_[i];
    if (i > 0 && omega_[i] * omega_[i - 1] < 0.0) ++sign_changes;
  }
  v_mean /= v_.size();
  omega_mean /= omega_.size();
  return std::abs(v_mean) <= v_eps && std::abs(omega_mean) <= omega_eps &&
         sign_changes > 1;
}

void OscillationDetector::Clear() {
  v_.clear();
  omega_.clear();
}

bool StallDetector::Update(const TebConfig& config, const PlanRequest& request,
                           PlanStatus status) {
  if (!config.stall_recovery || status == PlanStatus::kGoalReached) {
    calls_ = 0;
    return false;
  }
  // The robot's own motion decides: a command it cannot follow (e.g.
  // reversing on a robot that cannot) stalls it as surely as a zero one.
  const bool still = std::abs(request.start_v) < config.stall_v_eps &&
                     std::abs(request.start_omega) < config.stall_v_eps;
  calls_ = still ? calls_ + 1 : 0;
  if (calls_ < config.stall_recovery_cycles) return false;
  calls_ = 0;
  ++resets_;
  return true;
}

}  // namespace mpteb
