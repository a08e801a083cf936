#ifndef MPTEB_PLANNERS_SCENE_H_
#define MPTEB_PLANNERS_SCENE_H_

#include <string>

#include "planners/planner.h"
#include "planners/teb_config.h"

namespace mpteb {

// A planning scene for `mpteb plan`: one request plus the robot's limits and
// footprint.  File format (YAML; every key is checked):
//
//   start: [x, y, theta]            # m, m, rad
//   start_velocity: [v, omega]      # optional, default [0, 0]
//   goal: [x, y, theta]
//   robot:                          # optional; teb names
//     max_vel_x: 0.4                # any of max_vel_x, max_vel_x_backwards,
//     footprint_model: {type: circular, radius: 0.2}
//                                   # max_vel_theta, acc_lim_x, acc_lim_theta,
//                                   # min_turning_radius, footprint_model
//   obstacles:                      # optional
//     - {type: point, position: [x, y]}
//     - {type: circle, position: [x, y], radius: r}
//     - {type: segment, from: [x, y], to: [x, y]}
//     - {type: polygon, vertices: [[x, y], [x, y], [x, y]]}
//     - {type: point, position: [x, y], velocity: [vx, vy]}   # dynamic
//   via_points: [[x, y], ...]       # optional
//   global_plan: [[x, y, theta], ...]   # optional
struct Scene {
  std::string name;
  PlanRequest request;
  TebConfig config;
};

// Reads a scene file; every error is an InputError naming the file and key.
// The robot keys override `base` (defaults or a --params file).
Scene LoadScene(const std::string& path, const TebConfig& base = TebConfig());

// The built-in standard scene of the benchmarks and `mpteb plan`: start (0, 0, 0) at rest, goal (10, 0, 0),
// point obstacles at (2.0, 0.2), (3.5, -0.2), (5.0, 0.2), (6.5, -0.2),
// (8.0, 0.2), point footprint, teb defaults.
Scene StandardScene();

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_SCENE_H_
