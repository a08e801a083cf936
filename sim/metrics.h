#ifndef MPTEB_SIM_METRICS_H_
#define MPTEB_SIM_METRICS_H_

// What an episode recorded and the social-navigation metrics computed from
// it (the definitions and units are in experiments/README.md).

#include <optional>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/StdVector"
#include "sim/robot.h"

namespace mpteb {
namespace sim {

struct Collision {
  enum class Fault {
    kRobotOnPerson,  // the robot moved into the person faster than back
    kPersonOnRobot,  // the person walked into the robot
    kRobotOnWorld,
  };
  double time = 0.0;
  Fault fault = Fault::kRobotOnWorld;
  int person_id = -1;       // for person collisions
  int obstacle_index = -1;  // into World::obstacles() for world collisions
  // Speeds toward each other along the line of centres, m/s.
  double robot_approach_speed = 0.0;
  double person_approach_speed = 0.0;
};

std::string FaultName(Collision::Fault fault);

// Who moved into whom, from the speeds toward each other along the line of
// centres just before the contact (m/s): the robot is at fault only when it
// was moving toward the person (faster than kStillSpeed) at least as fast
// as the person toward it, so a robot standing still (or turning on the
// spot) is never at fault.  (The simulator charges a contact that starts
// as a replayed person appears to the person.)
constexpr double kStillSpeed = 0.01;  // m/s
Collision::Fault ClassifyPersonContact(double robot_approach_speed,
                                       double person_approach_speed);

// A contact with the same person that starts within this time of the end of
// the previous one continues it: bodies that touch bounce a little (the body
// force is elastic), and a push is one collision, not one per bounce.
constexpr double kContactMergeTime = 1.0;  // s

// One row per integration step, the initial state first.
struct EpisodeLog {
  std::vector<int> person_ids;
  std::vector<double> person_radii;
  double robot_radius = 0.2;
  std::vector<double> times;
  std::vector<RobotState> robot;
  // times.size() x person_ids.size(), row-major.
  std::vector<Eigen::Vector2d> person_positions;
  std::vector<Eigen::Vector2d> person_velocities;
  // Same layout: 1 while the person is present (Person::active).  An absent
  // person's slot keeps a held position that nothing should use.  Empty (a
  // log built by hand): everyone is always present.
  std::vector<char> person_active;
  std::vector<Collision> collisions;

  int num_people() const { return static_cast<int>(person_ids.size()); }
  int num_steps() const { return static_cast<int>(times.size()); }
  const Eigen::Vector2d& PersonPosition(int step, int person) const {
    return person_positions[static_cast<size_t>(step) * person_ids.size() + person];
  }
  const Eigen::Vector2d& PersonVelocity(int step, int person) const {
    return person_velocities[static_cast<size_t>(step) * person_ids.size() + person];
  }
  bool PersonActive(int step, int person) const {
    return person_active.empty() ||
           person_active[static_cast<size_t>(step) * person_ids.size() +
                         person] != 0;
  }
};

struct EpisodeMetrics {
  bool success = false;   // goal reached without a collision
  bool reached_goal = false;
  bool timeout = false;
  double time_to_goal = 0.0;  // s, or the episode's duration
  double duration = 0.0;      // s
  double path_length = 0.0;   // m
  // Human-robot distances over the run, centre to centre and surface to
  // surface (centre distance minus both radii), to the people present
  // (EpisodeLog::PersonActive); 0 when nobody ever was.
  double min_distance_centre = 0.0;
  double min_distance_surface = 0.0;
  // Mean over the steps with someone present of the nearest person.
  double mean_distance_centre = 0.0;
  int people_present = 0;  // people present at some step
  int collisions_robot_on_person = 0;
  int collisions_person_on_robot = 0;
  int collisions_world = 0;
  // Proxemic zones, centre-to-centre: entries (per person) and time with
  // anyone inside.
  int intimate_intrusions = 0;  // < 0.45 m
  int personal_intrusions = 0;  // < 1.2 m
  int social_intrusions = 0;    // < 3.6 m
  double intimate_time = 0.0;
  double personal_time = 0.0;
  double social_time = 0.0;
  double mean_linear_jerk = 0.0;   // m/s^3, |dv/dt| differenced
  double mean_angular_jerk = 0.0;  // rad/s^3
  // Mean |heading - bearing to goal| over moving steps, rad.
  double path_irregularity = 0.0;
  double time_not_moving = 0.0;  // s with |v| < 0.01 and |omega| < 0.01
  double time_reversing = 0.0;   // s with v < -0.01 m/s

  std::string ToString() const;
};

// `goal`: the robot's goal, when it has one; `goal_tolerance` in m.
EpisodeMetrics ComputeMetrics(const EpisodeLog& log,
                              const std::optional<Eigen::Vector2d>& goal,
                              double goal_tolerance, bool timed_out);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_METRICS_H_
