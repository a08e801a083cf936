# Beyond the paper: a random crowd of 10 people in a hall.
#
# Not in the paper; density scaling for the comparison (crowd_5, crowd_10,
# crowd_20 share the hall, the robot and the goal; only the count differs).
# The people are placed by the sim's `crowd:` generator at random free
# places of the area (which begins 1 m ahead of the robot), each with 3
# random waypoints visited in a loop, desired speeds drawn from
# N(1.34, 0.26) m/s clipped to [0.3, 2.0] (social_force defaults), all from
# the population seed, which derives from simulation.seed: the experiment
# tool sets simulation.seed per run, so every run has its own crowd; the
# seed below is the default (for the preview and for manual runs).
#
# Geometry (metres):
#   hall, walls on the rectangle x in [-2, 12], y in [-5, 5] (14 m x 10 m),
#   no other obstacles.
#   robot: start (0, 0) facing +x, at rest; goal (10, 0); straight line
#   along y = 0 through the middle of the crowd's area.
#   crowd: 10 people (ids 1000...) in the area x in [1, 11.5], y in
#   [-4.5, 4.5] (0.11 people per m^2 of that area), 3 waypoints each
#   in the same area, at_end: loop (they keep walking for the whole
#   episode).
#
# Robot: max 1.0 m/s, 0.5 rad/s (the paper's limits), at rest at start,
# radius 0.2 m (sim default), goal tolerance 0.2 m (sim default).  LiDAR 8 m,
# camera HFOV 87 degrees.  The people react to the robot (default
# social_force.react_to_robot: true).  60 s timeout.
simulation:
  duration: 60
  seed: 10
world:
  walls:
    - {points: [[-2, -5], [12, -5], [12, 5], [-2, 5]], closed: true}
robot:
  start: [0, 0, 0]
  goal: [10.0, 0]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
crowd:
  count: 10
  area: [1.0, -4.5, 11.5, 4.5]
  waypoints: 3
  at_end: loop
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
