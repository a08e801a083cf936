#include "sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/geometry.h"

namespace mpteb {
namespace sim {

std::string FaultName(Collision::Fault fault) {
  switch (fault) {
    case Collision::Fault::kRobotOnPerson:
      return "robot_on_person";
    case Collision::Fault::kPersonOnRobot:
      return "person_on_robot";
    case Collision::Fault::kRobotOnWorld:
      return "robot_on_world";
  }
  return "?";
}

Collision::Fault ClassifyPersonContact(double robot_approach_speed,
                                       double person_approach_speed) {
  return robot_approach_speed > kStillSpeed &&
                 robot_approach_speed >= person_approach_speed
             ? Collision::Fault::kRobotOnPerson
             : Collision::Fault::kPersonOnRobot;
}

std::string EpisodeMetrics::ToString() const {
  std::ostringstream out;
  out << "success " << success << ", reached goal " << reached_goal
      << ", timeout " << timeout << ", time to goal " << time_to_goal
      << " s, path length " << path_length << " m, min H-R distance "
      << min_distance_centre << " m centre / " << min_distance_surface
      << " m surface, collisions robot-on-person " << collisions_robot_on_person
      << ", person-on-robot " << collisions_person_on_robot << ", world "
      << collisions_world << ", intrusions intimate/personal/social "
      << intimate_intrusions << "/" << personal_intrusions << "/"
      << social_intrusions << ", jerk " << mean_linear_jerk << " m/s^3";
  return out.str();
}

EpisodeMetrics ComputeMetrics(const EpisodeLog& log,
                              const std::optional<Eigen::Vector2d>& goal,
                              double goal_tolerance, bool timed_out) {
  EpisodeMetrics m;
  const int steps = log.num_steps();
  const int people = log.num_people();
  if (steps == 0) return m;
  m.duration = log.times.back() - log.times.front();
  m.time_to_goal = m.duration;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  m.min_distance_centre = kInf;
  m.min_distance_surface = kInf;
  const double zones[3] = {0.45, 1.2, 3.6};
  std::vector<char> inside(static_cast<size_t>(people) * 3, 0);
  double distance_sum = 0.0;
  int distance_steps = 0;
  double irregularity_sum = 0.0;
  int irregularity_steps = 0;
  for (int k = 0; k < steps; ++k) {
    const RobotState& r = log.robot[k];
    const double dt = k > 0 ? log.times[k] - log.times[k - 1] : 0.0;
    if (k > 0) {
      m.path_length += (r.position() - log.robot[k - 1].position()).norm();
      if (std::abs(r.v) < kStillSpeed && std::abs(r.omega) < 0.01) {
        m.time_not_moving += dt;
      }
      if (r.v < -kStillSpeed) m.time_reversing += dt;
    }
    if (goal.has_value() && !m.reached_goal &&
        (r.position() - *goal).norm() <= goal_tolerance) {
      m.reached_goal = true;
      m.time_to_goal = log.times[k] - log.times.front();
    }
    if (goal.has_value() && !m.reached_goal && std::abs(r.v) > 0.01) {
      const Eigen::Vector2d to_goal = *goal - r.position();
      irregularity_sum += std::abs(
          NormalizeAngle(std::atan2(to_goal.y(), to_goal.x()) - r.theta));
      ++irregularity_steps;
    }
    double nearest = kInf;
    bool any_inside[3] = {false, false, false};
    bool any_present = false;
    for (int i = 0; i < people; ++i) {
      if (!log.PersonActive(k, i)) {
        // Absent: no distance; a return would be a new entry.
        for (int z = 0; z < 3; ++z) inside[static_cast<size_t>(i) * 3 + z] = 0;
        continue;
      }
      any_present = true;
      const double d = (log.PersonPosition(k, i) - r.position()).norm();
      nearest = std::min(nearest, d);
      m.min_distance_centre = std::min(m.min_distance_centre, d);
      m.min_distance_surface = std::min(
          m.min_distance_surface, d - log.robot_radius - log.person_radii[i]);
      for (int z = 0; z < 3; ++z) {
        char& was = inside[static_cast<size_t>(i) * 3 + z];
        const bool now = d < zones[z];
        if (now && !was) {
          if (z == 0) ++m.intimate_intrusions;
          if (z == 1) ++m.personal_intrusions;
          if (z == 2) ++m.social_intrusions;
        }
        was = now;
        any_inside[z] = any_inside[z] || now;
      }
    }
    if (any_present) {
      distance_sum += nearest;
      ++distance_steps;
    }
    if (any_inside[0]) m.intimate_time += dt;
    if (any_inside[1]) m.personal_time += dt;
    if (any_inside[2]) m.social_time += dt;
  }
  for (int i = 0; i < people; ++i) {
    for (int k = 0; k < steps; ++k) {
      if (log.PersonActive(k, i)) {
        ++m.people_present;
        break;
      }
    }
  }
  if (distance_steps == 0) {  // nobody was ever present
    m.min_distance_centre = m.min_distance_surface = 0.0;
  }
  m.mean_distance_centre = distance_steps > 0 ? distance_sum / distance_steps : 0.0;
  m.path_irregularity =
      irregularity_steps > 0 ? irregularity_sum / irregularity_steps : 0.0;
  // Jerk from second differences of the velocities.
  double jerk_sum = 0.0;
  double angular_jerk_sum = 0.0;
  int jerk_terms = 0;
  for (int k = 2; k < steps; ++k) {
    const double dt1 = log.times[k] - log.times[k - 1];
    const double dt0 = log.times[k - 1] - log.times[k - 2];
    if (dt1 <= 0.0 || dt0 <= 0.0) continue;
    const double a1 = (log.robot[k].v - log.robot[k - 1].v) / dt1;
    const double a0 = (log.robot[k - 1].v - log.robot[k - 2].v) / dt0;
    const double b1 = (log.robot[k].omega - log.robot[k - 1].omega) / dt1;
    const double b0 = (log.robot[k - 1].omega - log.robot[k - 2].omega) / dt0;
    const double h = 0.5 * (dt0 + dt1);
    jerk_sum += std::abs(a1 - a0) / h;
    angular_jerk_sum += std::abs(b1 - b0) / h;
    ++jerk_terms;
  }
  if (jerk_terms > 0) {
    m.mean_linear_jerk = jerk_sum / jerk_terms;
    m.mean_angular_jerk = angular_jerk_sum / jerk_terms;
  }
  for (const Collision& c : log.collisions) {
    switch (c.fault) {
      case Collision::Fault::kRobotOnPerson:
        ++m.collisions_robot_on_person;
        break;
      case Collision::Fault::kPersonOnRobot:
        ++m.collisions_person_on_robot;
        break;
      case Collision::Fault::kRobotOnWorld:
        ++m.collisions_world;
        break;
    }
  }
  m.timeout = timed_out && !m.reached_goal;
  m.success = m.reached_goal && log.collisions.empty();
  return m;
}

}  // namespace sim
}  // namespace mpteb
