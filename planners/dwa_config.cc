#include "planners/dwa_config.h"

namespace mpteb {

const OptionTable<DwaConfig>& DwaConfig::Options() {
  using D = DwaConfig;
  static const OptionTable<D>* const table =
      &(*new OptionTable<D>())
           .Double("sim_time", &D::sim_time, "s", 0.1, 20.0,
                   "horizon of each sampled rollout")
           .Double("sim_granularity", &D::sim_granularity, "m", 1e-3, 1.0,
                   "distance between a rollout's points")
           .Double("angular_sim_granularity", &D::angular_sim_granularity,
                   "rad", 1e-3, 3.2, "rotation between a rollout's points")
           .Double("sim_period", &D::sim_period, "s", 1e-3, 10.0,
                   "control period of the dynamic window (default: the "
                   "scenario's)")
           .Int("vx_samples", &D::vx_samples, "", 1, 200,
                "linear velocity samples")
           .Int("vth_samples", &D::vth_samples, "", 1, 400,
                "angular velocity samples")
           .Double("path_distance_bias", &D::path_distance_bias, "1/m", 0.0,
                   1e6, "cost of the forward point's distance to the path")
           .Double("goal_distance_bias", &D::goal_distance_bias, "1/m", 0.0,
                   1e6, "cost of the end point's distance to the goal")
           .Double("occdist_scale", &D::occdist_scale, "", 0.0, 1e6,
                   "cost of the obstacle term (inverse clearance)")
           .Double("forward_point_distance", &D::forward_point_distance, "m",
                   0.0, 10.0, "the forward point ahead of the rollout's end")
           .Double("forward_velocity_bias", &D::forward_velocity_bias, "", 0.0,
                   1e6, "cost of driving slower than max_vel_x")
           .Double("obstacle_cost_range", &D::obstacle_cost_range, "m", 1e-3,
                   100.0, "clearances beyond this cost nothing")
           .Double("lookahead_bias", &D::lookahead_bias, "", 0.0, 1e6,
                   "cost of the clearance along the continued arc")
           .Double("lookahead_distance", &D::lookahead_distance, "m", 0.0,
                   100.0, "arc length the look-ahead continues to")
           .Double("collision_margin", &D::collision_margin, "m", 0.0, 10.0,
                   "clearances below this reject the rollout")
           .Double("local_goal_distance", &D::local_goal_distance, "m", 0.1,
                   1000.0, "the goal terms aim this far along the plan")
           .Double("rotate_in_place_angle", &D::rotate_in_place_angle, "rad",
                   0.0, 3.2,
                   "turn in place when the goal's bearing is off by more")
           .Bool("allow_backwards", &D::allow_backwards,
                 "sample backward velocities too");
  return *table;
}

std::set<std::string> DwaConfig::KnownKeys() { return Options().Keys(); }

void DwaConfig::ApplyYaml(const YamlMap& map) { Options().Read(map, this); }

}  // namespace mpteb
