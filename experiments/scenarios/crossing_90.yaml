# Beyond the paper: a person crossing the robot's path at 90 degrees.
#
# Not in the paper; a standard social-navigation case (the "crossing"
# scenario of social navigation benchmarks).  Start and goal 7.5 m apart,
# like the paper's scenarios.
#
# Geometry (metres):
#   hall, walls on the rectangle x in [-2.5, 10.5], y in [-7, 7] (13 m x
#   14 m, wide enough for the person to start walking early); no other
#   obstacles.
#   robot: start (0, 0) facing +x, at rest; goal (7.5, 0); straight line
#   along y = 0.
#   person 1: crosses from the robot's right to its left, perpendicular to
#   its line, from (3, -6.4) to (3, 6.4) at 1.0 m/s; it crosses y = 0 at
#   x = 3 after 6.4 s, when a 0.5 m/s robot is at x ~2.95: a collision
#   course unless someone yields.
#
# Robot: max 1.0 m/s, 0.5 rad/s (the paper's limits), at rest at start,
# radius 0.2 m (sim default), goal tolerance 0.2 m (sim default).  LiDAR 8 m,
# camera HFOV 87 degrees.  The person reacts to the robot (default
# social_force.react_to_robot: true).  60 s timeout; the seed below is the
# default, the experiment tool sets simulation.seed per run.
simulation:
  duration: 60
  seed: 5
world:
  walls:
    - {points: [[-2.5, -7], [10.5, -7], [10.5, 7], [-2.5, 7]], closed: true}
robot:
  start: [0, 0, 0]
  goal: [7.5, 0]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
people:
  - {id: 1, start: [3.0, -6.4], goal: [3.0, 6.4], desired_speed: 1.0}
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
