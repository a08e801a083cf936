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
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "agents/orca.h"
#include "agents/social_force.h"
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
  // Bodies (Helbing, Farkas & Vicsek 2000): where two bodies overlap by
  // g = r_i + r_j - d_ij > 0, a body force k g n_ij and a sliding friction
  // kappa g (dv_ji . t_ij) t_ij, between people, people and walls, and
  // people and the robot (which is not pushed).  The published constants.
  bool bodies = true;
  double body_stiffness = 1.2e5;  // k, kg/s^2
  double body_friction = 2.4e5;   // kappa, kg/(m s)
  double mass = 80.0;             // kg
  // Slowing for bodies ahead (Moussaid, Helbing & Theraulaz 2011): when a
  // body (a person, or the robot for those who see it) would be touched
  // sooner than collision_time at the velocity the forces ask for (the body
  // keeping its velocity), the approach to it is slowed to d_h /
  // collision_time, d_h the distance walked before touching it; the
  // velocity along its side is kept, so the walker slides past.
  bool slow_for_bodies = true;
  double collision_time = 0.5;  // s, their tau

  agents::MoussaidParams Moussaid() const {
    return {strength, lambda, gamma, n, n_prime};
  }
  // Route planning around static obstacles (see RoutePlanner).
  bool plan_routes = true;
  double route_resolution = 0.1;  // m per cell
  double route_clearance = 0.2;   // m beyond the person's radius
};

// How people steer.  Both models walk the same routes (SocialForceParams'
// route and goal keys) and see the robot the same way (react_to_robot).
enum class PeopleModel {
  kSocialForce,  // SocialForceParams, with bodies
  kOrca,         // ORCA, CrowdNav's human policy (agents/orca.h)
};

struct OrcaPeopleParams {
  agents::OrcaParams orca;  // CrowdNav's defaults
  // m/s, preferred and top speed of people without their own desired_speed
  // (CrowdNav's v_pref).
  double preferred_speed = 1.0;
};

struct PeopleOptions {
  PeopleModel model = PeopleModel::kSocialForce;
  SocialForceParams social_force;
  OrcaPeopleParams orca;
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
        const PeopleOptions& options, uint64_t population_seed,
        uint64_t behaviour_seed);
  // The social force model.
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
  PeopleModel model() const { return model_; }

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
  // The target velocity `wanted` of person i with its approach to the bodies
  // ahead slowed to leave collision_time before touching them.
  Eigen::Vector2d SlowForBodies(int i, const Eigen::Vector2d& wanted,
                                const RobotAgent* robot) const;
  // Whether the model moves person i: replayed people follow their
  // recording and have no body contact (a scenario does not mix them with
  // simulated people yet).
  bool Moved(int i) const { return specs_[i].replay == nullptr; }
  // Sets the replayed people to their recorded state at t.
  void MoveReplayed(double t);
  // ORCA: every velocity from the state at t, then everyone moves.
  void StepOrca(double t, double dt, const RobotAgent* robot);
  // Moves everyone by dt under forces_ (plus the body forces where bodies
  // touch), the robot moving at its velocity.
  void Integrate(double dt, const RobotAgent* robot);
  // Adds the body forces at the current positions to accelerations_.
  void AddBodyForces(const RobotAgent* robot, double robot_shift,
                     double substep);

  const World* world_;
  std::vector<PersonSpec> specs_;
  SocialForceParams params_;
  PeopleModel model_ = PeopleModel::kSocialForce;
  OrcaPeopleParams orca_;
  std::vector<Person> people_;
  std::vector<Navigation> navigation_;
  std::unique_ptr<RoutePlanner> planner_;
  std::mt19937_64 behaviour_rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  // Per-step scratch, kept to avoid allocations.
  std::vector<Eigen::Vector2d> forces_;
  std::vector<Eigen::Vector2d> closest_;
  std::vector<Eigen::Vector2d> accelerations_;
  // Pairs (and people near walls or the robot) that may touch within the
  // step, found at its start.
  std::vector<std::pair<int, int>> contact_pairs_;
  std::vector<int> near_walls_;
  std::vector<int> near_robot_;
  // ORCA: the walls as its obstacles (rebuilt when doors change), the
  // people as agents, each one's neighbours, and the solver's buffers.
  std::unique_ptr<agents::OrcaObstacles> orca_obstacles_;
  std::vector<agents::OrcaAgent> orca_agents_;
  std::vector<agents::OrcaAgent> orca_neighbours_;
  agents::OrcaScratch orca_scratch_;
  std::vector<Eigen::Vector2d> orca_velocities_;
};

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_PEOPLE_H_
