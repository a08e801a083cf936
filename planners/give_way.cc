#include "planners/give_way.h"

#include <algorithm>
#include <cmath>

#include "glog/logging.h"

namespace mpteb {
namespace {

constexpr double kStep = 0.02;  // m, FreeRoom's march
// A ray measuring a passage's width is a disc of this radius, so that its
// 2 cm steps cannot jump over a wall drawn as a segment.
constexpr double kProbe = 0.05;  // m
// The passage's width is measured every this much along the plan.
constexpr double kWidthStep = 0.5;  // m
// Spots are tried every this much back along the plan until one has this
// much room to the side.
constexpr double kSpotStep = 0.25;  // m
constexpr double kMinRoom = 0.1;    // m
// A bottleneck is looked for every this much along the plan (finer than
// kWidthStep: a door in a wall is 0.2 m deep), and the robot waits this far
// short of its mouth: out of the way of a person coming out of it.
constexpr double kBottleneckStep = 0.1;  // m
constexpr double kBottleneckBack = 1.0;  // m
// Narrow for at most this long along the plan: a bottleneck.
constexpr double kMaxBottleneck = 1.0;  // m
// The via points after giving way there lie this far short of the mouth
// and beyond the far end, each dropped once the robot is within kViaPassed
// of it along the plan.
constexpr double kViaBefore = 0.3;  // m
constexpr double kViaPassed = 0.1;  // m

Eigen::Vector2d Right(const Eigen::Vector2d& d) { return {d.y(), -d.x()}; }

// The passage's free width across the plan at c (at most about `max`).
double Width(const Obstacles& obstacles, const PathPoint& c, double max) {
  const Eigen::Vector2d n = Right(c.direction);
  return FreeRoom(obstacles, c.position, n, kProbe, max) +
         FreeRoom(obstacles, c.position, -n, kProbe, max) + 2.0 * kProbe;
}

// No static obstacle within `radius` of p.
bool InTheOpen(const Obstacles& obstacles, const Eigen::Vector2d& p,
               double radius) {
  for (const Obstacle& o : obstacles) {
    if (!o.IsDynamic() && o.Distance(p) < radius) return false;
  }
  return true;
}

}  // namespace

double FreeRoom(const Obstacles& obstacles, const Eigen::Vector2d& from,
                const Eigen::Vector2d& direction, double clearance,
                double max) {
  auto clear = [&](const Eigen::Vector2d& p) {
    return InTheOpen(obstacles, p, clearance);
  };
  if (!clear(from)) return 0.0;
  double s = 0.0;
  while (s + kStep <= max && clear(from + (s + kStep) * direction)) s += kStep;
  return s;
}

GiveWay::GiveWay(const GiveWayParams& params) : params_(params) {
  CHECK(params_.side == 1 || params_.side == -1);
  CHECK_GE(params_.lost_calls, 1);
}

void GiveWay::Reset() {
  person_.reset();
  lost_ = 0;
  done_.clear();
  via_.clear();
}

std::vector<Eigen::Vector2d> GiveWay::Via(const PlanRequest& request) {
  if (via_.empty() || person_) return {};
  const double s_robot =
      ArcLength(path_, ProjectOntoPolyline(path_, request.start.position()));
  while (!via_.empty() && s_robot >= via_.front().s - kViaPassed) {
    via_.erase(via_.begin());
  }
  std::vector<Eigen::Vector2d> points;
  for (const ViaPoint& v : via_) points.push_back(v.position);
  return points;
}

std::vector<Eigen::Vector2d> GiveWay::PlanAhead(
    const PlanRequest& request) const {
  const Eigen::Vector2d robot = request.start.position();
  std::vector<Eigen::Vector2d> plan;
  for (const Pose2d& p : request.global_plan) plan.push_back(p.position());
  if (plan.size() < 2) plan = {robot, request.goal.position()};
  const double s = ArcLength(plan, ProjectOntoPolyline(plan, robot));
  // From the robot's position on: the plan beyond its closest point.
  std::vector<Eigen::Vector2d> ahead = {robot};
  double walked = 0.0;
  for (size_t j = 0; j + 1 < plan.size(); ++j) {
    walked += (plan[j + 1] - plan[j]).norm();
    if (walked > s + 1e-9) ahead.push_back(plan[j + 1]);
  }
  return ahead;
}

std::optional<Pose2d> GiveWay::Trigger(const PlanRequest& request) {
  const Eigen::Vector2d robot = request.start.position();
  const std::vector<Eigen::Vector2d> ahead = PlanAhead(request);
  const Eigen::Vector2d heading(std::cos(request.start.theta),
                                std::sin(request.start.theta));
  for (const PredictedPerson& person : request.people) {
    if (done_.count(person.id)) continue;
    if ((person.position - robot).norm() > params_.range) continue;
    const double needed =
        params_.width >= 0.0
            ? params_.width
            : 2.0 * (params_.robot_radius + params_.wall_clearance) +
                  params_.min_human_dist + 2.0 * person.radius;
    // In the passage ahead: near the plan, not behind the robot.
    const PolylineProjection on_plan =
        ProjectOntoPolyline(ahead, person.position);
    const double s_person = ArcLength(ahead, on_plan);
    if (on_plan.distance > 0.5 * needed || s_person <= 0.0) continue;
    const PathPoint there = PointAlong(ahead, s_person, heading);
    if (!Oncoming(person, there.direction)) continue;
    // Narrow all the way between the robot and the person: the two are in
    // the same passage.  (Not where a junction or an open stretch lies
    // between them: they might not meet in a narrow place at all.)
    const auto narrow_at = [&](double s) {
      return Width(request.obstacles, PointAlong(ahead, s, heading), needed) <
             needed;
    };
    bool narrow = true;
    for (double s = 0.0; s <= s_person && narrow; s += kWidthStep) {
      narrow = narrow_at(s);
    }
    // Or a bottleneck: the robot in the open (no wall within half the
    // width needed: a width across the plan is wider than the passage where
    // the plan crosses it at an angle), a narrow place (a doorway)
    // between it and the person, who will come out of it where the robot
    // would go in.  The robot waits short of its mouth, to the side.
    // Only a short one: a person in a narrow passage ahead (a corridor
    // off a hall) is not in one with the robot yet, and may well come out
    // of it a way the robot does not go.
    double s_mouth = -1.0;
    double s_end = -1.0;
    if (!narrow && InTheOpen(request.obstacles, robot, 0.5 * needed)) {
      for (double s = kBottleneckStep; s <= s_person; s += kBottleneckStep) {
        if (narrow_at(s)) {
          s_mouth = s;
          break;
        }
      }
      if (s_mouth >= 0.0) {
        s_end = s_mouth + kBottleneckStep;
        while (s_end <= s_person && narrow_at(s_end)) s_end += kBottleneckStep;
        if (s_end > s_person || s_end - s_mouth > kMaxBottleneck) {
          s_mouth = -1.0;
        }
      }
    }
    if (!narrow && s_mouth < 0.0) continue;
    // The spot: `advance` along the plan (at most 2 m short of the
    // person, kBottleneckBack short of a bottleneck's mouth), or, where the
    // robot cannot get aside there (a doorway), the first place before it
    // where it can.  At most half the needed width off the plan: where the
    // passage opens up (a junction) the spot stays by the plan.
    const double s_limit =
        s_mouth >= 0.0 ? s_mouth - kBottleneckBack : s_person - 2.0;
    const double s_max =
        std::clamp(s_limit, 0.0, std::max(params_.advance, 0.0));
    PathPoint c;
    double room = 0.0;
    for (double s = s_max;; s = std::max(s - kSpotStep, 0.0)) {
      c = PointAlong(ahead, s, heading);
      room = FreeRoom(
          request.obstacles, c.position, params_.side * Right(c.direction),
          params_.robot_radius + params_.wall_clearance, 0.5 * needed);
      if (room >= kMinRoom || s <= 0.0) break;
    }
    const Eigen::Vector2d p =
        c.position + room * params_.side * Right(c.direction);
    person_ = person.id;
    // With the plan extended 10 m behind the robot, so that people behind
    // it have an arc length too.
    path_ = ahead;
    path_.insert(
        path_.begin(),
        ahead.front() - 10.0 * PointAlong(ahead, 0.0, heading).direction);
    spot_ = {p.x(), p.y(), std::atan2(c.direction.y(), c.direction.x())};
    lost_ = 0;
    via_.clear();
    if (s_mouth >= 0.0) {
      for (double s : {std::max(s_mouth - kViaBefore, 0.0),
                       s_end + kViaBefore}) {
        const Eigen::Vector2d v = PointAlong(ahead, s, heading).position;
        via_.push_back({v, ArcLength(path_, ProjectOntoPolyline(path_, v))});
      }
    }
    return spot_;
  }
  return std::nullopt;
}

std::optional<Pose2d> GiveWay::Update(const PlanRequest& request) {
  if (person_) {
    const PredictedPerson* person = nullptr;
    for (const PredictedPerson& p : request.people) {
      if (p.id == *person_) person = &p;
    }
    bool passed = false;
    if (person != nullptr) {
      // Along the plan as it was when the spot was chosen (the request's
      // plan now starts at the spot).
      const double s_person =
          ArcLength(path_, ProjectOntoPolyline(path_, person->position));
      const double s_robot = ArcLength(
          path_, ProjectOntoPolyline(path_, request.start.position()));
      passed = s_person < s_robot - params_.passed_behind;
      const Eigen::Vector2d direction =
          PointAlong(path_, s_person, path_.back() - path_.front()).direction;
      lost_ = Oncoming(*person, direction) ? 0 : lost_ + 1;
    } else {
      ++lost_;
    }
    if (!passed && lost_ < params_.lost_calls) return spot_;
    done_.insert(*person_);
    person_.reset();
  }
  return Trigger(request);
}

bool GiveWay::Oncoming(const PredictedPerson& person,
                       const Eigen::Vector2d& direction) const {
  const double speed = person.velocity.norm();
  return speed > params_.min_speed &&
         -person.velocity.dot(direction) >=
             std::cos(params_.oncoming_angle_deg * M_PI / 180.0) * speed;
}

}  // namespace mpteb
