#include "planners/crowd_agent_config.h"

namespace mpteb {
namespace {

// The keys both sections share, after each section's own.
template <typename Config>
OptionTable<Config>& WithTracking(OptionTable<Config>* table) {
  return table
      ->Double("lookahead", &Config::lookahead, "m", 0.0, 100.0,
               "the model heads for the global plan's point this far along "
               "it (no plan: the goal)")
      .Double("heading_gain", &Config::heading_gain, "1/s", 1e-3, 100.0,
              "omega = gain x heading error, within the limits; v = |u| "
              "cos(heading error), 0 beyond 90 deg")
      .Double("control_period", &Config::control_period, "s", 1e-3, 10.0,
              "the command is held this long, accelerations limited over it "
              "(an episode sets the scenario's control period)");
}

}  // namespace

const OptionTable<OrcaPlannerConfig>& OrcaPlannerConfig::Options() {
  using C = OrcaPlannerConfig;
  static const OptionTable<C>* const table = [] {
    auto* t = new OptionTable<C>();
    t->Double("neighbor_dist", &C::neighbor_dist, "m", 0.0, 1e3,
              "people within this centre distance are ORCA neighbours")
        .Int("max_neighbors", &C::max_neighbors, "", 0, 10000,
             "at most this many neighbours")
        .Double("time_horizon", &C::time_horizon, "s", 1e-3, 1e3,
                "ORCA's time horizon for people")
        .Double("time_horizon_obst", &C::time_horizon_obst, "s", 1e-3, 1e3,
                "ORCA's time horizon for obstacles")
        .Double("radius_margin", &C::radius_margin, "m", 0.0, 10.0,
                "added to the footprint's circumscribed radius (CrowdNav: "
                "0.01)")
        .Bool("people_reciprocal", &C::people_reciprocal,
              "people take half of the avoidance (false: the robot takes "
              "all of it)");
    WithTracking(t);
    return t;
  }();
  return *table;
}

std::set<std::string> OrcaPlannerConfig::KnownKeys() {
  return Options().Keys();
}
void OrcaPlannerConfig::ApplyYaml(const YamlMap& map) {
  Options().Read(map, this);
}

const OptionTable<SocialForcePlannerConfig>&
SocialForcePlannerConfig::Options() {
  using C = SocialForcePlannerConfig;
  static const OptionTable<C>* const table = [] {
    auto* t = new OptionTable<C>();
    t->Double("tau", &C::tau, "s", 1e-3, 100.0,
              "relaxation time toward the wanted velocity (Helbing & "
              "Molnar)")
        .Double("strength", &C::strength, "m/s^2", 0.0, 1e3,
                "A of Moussaid et al. 2009's interaction")
        .Double("lambda", &C::lambda, "", 0.0, 100.0,
                "lambda: weight of the relative velocity in D")
        .Double("gamma", &C::gamma, "", 1e-3, 100.0,
                "gamma: B = gamma |D|, the interaction's reach")
        .Double("n", &C::n, "", 0.0, 100.0, "n: angular width, sideways part")
        .Double("n_prime", &C::n_prime, "", 0.0, 100.0,
                "n': angular width, decelerating part")
        .Double("reference_radius", &C::reference_radius, "m", 0.0, 5.0,
                "distances are taken as between bodies of this radius, "
                "the fit's")
        .Double("fov_deg", &C::fov_deg, "deg", 0.0, 360.0,
                "field of view; others outside it count behind_weight")
        .Double("behind_weight", &C::behind_weight, "", 0.0, 1.0,
                "weight of the forces from outside the field of view")
        .Double("wall_strength", &C::wall_strength, "m^2/s^2", 0.0, 1e4,
                "U0 of the walls' repulsive potential")
        .Double("wall_range", &C::wall_range, "m", 1e-3, 10.0,
                "R of the walls' repulsive potential")
        .Double("wall_cutoff", &C::wall_cutoff, "m", 0.0, 100.0,
                "walls farther than this exert no force")
        .Bool("slow_for_bodies", &C::slow_for_bodies,
              "slow for bodies ahead (Moussaid et al. 2011), as the "
              "simulator's people")
        .Double("collision_time", &C::collision_time, "s", 1e-3, 10.0,
                "the time kept before touching a body ahead");
    WithTracking(t);
    return t;
  }();
  return *table;
}

std::set<std::string> SocialForcePlannerConfig::KnownKeys() {
  return Options().Keys();
}
void SocialForcePlannerConfig::ApplyYaml(const YamlMap& map) {
  Options().Read(map, this);
}

}  // namespace mpteb
