#include "planners/stop_reason.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <utility>

#include "framework/geometry.h"
#include "glog/logging.h"

namespace mpteb {
namespace {

constexpr double kTurnRate = 0.01;         // rad/s: below this, not turning
constexpr double kObstacleDistance = 1.0;  // m: walls nearer than this ahead
constexpr double kBandStep = 0.05;         // m: the band has moved
constexpr double kClosingSpeed = 0.05;     // m/s: worth saying

double Degrees(double rad) { return rad * 180.0 / M_PI; }

// Bearing of `p` seen from the robot, relative to its heading, in (-pi, pi].
double Bearing(const Pose2d& robot, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - robot.position();
  return NormalizeAngle(std::atan2(d.y(), d.x()) - robot.theta);
}

const char* Side(double bearing) {
  const double a = std::abs(bearing);
  if (a <= M_PI / 4.0) return "ahead";
  if (a >= 3.0 * M_PI / 4.0) return "behind";
  return bearing > 0.0 ? "to the left" : "to the right";
}

Eigen::Vector2d PersonAt(const PredictedPerson& p, double t) {
  return p.NumSamples() > 0 ? p.MeanPositionAt(t, p.NumSamples())
                            : p.PositionAt(t);
}

std::string Format(const char* format, ...)
    __attribute__((format(printf, 1, 2)));
std::string Format(const char* format, ...) {
  char buffer[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}

// The person nearest to the robot now or to the band over its first
// kCauseHorizon seconds, if within kCauseDistance.
std::string PersonCause(const PlanRequest& request, const PlanResult& result) {
  const Pose2d& robot = request.start;
  const PredictedPerson* cause = nullptr;
  double cause_distance = std::numeric_limits<double>::infinity();
  bool on_band = false;
  for (const PredictedPerson& p : request.people) {
    if (!p.position.allFinite()) continue;
    const double now = (p.position - robot.position()).norm();
    double band = std::numeric_limits<double>::infinity();
    for (const TrajectoryPoint& q : result.trajectory) {
      if (q.t > kCauseHorizon) break;
      const Eigen::Vector2d at = PersonAt(p, q.t);
      if (!at.allFinite()) continue;
      band = std::min(band, (at - Eigen::Vector2d(q.x, q.y)).norm());
    }
    const double d = std::min(now, band);
    if (d < cause_distance) {
      cause_distance = d;
      cause = &p;
      on_band = band < now;
    }
  }
  if (cause == nullptr || !(cause_distance <= kCauseDistance)) return "";
  const Eigen::Vector2d offset = cause->position - robot.position();
  const double now = offset.norm();
  std::string text =
      Format("person %d %s%.2f m %s", cause->id, on_band ? "on the band " : "",
             now, Side(Bearing(robot, cause->position)));
  if (now > 1e-9) {
    const Eigen::Vector2d robot_velocity =
        request.start_v *
        Eigen::Vector2d(std::cos(robot.theta), std::sin(robot.theta));
    const double closing =
        -(cause->velocity - robot_velocity).dot(offset / now);
    if (std::isfinite(closing) && closing > kClosingSpeed) {
      text += Format(", closing at %.1f m/s", closing);
    }
  }
  return text;
}

// The nearest static obstacle ahead of the robot, if within
// kObstacleDistance.
std::string ObstacleCause(const PlanRequest& request) {
  const Pose2d& robot = request.start;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : request.obstacles) {
    if (o.IsDynamic()) continue;
    const Eigen::Vector2d c = o.ClosestPoint(robot.position());
    const double d = o.Distance(robot.position());
    if (!std::isfinite(d)) continue;
    if (d > 1e-9 && std::abs(Bearing(robot, c)) > M_PI / 2.0) continue;
    nearest = std::min(nearest, d);
  }
  if (!(nearest <= kObstacleDistance)) return "";
  return Format("obstacle %.2f m ahead", nearest);
}

// Where the band goes first, relative to the robot's heading.
std::string BandCause(const PlanRequest& request, const PlanResult& result,
                      bool reversing) {
  const Pose2d& robot = request.start;
  const double goal_bearing = Bearing(robot, request.goal.position());
  if (reversing) {
    return Format("the band starts backwards (goal %.0f deg %s)",
                  std::abs(Degrees(goal_bearing)),
                  std::abs(goal_bearing) >= M_PI / 2.0 ? "behind" : "ahead");
  }
  for (const TrajectoryPoint& q : result.trajectory) {
    const Eigen::Vector2d p(q.x, q.y);
    if ((p - robot.position()).norm() < kBandStep) continue;
    const double bearing = Bearing(robot, p);
    return Format("the band leaves %.0f deg %s", std::abs(Degrees(bearing)),
                  bearing >= 0.0 ? "to the left" : "to the right");
  }
  return "the band holds still";
}

class StopReasonPlanner : public LocalPlanner {
 public:
  explicit StopReasonPlanner(std::unique_ptr<LocalPlanner> planner)
      : planner_(std::move(planner)) {}

  const char* Name() const override { return planner_->Name(); }
  void Reset() override { planner_->Reset(); }

  PlanResult Plan(const PlanRequest& request) override {
    PlanResult result = planner_->Plan(request);
    if (result.reason.empty()) result.reason = ExplainStop(request, result);
    return result;
  }

 private:
  std::unique_ptr<LocalPlanner> planner_;
};

}  // namespace

std::string ExplainStop(const PlanRequest& request, const PlanResult& result) {
  if (result.status != PlanStatus::kOk || !(result.v <= kForwardSpeed)) {
    return "";
  }
  const bool reversing = result.v < -kForwardSpeed;
  const char* action = reversing ? "reversing"
                       : std::abs(result.omega) > kTurnRate
                           ? "turning on the spot"
                           : "stopped";
  std::string cause = PersonCause(request, result);
  if (cause.empty()) cause = ObstacleCause(request);
  if (cause.empty()) cause = BandCause(request, result, reversing);
  return std::string(action) + ": " + cause;
}

std::unique_ptr<LocalPlanner> WithStopReasons(
    std::unique_ptr<LocalPlanner> planner) {
  CHECK(planner != nullptr);
  return std::make_unique<StopReasonPlanner>(std::move(planner));
}

}  // namespace mpteb
