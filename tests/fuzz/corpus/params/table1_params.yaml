# Planner parameters of `mpteb table` (the paper's Table 1 setting), shared
# by dwa, teb and mpteb so that every planner drives the same robot: the
# paper's limits (1.0 m/s, 0.5 rad/s) and a circular footprint of the
# simulated robot's radius (0.2 m, the scenarios' robot.radius).
# Everything else is teb_local_planner's defaults and mpteb's defaults
# (planners/mpteb_config.h).  Fixed before any comparison was run.
max_vel_x: 1.0
max_vel_x_backwards: 0.2
max_vel_theta: 0.5
acc_lim_x: 0.5
acc_lim_theta: 0.5
footprint_model: {type: circular, radius: 0.2}
