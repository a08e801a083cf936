# Scenario 2 of the paper: multi persons (the robot passing two persons).
#
# Rebuilt from the text (the authors published no worlds): "(2) Scenario 2 -
# a mobile robot avoiding two persons" and "the robot successfully navigates
# around the predicted movement area of two people in the test environment"
# (Fig. 4).  Table 1 path lengths 6.7-8.1 m, so start and goal are 7.5 m
# apart.  How the two people walk is not described; here one comes toward
# the robot and one crosses its path, so the two interactions differ.
#
# Geometry (metres):
#   hall, walls on the rectangle x in [-2.5, 10.5], y in [-4, 4]; no other
#   obstacles.
#   robot: start (0, 0) facing +x, at rest; goal (7.5, 0); straight line
#   along y = 0.
#   person 1: oncoming, 0.3 m to the robot's left: from (9.5, 0.3) at 1.0 m/s
#   to (-1.5, 0.3).  Meets a 0.5 m/s robot after ~6.5 s near x = 3.0.
#   person 2: crosses from the robot's right-front to its left, diagonally
#   (60 degrees to the robot's line), from (7.5, -3) to (4, 3) at 1.1 m/s,
#   standing still until t = 9 s (start_time); it crosses y = 0 at x = 5.75
#   at ~12.2 s, when a 0.5 m/s robot, having passed person 1, is at x ~5.8.
#
# Robot: the paper's limits (max 1.0 m/s, 0.5 rad/s), at rest at start,
# radius 0.2 m (sim default), goal tolerance 0.2 m (sim default).  LiDAR 8 m,
# camera HFOV 87 degrees.  Both people react to the robot (default
# social_force.react_to_robot: true).  60 s timeout; the seed below is the
# default, the experiment tool sets simulation.seed per run.
simulation:
  duration: 60
  seed: 2
world:
  walls:
    - {points: [[-2.5, -4], [10.5, -4], [10.5, 4], [-2.5, 4]], closed: true}
robot:
  start: [0, 0, 0]
  goal: [7.5, 0]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
people:
  - {id: 1, start: [9.5, 0.3], goal: [-1.5, 0.3], desired_speed: 1.0}
  - {id: 2, start: [7.5, -3.0], goal: [4.0, 3.0], desired_speed: 1.1,
     start_time: 9.0}
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
