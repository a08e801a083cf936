#ifndef MPTEB_PLANNERS_CROWD_AGENT_CONFIG_H_
#define MPTEB_PLANNERS_CROWD_AGENT_CONFIG_H_

// Parameters of the crowd baselines, the robot driven by a pedestrian model:
// `orca` (OrcaPlanner, CrowdNav's ORCA robot) from the `orca:` section and
// `sf` (SocialForcePlanner, the robot as a social-force agent) from the
// `sf:` section of a planner parameter file.  The robot (limits, footprint,
// goal tolerance) is the TebConfig's, as for every planner.

#include <set>
#include <string>

#include "agents/orca.h"
#include "agents/social_force.h"
#include "framework/options.h"
#include "framework/yaml_util.h"

namespace mpteb {

// How a holonomic velocity from the model becomes (v, omega) for a
// differential-drive robot, and where the model is told to go.
struct AgentTrackingConfig {
  // The model heads for the point of the global plan this far (along the
  // plan) from the robot; without a plan, the goal.
  double lookahead = 1.0;  // m
  // omega = heading_gain * (heading error), within the limits; v = |u|
  // cos(heading error), 0 beyond 90 degrees (the robot turns first).
  double heading_gain = 2.0;  // 1/s
  // The command is held this long: the accelerations are limited over it
  // (the experiments layer sets it to the scenario's control period).
  double control_period = 0.1;  // s
};

struct OrcaPlannerConfig : AgentTrackingConfig {
  // CrowdNav's defaults (agents::OrcaParams).
  double neighbor_dist = 10.0;  // m
  int max_neighbors = 10;
  double time_horizon = 5.0;       // s
  double time_horizon_obst = 5.0;  // s
  // Added to the footprint's circumscribed radius for ORCA (CrowdNav: 0.01).
  double radius_margin = 0.01;  // m
  // People are assumed to take half of the avoidance (CrowdNav's ORCA
  // robot); false: the robot takes all of it.
  bool people_reciprocal = true;

  agents::OrcaParams Orca() const {
    return {neighbor_dist, max_neighbors, time_horizon, time_horizon_obst};
  }
  // InputError for an unknown key or a value out of range.
  void ApplyYaml(const YamlMap& map);
  static std::set<std::string> KnownKeys();
  // The `orca:` section's keys, units, ranges and help (`mpteb params
  // --list --section orca`).
  static const OptionTable<OrcaPlannerConfig>& Options();
};

struct SocialForcePlannerConfig : AgentTrackingConfig {
  double tau = 0.5;  // s, relaxation time (Helbing & Molnar)
  // Moussaid et al. 2009 (agents::MoussaidParams), as the simulator's people.
  double strength = 4.5;  // m/s^2
  double lambda = 2.0;
  double gamma = 0.35;
  double n = 2.0;
  double n_prime = 3.0;
  double reference_radius = 0.3;  // m, as the simulator's people
  double fov_deg = 200.0;
  double behind_weight = 0.5;
  double wall_strength = 10.0;  // U0, m^2/s^2
  double wall_range = 0.2;      // R, m
  double wall_cutoff = 2.0;     // m
  // Moussaid et al. 2011's slowing for bodies ahead (people), as the
  // simulator's people.
  bool slow_for_bodies = true;
  double collision_time = 0.5;  // s

  agents::MoussaidParams Interaction() const {
    return {strength, lambda, gamma, n, n_prime};
  }
  void ApplyYaml(const YamlMap& map);
  static std::set<std::string> KnownKeys();
  // The `sf:` section's (`mpteb params --list --section sf`).
  static const OptionTable<SocialForcePlannerConfig>& Options();
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_CROWD_AGENT_CONFIG_H_
