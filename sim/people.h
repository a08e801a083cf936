#ifndef MPTEB_SIM_PEOPLE_H_
#define MPTEB_SIM_PEOPLE_H_

// Simulated people: the social force model with the desired-velocity
// relaxation and wall repulsion of Helbing & Molnar (1995), the
// person-person interaction of Moussaid et al. (2009), optional group
// cohesion, and the robot as one more agent for people who react to it;
// beside them, people replayed from a recording (PersonSpec::replay).

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "Eigen/Core"
#include "sim/recording.h"
#include "sim/route_planner.h"
#include "sim/world.h"

namespace mpteb {
namespace sim {

enum class EndBehaviour {
  kStop,     // stand at the last waypoint
  kLoop,     // walk back to the start and round again
  kReverse,  // walk the waypoints back to the start, then forward again
};

struct PersonSpec {
  int id = 0;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  // Visited in order; the last one is the goal.  Empty: stands at start.
  std::vector<Eigen::Vector2d> waypoints;
  EndBehaviour at_end = EndBehaviour::kStop;
  // m/s; < 0: drawn from the population's N(mean, std).
  double desired_speed = -1.0;
  double radius = 0.3;   // m
  double height = 1.75;  // m, for the depth camera
  int group = -1;        // people with the same group >= 0 keep together
  // -1: SocialForceParams::react_to_robot; 0: ignores the robot (a scripted
  // actor); 1: reacts to it.
  int react_to_robot = -1;
  double start_time = 0.0;  // s; stands still until then
  // Set: a recorded person (sim/recording.h) whose state comes from the
  // recording; no forces act on it, it reacts to nobody and the fields
  // above but id, start, radius and height are unused.
  std::shared_ptr<const ReplayTrack> replay;
};

struct SocialForceParams {
  double tau = 0.5;  // relaxation time, s (Helbing & Molnar)
  // Moussaid et al. 2009 interaction: strength A (m/s^2), lambda, gamma,
  // n, n'.
  double strength = 4.5;
  double lambda = 2.0;
  double gamma = 0.35;
  double n = 2.0;
  double n_prime = 3.0;
  // Interaction distances are measured between surfaces and offset by
  // twice this radius, so people of this radius use centre distances as in
  // the model's fit while larger or smaller agents keep their gap.
  double reference_radius = 0.3;
  double interaction_range = 10.0;  // m, centre distance cut-off
  // Field of view (degrees) and the weight of interactions outside it.
  double fov_deg = 200.0;
  double behind_weight = 0.5;
  // Wall repulsion U0 / R * exp(-d / R) (Helbing & Molnar: U0 = 10 m^2/s^2,
  // R = 0.2 m), d from the person's centre (offset like the above).
  double wall_strength = 10.0;
  double wall_range = 0.2;
  double wall_cutoff = 2.0;  // m
  // Only the nearest obstacle repels (as PedSim does), or every obstacle
  // within the cut-off.  Summing makes a 1 m door's two frame ends push a
  // walker back harder (about 2.8 m/s^2 with the defaults) than the desired
  // force can pull (v0 / tau = 2 m/s^2 for 1 m/s): people stall at doors.
  bool wall_nearest_only = true;
  double max_speed_factor = 1.3;  // speed cap relative to desired speed
  // Desired speeds drawn when a person has none: N(mean, std) clipped to
  // [min, max] m/s.
  double desired_speed_mean = 1.34;
  double desired_speed_std = 0.26;
  double desired_speed_min = 0.3;
  double desired_speed_max = 2.0;
  // Behaviour noise: white Gaussian force per axis, m/s^2.
  double noise_std = 0.1;
  // Group cohesion (Moussaid 2010): pull of this strength (m/s^2) toward
  // the other members' centre when farther than (members - 1) / 2 metres.
  double group_strength = 1.0;
  bool react_to_robot = true;
  // Scales the robot's interaction force for people who react to it.
  double robot_factor = 1.0;
  double goal_tolerance = 0.3;  // m, a waypoint counts as reached
  // Route planning around static obstacles (see RoutePlanner).
  bool plan_routes = true;
  double route_resolution = 0.1;  // m per cell
  double route_clearance = 0.2;   // m beyond the person's radius
};

struct Person {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double radius = 0.3;
  double height = 1.75;
  double desired_speed = 1.34;
  int group = -1;
  bool react_to_robot = true;
  // At the end of its waypoints with EndBehaviour::kStop.
  bool arrived = false;
  // In the scene.  Only replayed people are ever absent (before their first
  // and after their last annotation); an absent person is invisible to
  // everything: other people, sensors, perception, collisions, metrics.
  bool active = true;
};

// The robot as people see it.
struct RobotAgent {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double radius = 0.2;
};

class Crowd {
 public:
  // `world` must outlive the crowd.  Desired speeds are drawn from
  // `population_seed`, behaviour noise from `behaviour_seed`.
  Crowd(const World* world, std::vector<PersonSpec> specs,
        const SocialForceParams& params, uint64_t population_seed,
        uint64_t behaviour_seed);
  ~Crowd();

  // Advances every person by dt from time t (forces computed for all before
  // anyone moves; replayed people are set to their recorded state at
  // t + dt).  robot == nullptr: nobody sees a robot.
  void Step(double t, double dt, const RobotAgent* robot);

  const std::vector<Person>& people() const { return people_; }
  const std::vector<PersonSpec>& specs() const { return specs_; }
  const SocialForceParams& params() const { return params_; }

  // Re-plans every route, e.g. after a door opened or closed.
  void Replan();
  // The current route of person i (world points, next target first).
  std::vector<Eigen::Vector2d> Route(int i) const;

 private:
  struct Navigation;
  void StartLeg(int i);
  Eigen::Vector2d DesiredDirection(int i);
  Eigen::Vector2d Interaction(const Person& self, const Eigen::Vector2d& heading,
                              const Eigen::Vector2d& other_position,
                              const Eigen::Vector2d& other_velocity,
                              double other_radius) const;

  const World* world_;
  std::vector<PersonSpec> specs_;
  SocialForceParams params_;
  std::vector<Person> people_;
  std::vector<Navigation> navigation_;
  std::unique_ptr<RoutePlanner> planner_;
  std::mt19937_64 behaviour_rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  // Per-step scratch, kept to avoid allocations.
  std::vector<Eigen::Vector2d> forces_;
  std::vector<Eigen::Vector2d> closest_;
};

// Force on a person at `position` with velocity `velocity` from another at
// distance `distance` along e (unit, from self to other), relative velocity
// `relative` = v_self - v_other: Moussaid et al. 2009.
Eigen::Vector2d MoussaidForce(const SocialForceParams& params,
                              const Eigen::Vector2d& e, double distance,
                              const Eigen::Vector2d& relative);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_PEOPLE_H_
